// The design assistant: a 100-point kappa sweep with runs (every point the
// whole analyze: quick, run and dense stages) at n = 5 and n = 50 on generated
// scenarios (`formation-cli generate --robots N --seed 3`, 1000 steps),
// against the single-point analyze of the same scenario in the same run;
// the edge ranking of `suggest` and the kappa advice on the paper's example.
// Targets: the sweep in <= 0.2 s at n = 5 and <= 2 s at n = 50 on 2 cores.

#include "formation/analysis.h"
#include "formation/generate.h"
#include "formation/suggest.h"
#include "formation/sweep.h"

#include <benchmark/benchmark.h>

using namespace formation;

namespace {

Scenario generated(int n) {
    GenerateOptions g;
    g.robots = n;
    g.seed = 3;
    return generateScenario(g);
}

void BM_AnalyzeOnePoint(benchmark::State& st) {
    const Scenario sc = generated(static_cast<int>(st.range(0)));
    for (auto _ : st) benchmark::DoNotOptimize(analyze(sc).theorem1Bound);
}

void BM_KappaSweep100(benchmark::State& st) {
    const Scenario sc = generated(static_cast<int>(st.range(0)));
    const std::vector<SweepAxis> axes{{findSweepParameter("kappa"), sweepRange(0.005, 0.5, 100, true)}};
    SweepOptions o;
    o.threads = static_cast<int>(st.range(1));
    for (auto _ : st) benchmark::DoNotOptimize(sweep(sc, axes, o).best);
    st.counters["points/s"] =
        benchmark::Counter(static_cast<double>(st.iterations()) * 100.0, benchmark::Counter::kIsRate);
}

void BM_RankEdges(benchmark::State& st) {
    const Scenario sc = st.range(0) == 5 ? paperExample() : generated(static_cast<int>(st.range(0)));
    for (auto _ : st) benchmark::DoNotOptimize(rankEdges(sc, 5).candidates);
}

void BM_AdviseKappa(benchmark::State& st) {
    const Scenario sc = paperExample();
    KappaTarget t;
    t.maxSettling = 60;
    for (auto _ : st) benchmark::DoNotOptimize(adviseKappa(sc, t).best);
}

}  // namespace

BENCHMARK(BM_AnalyzeOnePoint)->Arg(5)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KappaSweep100)
    ->Args({5, 1})
    ->Args({5, 2})
    ->Args({50, 1})
    ->Args({50, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RankEdges)->Arg(5)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AdviseKappa)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
