// The estimate of E (19): 10 000 samples of examples/fig07-proposed.json
// (n = 5, 120 steps) on every core against the single `analyze` run of the
// same file in the same process (target: at most 2 s wall time on a 2-core
// machine). Also one sample's run alone, the parts of its cost, and the
// estimate on one thread, to see where the time goes.

#include "formation/analysis.h"
#include "formation/estimate.h"
#include "formation/expression.h"
#include "formation/history.h"
#include "formation/scenario_io.h"
#include "formation/simulator.h"

#include <benchmark/benchmark.h>

using namespace formation;

namespace {

const Scenario& fig07() {
    static const Scenario sc = loadScenarioFile(FD_EXAMPLES_DIR "/fig07-proposed.json").scenario;
    return sc;
}

void BM_AnalyzeFig07(benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(analyze(fig07()).run.performanceIndex);
}

void BM_EstimateFig07(benchmark::State& st) {
    EstimateOptions o;
    o.samples = st.range(0);
    o.threads = static_cast<int>(st.range(1));  // 0: every core
    double e = 0.0;
    for (auto _ : st) e = *estimateE(fig07(), o).estimate;
    st.counters["e_estimate"] = e;
    st.counters["samples/s"] =
        benchmark::Counter(static_cast<double>(o.samples), benchmark::Counter::kIsIterationInvariantRate);
}

/// One sample as the estimate runs it (d_1(t) sampled once, the score observer).
void BM_OneSampleScore(benchmark::State& st) {
    const std::vector<RobotPose> start = estimateSampleStart(fig07(), 1, 1.0, 0);
    for (auto _ : st) benchmark::DoNotOptimize(estimateScore(fig07(), start));
}

/// The parts: the run with its twin and no observer, d_1(t) from the expressions, FiguresObserver.
void BM_SimulateTwinFig07(benchmark::State& st) {
    const std::vector<Vec2> d1 = sampleLeaderVelocity(fig07().leaderVelocity, fig07().steps);
    SimulationOptions so;
    if (st.range(0)) so.leaderVelocity = &d1;
    for (auto _ : st) simulate(fig07(), so, {});
}

void BM_SampleLeaderVelocityFig07(benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(sampleLeaderVelocity(fig07().leaderVelocity, fig07().steps));
}

void BM_SimulateFiguresFig07(benchmark::State& st) {
    const std::vector<Vec2> d1 = sampleLeaderVelocity(fig07().leaderVelocity, fig07().steps);
    SimulationOptions so;
    so.leaderVelocity = &d1;
    for (auto _ : st) {
        FiguresObserver f(fig07().formation);
        simulate(fig07(), so, {&f});
    }
}

}  // namespace

BENCHMARK(BM_AnalyzeFig07)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EstimateFig07)
    ->Args({10000, 0})
    ->Args({10000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_OneSampleScore)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimulateTwinFig07)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SampleLeaderVelocityFig07)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimulateFiguresFig07)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
