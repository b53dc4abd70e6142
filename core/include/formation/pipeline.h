#pragma once
// The analysis of one scenario as three stages, the one orchestration used by
// formation::analyze() (the CLI), the designer's worker and the sweeps
// (docs/architecture.md, "The analysis pipeline"):
//   quick: validation, (C1), (C2) with (14)-(15), d-bar_1 and e-bar of (20);
//   run:   the quantized system and its unquantized twin (the measured figures);
//   dense: Lemma 1 (12)-(13) and the series of Theorem 1 (21)-(22).
// Every stage fills its part of one Report. A caller may run them one by one
// (the designer shows the quick and run figures before the dense ones) and
// decide per stage what to do with an error.

#include "formation/analysis.h"
#include "formation/simulator.h"

#include <atomic>
#include <functional>
#include <vector>

namespace formation {

enum class Stage { Quick, Run, Dense };

/// What a stage has done so far.
struct StageProgress {
    Stage stage = Stage::Quick;
    int done = 0;  ///< run: the frame t; dense: Theorem 1 terms summed
    int total = 0;  ///< run: N; dense: Theorem1Options::maxTerms
    double tail = 0.0;  ///< dense: the current tail estimate of the series
};

struct PipelineHooks {
    /// Raise to stop: the running stage throws Cancelled.
    const std::atomic<bool>* cancel = nullptr;
    /// Called now and then on the thread running the stage (every frame of the run).
    std::function<void(const StageProgress&)> progress;
    /// More observers of the run stage (e.g. a History for the plots).
    std::vector<SimulationObserver*> observers;
};

/// Quick stage: requireValid(), report.steps (steps < 0: scenario.steps; else
/// 1..Limits::kMaxSteps), (C1), (C2), d-bar_1 over the horizon, e-bar of (20)
/// for the scenario's rotation step.
/// Throws InputError.
void quickStage(const Scenario& scenario, int steps, Report& report);

/// Run stage: simulates report.steps steps with the twin; report.run and
/// report.simulated. Throws like simulate() (InputError, NumericalError, Cancelled).
void runStage(const Scenario& scenario, Report& report, const PipelineHooks& hooks = {});

/// Dense stage: Lemma 1 with its premises (applyLemma1) and Theorem 1
/// (report.theorem1Bound when finite, applyTheorem1Premises); after the run
/// stage when there is one.
/// `theorem1` gives the series' tolerance and term limit (its cancel and
/// progress are called besides the hooks'). Throws Cancelled.
void denseStage(const Scenario& scenario, Report& report, const PipelineHooks& hooks = {},
                const Theorem1Options& theorem1 = {});

}  // namespace formation
