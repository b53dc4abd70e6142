// libFuzzer target: formation::parseScenario on arbitrary bytes.
// Contract checked: the loader either returns a scenario that validate()
// accepts and that survives toJson -> parseScenario unchanged, or throws
// InputError; any other exception, crash, leak or sanitizer report is a bug.
// Small valid scenarios are also simulated and analysed (no NaN in any frame).

#include "formation/analysis.h"
#include "formation/error.h"
#include "formation/scenario_io.h"
#include "formation/simulator.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using namespace formation;

struct FiniteCheck : SimulationObserver {
    void onFrame(const Frame& f) override {
        const LoopState& s = *f.state;
        for (int i = 0; i < s.size(); ++i)
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.theta[i])) {
                std::fprintf(stderr, "non-finite state of robot %d at t = %d reached an observer\n", i + 1, f.t);
                std::abort();
            }
        if (f.inputs)
            for (int i = 0; i < s.size(); ++i)
                if (!std::isfinite(f.inputs->u1[i]) || !std::isfinite(f.inputs->u2[i])) {
                    std::fprintf(stderr, "non-finite input of robot %d at t = %d reached an observer\n", i + 1, f.t);
                    std::abort();
                }
    }
};

void exercise(const Scenario& sc) {
    if (sc.robotCount() > 12) return;  // keep each input fast
    try {
        FiniteCheck check;
        SimulationOptions so;
        so.steps = std::min(sc.steps, 30);
        simulate(sc, so, {&check});
        AnalysisOptions ao;
        ao.steps = so.steps;
        ao.theorem1.maxTerms = 300;
        (void)reportToJson(analyze(sc, ao));
    } catch (const InputError&) {
    } catch (const NumericalError&) {}
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    LoadedScenario loaded;
    try {
        loaded = parseScenario(text);
    } catch (const InputError& e) {
        // Every error says what is wrong, in text that survives what() (no NUL).
        if (e.message().empty() ||
            std::string(e.what()).size() != e.path().size() + (e.path().empty() ? 0 : 2) + e.message().size())
            std::abort();
        return 0;
    }
    for (const Diagnostic& d : validate(loaded.scenario))
        if (d.severity == Diagnostic::Severity::Error) {
            std::fprintf(stderr, "parseScenario accepted an invalid scenario: %s\n", d.text().c_str());
            std::abort();
        }
    LoadedScenario again;
    try {
        again = parseScenario(toJson(loaded.scenario));
    } catch (const InputError& e) {
        std::fprintf(stderr, "toJson output does not load again: %s\n", e.what());
        std::abort();
    }
    if (!(again.scenario == loaded.scenario)) {
        std::fprintf(stderr, "toJson -> parseScenario changed the scenario\n");
        std::abort();
    }
    exercise(loaded.scenario);
    return 0;
}
