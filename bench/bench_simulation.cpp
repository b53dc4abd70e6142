// Simulation benchmarks: one step and a whole run at n = 5 .. 10 000, proposed
// law, with and without collision avoidance (11). The reference
// FormationController runs in the same process, so speedups are ratios.
// Counter "robot_steps/s" = robots x steps per second (quantized system only
// unless the name says "twin").

#include "formation/controller.h"
#include "formation/fast_stepper.h"
#include "formation/generate.h"
#include "formation/history.h"
#include "formation/simulator.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace formation;

namespace {

Scenario scenario(int n, bool avoidance) {
    GenerateOptions g;
    g.robots = n;
    g.seed = 42;
    g.degree = 2;
    Scenario sc = generateScenario(g);
    sc.avoidance.enabled = avoidance;
    return sc;
}

void setRate(benchmark::State& st, double robotSteps) {
    st.counters["robot_steps/s"] = benchmark::Counter(robotSteps, benchmark::Counter::kIsRate);
}

/// One step t -> t+1 (inputs of (5)-(11) and the model (1)); the state keeps
/// evolving from the generated start after a warm-up (200 steps; 20 at n = 10 000).
template <class Stepper>
void oneStep(benchmark::State& st) {
    const int n = static_cast<int>(st.range(0));
    const Scenario sc = scenario(n, st.range(1) != 0);
    Stepper stepper(sc);
    LoopState s(sc.robots);
    StepInputs in;
    int t = 0;
    auto step = [&] {
        const Vec2 d1{0.02, 0.01 * std::sin(0.02 * t++)};
        stepper.computeInputs(s, d1, true, in);
        if constexpr (std::is_same_v<Stepper, FastStepper>) FastStepper::advance(s, in);
        else FormationController::advance(s, in);
    };
    for (int k = 0, warm = n >= 10000 ? 20 : 200; k < warm; ++k) step();
    for (auto _ : st) {
        step();
        benchmark::DoNotOptimize(s.x.data());
    }
    setRate(st, static_cast<double>(st.iterations()) * n);
}

void BM_StepReference(benchmark::State& st) { oneStep<const FormationController>(st); }
void BM_StepFast(benchmark::State& st) { oneStep<FastStepper>(st); }

/// A whole run of 1000 steps through simulate() (no observer, no twin), or
/// with the twin and the FiguresObserver when range(2) = 1 (what
/// `formation-cli simulate` does without --csv).
void wholeRun(benchmark::State& st, bool reference) {
    const int n = static_cast<int>(st.range(0));
    const Scenario sc = scenario(n, st.range(1) != 0);
    const bool cli = st.range(2) != 0;
    SimulationOptions o;
    o.steps = 1000;
    o.twin = cli;
    o.reference = reference;
    for (auto _ : st) {
        FiguresObserver figures(sc.formation);
        std::vector<SimulationObserver*> obs;
        if (cli) obs.push_back(&figures);
        simulate(sc, o, obs);
        benchmark::DoNotOptimize(figures.figures().minDistance);
    }
    setRate(st, static_cast<double>(st.iterations()) * n * o.steps);
}

void BM_RunReference(benchmark::State& st) { wholeRun(st, true); }
void BM_RunFast(benchmark::State& st) { wholeRun(st, false); }

} // namespace

BENCHMARK(BM_StepReference)->ArgNames({"n", "avoid"})->ArgsProduct({{5, 100, 1000, 10000}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepFast)->ArgNames({"n", "avoid"})->ArgsProduct({{5, 100, 1000, 10000}, {0, 1}})->Unit(benchmark::kMicrosecond);
// Whole runs: the reference with avoidance at n = 10 000 (O(n^2) per step,
// ~minutes) is left out; its one-step figure above gives the ratio.
BENCHMARK(BM_RunReference)->ArgNames({"n", "avoid", "twin+figures"})
    ->Args({5, 0, 0})->Args({100, 0, 0})->Args({1000, 0, 0})->Args({10000, 0, 0})
    ->Args({5, 1, 0})->Args({100, 1, 0})->Args({1000, 1, 0})
    ->Args({10000, 0, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_RunFast)->ArgNames({"n", "avoid", "twin+figures"})
    ->ArgsProduct({{5, 100, 1000, 10000}, {0, 1}, {0}})
    ->Args({10000, 0, 1})->Args({10000, 1, 1})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
