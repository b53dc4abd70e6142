#include "formation/pipeline.h"

#include "formation/error.h"
#include "formation/expression.h"

#include <string>

namespace formation {

namespace {

/// Reports the run stage's frames to the hooks.
class RunProgress : public SimulationObserver {
public:
    explicit RunProgress(const PipelineHooks& hooks) : hooks_(hooks) {}
    void onFrame(const Frame& f) override { hooks_.progress({Stage::Run, f.t, f.steps, 0.0}); }

private:
    const PipelineHooks& hooks_;
};

}  // namespace

void quickStage(const Scenario& sc, int steps, Report& r) {
    requireValid(sc);
    r.steps = steps < 0 ? sc.steps : steps;
    if (r.steps < 1 || r.steps > Limits::kMaxSteps)
        throw InputError("steps", "must be in 1.." + std::to_string(Limits::kMaxSteps));
    r.c1 = checkC1(sc);
    r.c2 = checkC2(sc);
    r.rhoM = trackingSpectralRadius(sc, r.c2);
    r.rateSteps = settlingStepsOf(r.rhoM);
    const WorstSettling worst = worstCaseSettling(sc, r.rhoM);
    r.settlingSteps = worst.steps;
    r.transientPeak = worst.peak;
    r.settlingNote = worst.note;
    sampleLeaderVelocity(sc.leaderVelocity, r.steps);  // the simulated horizon must be finite (throws)
    const LeaderVelocityBound d1 = leaderVelocityBoundOver(sc.leaderVelocity, r.steps);
    r.d1Bar = d1.bar;
    r.d1Horizon = d1.horizon;
    r.d1Note = d1.note;
    r.d1Declared = d1.declared;
    r.d1Caution = d1.warning;
    r.quantizationErrorBound =
        quantizationErrorBound(sc.controller.step, sc.controller.vbar, sc.controller.rotationDivisions);
    r.quantizationErrorInf =
        quantizationErrorInf(sc.controller.step, sc.controller.vbar, sc.controller.rotationDivisions);
}

void runStage(const Scenario& sc, Report& r, const PipelineHooks& hooks) {
    FiguresObserver figures(sc.formation);
    RunProgress progress(hooks);
    std::vector<SimulationObserver*> observers{&figures};
    observers.insert(observers.end(), hooks.observers.begin(), hooks.observers.end());
    if (hooks.progress) observers.push_back(&progress);
    SimulationOptions so;
    so.steps = r.steps;
    so.twin = true;
    so.cancel = hooks.cancel;
    simulate(sc, so, observers);
    r.run = figures.figures();
    r.simulated = true;
}

void denseStage(const Scenario& sc, Report& r, const PipelineHooks& hooks, const Theorem1Options& theorem1) {
    if (hooks.cancel && hooks.cancel->load()) throw Cancelled();
    Theorem1Options t1 = theorem1;
    if (!t1.cancel) t1.cancel = hooks.cancel;
    {
        Theorem1Options l1;  // the certified Lemma 1: the same stop rule, no progress
        l1.cancel = t1.cancel;
        applyLemma1(sc, r, l1);  // with its premises (needs the run's figures when simulated)
    }
    if (hooks.progress) {
        t1.progress = [&hooks, &theorem1, max = t1.maxTerms](int terms, double tail) {
            hooks.progress({Stage::Dense, terms, max, tail});
            if (hooks.cancel && hooks.cancel->load()) return false;
            return theorem1.progress ? theorem1.progress(terms, tail) : true;
        };
    }
    r.theorem1 = theorem1Sum(sc, t1);
    r.theorem1Bound.reset();
    if (r.theorem1.finite) r.theorem1Bound = (1.0 + r.theorem1.sum) * r.quantizationErrorBound;
    r.theorem1SharpSeries = theorem1SharpSum(sc, t1);  // docs/analysis.md, "The sharp Theorem 1"
    r.theorem1Sharp.reset();
    if (r.theorem1SharpSeries.finite) r.theorem1Sharp = (1.0 + r.theorem1SharpSeries.sum) * r.quantizationErrorInf;
    applyTheorem1Premises(sc, r);
}

}  // namespace formation
