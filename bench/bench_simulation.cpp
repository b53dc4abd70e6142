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

#include <charconv>
#include <cmath>
#include <string>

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
        if constexpr (std::is_same_v<Stepper, FastStepper>)
            FastStepper::advance(s, in);
        else
            FormationController::advance(s, in);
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
void wholeRun(benchmark::State& st, bool reference, bool concurrent = true) {
    const int n = static_cast<int>(st.range(0));
    const Scenario sc = scenario(n, st.range(1) != 0);
    const bool cli = st.range(2) != 0;
    SimulationOptions o;
    o.steps = 1000;
    o.twin = cli;
    o.reference = reference;
    o.concurrent = concurrent;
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
void BM_RunOneThread(benchmark::State& st) { wholeRun(st, false, false); }

}  // namespace

BENCHMARK(BM_StepReference)
    ->ArgNames({"n", "avoid"})
    ->ArgsProduct({{5, 100, 1000, 10000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepFast)
    ->ArgNames({"n", "avoid"})
    ->ArgsProduct({{5, 100, 1000, 10000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
// Whole runs: the reference with avoidance at n = 10 000 (O(n^2) per step,
// ~minutes) is left out; its one-step figure above gives the ratio.
BENCHMARK(BM_RunReference)
    ->ArgNames({"n", "avoid", "twin+figures"})
    ->Args({5, 0, 0})
    ->Args({100, 0, 0})
    ->Args({1000, 0, 0})
    ->Args({10000, 0, 0})
    ->Args({5, 1, 0})
    ->Args({100, 1, 0})
    ->Args({1000, 1, 0})
    ->Args({10000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_RunFast)
    ->ArgNames({"n", "avoid", "twin+figures"})
    ->ArgsProduct({{5, 100, 1000, 10000}, {0, 1}, {0}})
    ->Args({5, 0, 1})
    ->Args({10000, 0, 1})
    ->Args({10000, 1, 1})
    ->Unit(benchmark::kMillisecond);
// What `formation-cli simulate` runs (twin + figures) beside the stepper alone,
// interleaved so that both see the same moment of the shared machine.
BENCHMARK(BM_RunFast)
    ->Name("BM_CliVsStepper")
    ->ArgNames({"n", "avoid", "twin+figures"})
    ->Args({10000, 0, 0})
    ->Args({10000, 0, 1})
    ->Args({5, 0, 0})
    ->Args({5, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3);

void appendNumber(std::string& b, double v) {
    char buf[32];
    b.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
void appendInt(std::string& b, long long v) {
    char buf[24];
    b.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
/// The rows of one frame as the CSV writer formatted them before (the same bytes).
void oldCsvRows(std::ostream& out, std::string& b, int t, const LoopState& s, const StepInputs* in) {
    for (int i = 0; i < s.size(); ++i) {
        appendInt(b, t);
        b += ',';
        appendInt(b, i + 1);
        b += ',';
        appendNumber(b, s.x[i]);
        b += ',';
        appendNumber(b, s.y[i]);
        b += ',';
        appendNumber(b, s.theta[i]);
        b += ',';
        if (in) {
            appendNumber(b, in->u1[i]);
            b += ',';
            appendNumber(b, in->u2[i]);
            b += ',';
            appendInt(b, in->u3[i]);
        } else {
            b += ",,";
        }
        b += '\n';
        if (b.size() > (1u << 16)) {
            out.write(b.data(), static_cast<std::streamsize>(b.size()));
            b.clear();
        }
    }
}

// The CSV formatter alone: 50 recorded frames at n = 10 000 fed to a CsvWriter
// whose stream only counts bytes (wall time: the rows are formatted on the
// writer's thread). Counter bytes_per_second.
void BM_CsvFormat(benchmark::State& st) {
    const int n = static_cast<int>(st.range(0));
    Scenario sc = scenario(n, false);
    sc.steps = 50;
    History h;
    simulate(sc, {}, {&h});
    struct Count : std::streambuf {
        std::size_t bytes = 0;
        std::streamsize xsputn(const char*, std::streamsize k) override {
            bytes += static_cast<std::size_t>(k);
            return k;
        }
        int overflow(int c) override {
            ++bytes;
            return c;
        }
    } sink;
    std::ostream out(&sink);
    LoopState s(sc.robots);
    StepInputs in;
    in.resize(n);
    std::vector<std::pair<LoopState, StepInputs>> frames;
    for (int t = 0; t <= sc.steps; ++t) {
        for (int i = 0; i < n; ++i) {
            s.x[i] = h.x(t, i);
            s.y[i] = h.y(t, i);
            s.theta[i] = h.theta(t, i);
            if (t < sc.steps) {
                const Input u = h.input(t, i);
                in.u1[i] = u.u1;
                in.u2[i] = u.u2;
                in.u3[i] = static_cast<std::int8_t>(u.u3);
            }
        }
        frames.emplace_back(s, in);
    }
    const bool old = st.range(1) != 0;
    std::string buffer;
    for (auto _ : st) {
        if (old) {  // the formatting before: every field through to_chars into a std::string
            out << "t,robot,x,y,theta,u1,u2,u3\n";
            for (int t = 0; t <= sc.steps; ++t)
                oldCsvRows(out, buffer, t, frames[static_cast<std::size_t>(t)].first,
                           t < sc.steps ? &frames[static_cast<std::size_t>(t)].second : nullptr);
            out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
            buffer.clear();
            continue;
        }
        CsvWriter csv(out, false);
        for (int t = 0; t <= sc.steps; ++t) {
            Frame f;
            f.t = t;
            f.steps = sc.steps;
            f.state = &frames[static_cast<std::size_t>(t)].first;
            f.inputs = t < sc.steps ? &frames[static_cast<std::size_t>(t)].second : nullptr;
            csv.onFrame(f);
        }
    }
    st.counters["bytes_per_second"] = benchmark::Counter(static_cast<double>(sink.bytes), benchmark::Counter::kIsRate);
}
// Rates per CPU second of the whole process (both threads of the new writer).
BENCHMARK(BM_CsvFormat)
    ->ArgNames({"n", "old"})
    ->Args({10000, 1})
    ->Args({10000, 0})
    ->Args({10000, 1})
    ->Args({10000, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

// The run's three streams concurrently (n >= kConcurrentRobots, the default)
// against the same run on one thread, interleaved; wall time, since the point
// is to use the second core.
BENCHMARK(BM_RunOneThread)
    ->Name("BM_StreamsOneThread")
    ->ArgNames({"n", "avoid", "twin+figures"})
    ->Args({10000, 0, 1})
    ->Args({2000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(3);
BENCHMARK(BM_RunFast)
    ->Name("BM_StreamsConcurrent")
    ->ArgNames({"n", "avoid", "twin+figures"})
    ->Args({10000, 0, 1})
    ->Args({2000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(3);

BENCHMARK_MAIN();
