// formation.simulate, analyze, estimate: the runs of formation-cli with their
// results as numpy arrays (simulate) or the CLI's JSON as dicts. Each releases
// the GIL while it computes.

#include "bindings.h"
#include "common.h"

#include "formation/analysis.h"
#include "formation/estimate.h"
#include "formation/simulator.h"
#include "formation/threads.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <optional>

namespace formation::python {

namespace {

/// Copies each frame's state (t = 0..N) and inputs (t = 0..N-1) of the
/// quantized system or of the twin into row t of caller-owned arrays; the
/// same values `formation-cli simulate --csv` (and --unquantized) prints.
class ArrayRecorder : public SimulationObserver {
public:
    struct Columns {
        double *x, *y, *theta, *u1, *u2;
        std::int8_t* u3;
    };
    ArrayRecorder(Columns c, bool twin) : c_(c), twin_(twin) {}

    void onFrame(const Frame& f) override {
        frames_.store(f.t, std::memory_order_relaxed);
        const LoopState& s = twin_ ? *f.twin : *f.state;
        const std::size_t n = static_cast<std::size_t>(s.size());
        const std::size_t row = static_cast<std::size_t>(f.t) * n;
        std::memcpy(c_.x + row, s.x.data(), n * sizeof(double));
        std::memcpy(c_.y + row, s.y.data(), n * sizeof(double));
        std::memcpy(c_.theta + row, s.theta.data(), n * sizeof(double));
        const StepInputs* in = twin_ ? f.twinInputs : f.inputs;
        if (!in) return;
        std::memcpy(c_.u1 + row, in->u1.data(), n * sizeof(double));
        std::memcpy(c_.u2 + row, in->u2.data(), n * sizeof(double));
        std::memcpy(c_.u3 + row, in->u3.data(), n * sizeof(std::int8_t));
    }
    bool needsTwinNorms() const override { return twin_; }
    /// The last t recorded (read by the progress callback while the run goes on).
    long long frames() const { return frames_.load(std::memory_order_relaxed); }

private:
    std::atomic<long long> frames_{0};
    Columns c_;
    bool twin_;
};

int stepsOf(const Scenario& sc, std::optional<long long> steps, const std::string& file) {
    if (!steps) return sc.steps;
    if (*steps < 1 || *steps > Limits::kMaxSteps)
        raiseValueError("steps: must be in 1.." + std::to_string(Limits::kMaxSteps) + ", got " +
                        std::to_string(*steps));
    translated(file, [&] {
        try {
            requireHorizonWithinLimits(sc, static_cast<int>(*steps));
        } catch (const InputError& e) {  // as formation-cli names its --steps override
            throw InputError("--steps " + std::to_string(*steps), e.message());
        }
    });
    return static_cast<int>(*steps);
}

void checkThreads(int threads) {
    if (threads < 0) raiseValueError("threads: must be >= 0 (0: every core), got " + std::to_string(threads));
}

py::dict simulatePy(const py::handle& scenario, bool quantized, std::optional<long long> stepsOverride,
                    const py::object& progress, int threads) {
    checkThreads(threads);
    const ScenarioArg arg = scenarioArg(scenario);
    const Scenario& sc = arg.scenario;
    const int steps = stepsOf(sc, stepsOverride, arg.file);
    translated(arg.file, [&] { requireValid(sc, false); });  // before allocating (n, steps) arrays
    const auto n = static_cast<py::ssize_t>(sc.robotCount());
    const py::ssize_t states = steps + 1;
    py::array_t<double> x({states, n}), y({states, n}), theta({states, n});
    py::array_t<double> u1({py::ssize_t{steps}, n}), u2({py::ssize_t{steps}, n});
    py::array_t<std::int8_t> u3({py::ssize_t{steps}, n});
    ArrayRecorder recorder({x.mutable_data(), y.mutable_data(), theta.mutable_data(), u1.mutable_data(),
                            u2.mutable_data(), u3.mutable_data()},
                           !quantized);
    SimulationOptions options;
    options.steps = steps;
    options.twin = !quantized;
    std::atomic<bool> cancel{false};
    options.cancel = &cancel;
    const auto poll = progressPoll(progress, [&] { return std::pair<long long, long long>(recorder.frames(), steps); });
    translated(arg.file, [&] {
        interruptible(cancel, poll, [&] { runOnThreads(threads, [&] { simulate(sc, options, {&recorder}); }); });
    });
    py::dict out;
    out["x"] = x;
    out["y"] = y;
    out["theta"] = theta;
    out["u1"] = u1;
    out["u2"] = u2;
    out["u3"] = u3;
    return out;
}

py::object analyzePy(const py::handle& scenario, std::optional<long long> stepsOverride, int threads) {
    checkThreads(threads);
    const ScenarioArg arg = scenarioArg(scenario);
    AnalysisOptions options;
    options.steps = stepsOf(arg.scenario, stepsOverride, arg.file);
    std::atomic<bool> cancel{false};
    options.cancel = &cancel;
    options.theorem1.cancel = &cancel;
    const Report report = translated(arg.file, [&] {
        return interruptible(cancel, {}, [&] {
            Report r;
            runOnThreads(threads, [&] { r = analyze(arg.scenario, options); });
            return r;
        });
    });
    if (!report.d1Note.empty()) warn("Lemma 1 does not apply: " + report.d1Note);
    if (!report.d1Caution.empty()) warn(report.d1Caution);
    return jsonLoads(reportToJson(report));
}

/// The JSON text of `formation-cli estimate` (a shard's carries what the merge needs).
std::string estimateJson(const py::handle& scenario, long long samples, unsigned long long seed, double spread,
                         std::pair<long long, long long> shard, int threads, std::optional<double> bound,
                         const py::object& progress) {
    if (samples < 1 || samples > kEstimateMaxSamples)
        raiseValueError("samples: must be in 1.." + std::to_string(kEstimateMaxSamples) + ", got " +
                        std::to_string(samples));
    if (shard.second < 1 || shard.second > 1000000 || shard.first < 0 || shard.first >= shard.second)
        raiseValueError("shard: expected (i, k) with 0 <= i < k <= 1000000, got (" + std::to_string(shard.first) +
                        ", " + std::to_string(shard.second) + ")");
    if (!(spread >= 0.0 && spread <= kEstimateMaxSpread))
        raiseValueError("spread: must be in 0.." + formatValue(kEstimateMaxSpread) + ", got " + formatValue(spread));
    if (bound && !(std::isfinite(*bound) && *bound >= 0.0))
        raiseValueError("bound: must be a finite number >= 0, got " + formatValue(*bound));
    if (threads < 0) raiseValueError("threads: must be >= 0 (0: every core), got " + std::to_string(threads));
    const ScenarioArg arg = scenarioArg(scenario);
    EstimateOptions options;
    options.samples = samples;
    options.seed = seed;
    options.spread = spread;
    options.shardIndex = static_cast<int>(shard.first);
    options.shardCount = static_cast<int>(shard.second);
    options.threads = threads;
    options.bound = bound;
    std::atomic<bool> cancel{false};
    std::atomic<long long> evaluated{0};
    options.cancel = &cancel;
    options.progress = &evaluated;
    const auto poll =
        progressPoll(progress, [&] { return std::pair<long long, long long>(evaluated.load(), samples); });
    const std::string json = translated(arg.file, [&] {
        try {
            return interruptible(cancel, poll, [&] { return estimateToJson(estimateE(arg.scenario, options)); });
        } catch (const InputError& e) {  // a check of an option ("--spread"): named by its keyword, as the CLI does
            if (e.path().rfind("--", 0) != 0) throw;
            raiseValueError(e.path().substr(2) + ": " + e.message());
        }
    });
    return json;
}

py::object estimatePy(const py::handle& scenario, long long samples, unsigned long long seed, double spread,
                      std::pair<long long, long long> shard, int threads, std::optional<double> bound,
                      const py::object& progress) {
    return jsonLoads(estimateJson(scenario, samples, seed, spread, shard, threads, bound, progress));
}

/// `formation-cli estimate --merge`: the shards' JSON texts (any order) combined, then the local search.
py::object mergeEstimatesPy(const std::vector<std::string>& shardJson, int threads) {
    if (threads < 0) raiseValueError("threads: must be >= 0 (0: every core), got " + std::to_string(threads));
    std::vector<std::string> names;
    for (std::size_t i = 0; i < shardJson.size(); ++i) names.push_back("shard " + std::to_string(i + 1));
    EstimateOptions options;
    options.threads = threads;
    std::atomic<bool> cancel{false};
    options.cancel = &cancel;
    const std::string json = translated("", [&] {
        std::vector<EstimateResult> shards;
        for (std::size_t i = 0; i < shardJson.size(); ++i) {
            try {
                shards.push_back(estimateFromJson(shardJson[i]));
            } catch (const InputError& e) {
                throw InputError(names[i], e.what());
            }
        }
        return interruptible(cancel, {},
                             [&] { return estimateToJson(mergeEstimates(std::move(shards), options, names)); });
    });
    return jsonLoads(json);
}

}  // namespace

void bindRuns(py::module_& m) {
    m.def("simulate", &simulatePy, py::arg("scenario"), py::arg("quantized") = true, py::arg("steps") = py::none(),
          py::arg("progress") = py::none(), py::arg("threads") = 0,
          "Runs (1), (6)-(9) for t = 0..N. Returns a dict of numpy arrays: x, y, theta (N+1, n) and u1, u2, u3 "
          "(N, n), the columns of `formation-cli simulate --csv`; quantized=False gives the unquantized twin's "
          "(as --unquantized). steps overrides the horizon like --steps; threads bounds the threads like --threads.");
    m.def("analyze", &analyzePy, py::arg("scenario"), py::arg("steps") = py::none(), py::arg("threads") = 0,
          "The dict of `formation-cli analyze` (docs/cli.md); threads bounds the threads like --threads.");
    m.def("estimate", &estimatePy, py::arg("scenario"), py::arg("samples"), py::arg("seed") = 1,
          py::arg("spread") = 1.0, py::arg("shard") = std::pair<long long, long long>{0, 1}, py::arg("threads") = 0,
          py::arg("bound") = py::none(), py::arg("progress") = py::none(),
          "The estimate of E (19) from below (docs/estimate.md): the dict of `formation-cli estimate`. "
          "shard=(i, k) runs the random phase of shard i (0-based) of k, as --shard i+1/k.");
    m.def("_estimate_json", &estimateJson, py::arg("scenario"), py::arg("samples"), py::arg("seed") = 1,
          py::arg("spread") = 1.0, py::arg("shard") = std::pair<long long, long long>{0, 1}, py::arg("threads") = 0,
          py::arg("bound") = py::none(), py::arg("progress") = py::none(),
          "estimate() as the JSON text of `formation-cli estimate` (for a shard: what _merge_estimates reads).");
    m.def("_merge_estimates", &mergeEstimatesPy, py::arg("shards"), py::arg("threads") = 0,
          "`formation-cli estimate --merge` of the shards' JSON texts: the dict of the unsharded estimate.");
    m.def(
        "_simulate_only",
        [](const py::handle& scenario) {
            const ScenarioArg arg = scenarioArg(scenario);
            SimulationOptions options;
            options.twin = false;
            translated(arg.file, [&] {
                py::gil_scoped_release release;
                simulate(arg.scenario, options, {});
            });
        },
        py::arg("scenario"), "simulate() without keeping anything (the baseline of the module's copying cost).");
}

}  // namespace formation::python
