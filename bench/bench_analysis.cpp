// Analysis benchmarks: the Theorem 1 sum (21)-(22) at n = 5, 50, 200, 1000
// (theorem1Sum against the straightforward theorem1SumReference, in the same
// process) and the (C1)/(C2) check at n = 1000. Counters: terms/s (terms of
// the series) and the number of terms the stop rule needed.
// At scale (`formation-cli generate --robots N --seed 3`, degree 2): the row
// version theorem1Sum against the column version theorem1SumColumns (the
// previous fast path) at n = 200 .. 2000, theorem1Sum alone at n = 10 000 and
// on a 10 000-robot tree, Lemma 1 likewise; the cycle 1->2->3->4->2, 4->5 at
// kappa = 0.999 kappa_max.

#include "formation/analysis.h"
#include "formation/generate.h"
#include "theorem1_oracles.h"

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
    st.counters["robots/s"] =
        benchmark::Counter(static_cast<double>(st.iterations()) * st.range(0), benchmark::Counter::kIsRate);
}

Scenario generated(int n, int degree) {
    GenerateOptions g;
    g.robots = n;
    g.seed = 3;
    g.degree = degree;
    return generateScenario(g);
}

template <Theorem1Result (*Sum)(const Scenario&, const Theorem1Options&)>
void theorem1AtScale(benchmark::State& st) {
    const Scenario sc = generated(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
    Theorem1Result r;
    for (auto _ : st) {
        r = Sum(sc, {});
        benchmark::DoNotOptimize(r.sum);
    }
    if (!r.finite) st.SkipWithError(r.reason.c_str());
    st.counters["terms"] = r.terms;
}
void BM_Theorem1ColumnsScale(benchmark::State& st) { theorem1AtScale<&theorem1SumColumns>(st); }
void BM_Theorem1RowsScale(benchmark::State& st) { theorem1AtScale<&theorem1Sum>(st); }

void BM_Lemma1Scale(benchmark::State& st) {
    const Scenario sc = generated(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
    std::optional<double> b;
    for (auto _ : st) {
        b = lemma1Bound(sc, 0.03);
        benchmark::DoNotOptimize(b);
    }
    if (!b) st.SkipWithError("singular");
}

void BM_Theorem1NearKappaMax(benchmark::State& st) {
    Scenario sc = paperExample();
    sc.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 1}, {3, 4}};  // 1->2->3->4->2, 4->5
    sc.controller.kappa = static_cast<double>(st.range(0)) / 1000.0 * *checkC2(sc).kappaMax;
    Theorem1Result r;
    for (auto _ : st) {
        r = theorem1Sum(sc, {});
        benchmark::DoNotOptimize(r.sum);
    }
    if (!r.finite) st.SkipWithError(r.reason.c_str());
    st.counters["terms"] = r.terms;
}

}  // namespace

BENCHMARK(BM_Theorem1Reference)->ArgName("n")->Arg(5)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Theorem1Reference)->ArgName("n")->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Theorem1Fast)->ArgName("n")->Arg(5)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Theorem1Fast)->ArgName("n")->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_CheckC1C2)->ArgName("n")->Arg(1000)->Unit(benchmark::kMillisecond);

// Scale: (robots, degree); degree 1 is a tree (every follower one in-neighbour).
// CPU time of the whole process (the row version runs on threads); Time is wall time.
BENCHMARK(BM_Theorem1ColumnsScale)
    ->ArgNames({"n", "deg"})
    ->Args({200, 2})
    ->Args({1000, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Theorem1RowsScale)
    ->ArgNames({"n", "deg"})
    ->Args({200, 2})
    ->Args({1000, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Theorem1ColumnsScale)
    ->ArgNames({"n", "deg"})
    ->Args({2000, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Theorem1RowsScale)
    ->ArgNames({"n", "deg"})
    ->Args({2000, 2})
    ->Args({10000, 2})
    ->Args({10000, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Lemma1Scale)
    ->ArgNames({"n", "deg"})
    ->Args({2000, 2})
    ->Args({10000, 2})
    ->Args({10000, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Theorem1NearKappaMax)->ArgName("permille")->Arg(990)->Arg(999)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
