// Analysis benchmarks: the Theorem 1 sum (21)-(22) at n = 5, 50, 200, 1000
// (theorem1Sum against the straightforward theorem1SumReference, in the same
// process) and the (C1)/(C2) check at n = 1000. Counters: terms/s (terms of
// the series) and the number of terms the stop rule needed.

#include "formation/analysis.h"
#include "formation/generate.h"
#include "formation/theorem1_reference.h"

#include <benchmark/benchmark.h>


using namespace formation;

namespace {

Scenario scenario(int n) {
    GenerateOptions g;
    g.robots = n;
    g.seed = 42;
    g.degree = 2;
    return generateScenario(g);
}

template <Theorem1Result (*Sum)(const Scenario&, const Theorem1Options&)>
void theorem1(benchmark::State& st) {
    const Scenario sc = scenario(static_cast<int>(st.range(0)));
    Theorem1Result r;
    long long terms = 0;  // summed over iterations
    for (auto _ : st) {
        r = Sum(sc, {});
        terms += r.terms;
        benchmark::DoNotOptimize(r.sum);
    }
    if (!r.finite) st.SkipWithError(r.reason.c_str());
    st.counters["terms/s"] = benchmark::Counter(static_cast<double>(terms), benchmark::Counter::kIsRate);
    st.counters["terms"] = r.terms;
}

void BM_Theorem1Reference(benchmark::State& st) { theorem1<&theorem1SumReference>(st); }
void BM_Theorem1Fast(benchmark::State& st) { theorem1<&theorem1Sum>(st); }

void BM_CheckC1C2(benchmark::State& st) {
    const Scenario sc = scenario(static_cast<int>(st.range(0)));
    for (auto _ : st) {
        const C1Result c1 = checkC1(sc);
        const C2Result c2 = checkC2(sc);
        benchmark::DoNotOptimize(c1.holds);
        benchmark::DoNotOptimize(c2.holds);
    }
    st.counters["robots/s"] = benchmark::Counter(static_cast<double>(st.iterations()) * st.range(0),
                                                 benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_Theorem1Reference)->ArgName("n")->Arg(5)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Theorem1Reference)->ArgName("n")->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Theorem1Fast)->ArgName("n")->Arg(5)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Theorem1Fast)->ArgName("n")->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_CheckC1C2)->ArgName("n")->Arg(1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
