// formation.sweep: the analysis at every point of a grid of scenario
// parameters (formation/sweep.h), as the points of `formation-cli sweep`.

#include "bindings.h"
#include "common.h"

#include "formation/sweep.h"

#include <pybind11/stl.h>

#include <optional>

namespace formation::python {

namespace {

std::string parameterNames() {
    std::string names;
    for (const SweepParameter& p : sweepParameters()) names += (names.empty() ? "" : ", ") + std::string(p.key);
    return names;
}

/// The grid {key: [values]} as axes, in the dict's order (the last varies fastest).
std::vector<SweepAxis> axesOf(const py::dict& grid) {
    if (grid.empty()) raiseValueError("grid: needs at least one parameter, e.g. {\"kappa\": [0.02, 0.05]}");
    std::vector<SweepAxis> axes;
    for (const auto& [k, v] : grid) {
        if (!py::isinstance<py::str>(k))
            raiseValueError("grid: the keys are parameter names (" + parameterNames() + ")");
        const std::string key = k.cast<std::string>();
        const SweepParameter* p = findSweepParameter(key);
        if (!p) raiseValueError("grid: unknown parameter '" + key + "' (one of " + parameterNames() + ")");
        SweepAxis axis{p, {}};
        if (py::isinstance<py::str>(v) || !py::isinstance<py::iterable>(v))
            raiseValueError("grid: " + key + ": expected a list of numbers");
        for (const py::handle item : py::reinterpret_borrow<py::iterable>(v)) {
            double value = 0.0;
            try {
                if (py::isinstance<py::bool_>(item) || py::isinstance<py::str>(item)) throw py::cast_error();
                value = py::float_(py::reinterpret_borrow<py::object>(item)).cast<double>();
            } catch (const std::exception&) {
                raiseValueError("grid: " + key + ": expected numbers, got " +
                                py::str(py::type::of(item).attr("__name__")).cast<std::string>());
            }
            const std::string bad = checkSweepValue(*p, value);
            if (!bad.empty()) raiseValueError(std::string(p->path) + ": " + bad);
            axis.values.push_back(value);
        }
        if (axis.values.empty()) raiseValueError("grid: " + key + " has no values");
        axes.push_back(std::move(axis));
    }
    return axes;
}

/// The JSON text of `formation-cli sweep` (a shard's is what mergeSweepShards reads).
std::string sweepJson(const py::handle& scenario, const py::dict& grid, bool run, std::optional<long long> steps,
                      int threads, std::optional<int> maxSettling, std::pair<long long, long long> shard,
                      const py::object& progress) {
    const std::vector<SweepAxis> axes = axesOf(grid);
    if (steps && (*steps < 1 || *steps > Limits::kMaxSteps))
        raiseValueError("steps: must be in 1.." + std::to_string(Limits::kMaxSteps) + ", got " +
                        std::to_string(*steps));
    if (threads < 0) raiseValueError("threads: must be >= 0 (0: every core), got " + std::to_string(threads));
    if (maxSettling && *maxSettling < 1)
        raiseValueError("max_settling: must be >= 1, got " + std::to_string(*maxSettling));
    if (shard.second < 1 || shard.second > 1000000 || shard.first < 0 || shard.first >= shard.second)
        raiseValueError("shard: expected (i, k) with 0 <= i < k <= 1000000, got (" + std::to_string(shard.first) +
                        ", " + std::to_string(shard.second) + ")");
    const ScenarioArg arg = scenarioArg(scenario);
    SweepOptions options;
    options.run = run;
    options.steps = steps ? static_cast<int>(*steps) : -1;
    options.threads = threads;
    options.maxSettling = maxSettling;
    options.shardIndex = static_cast<int>(shard.first);
    options.shardCount = static_cast<int>(shard.second);
    std::atomic<bool> cancel{false};
    std::atomic<long long> done{0}, total{0};
    options.cancel = &cancel;
    options.progress = [&](int d, int t) {  // from any thread, in any order: keep the largest
        total.store(t);
        long long seen = done.load();
        while (d > seen && !done.compare_exchange_weak(seen, d)) {}
    };
    const auto poll =
        progressPoll(progress, [&] { return std::pair<long long, long long>(done.load(), total.load()); });
    const std::string json = translated(arg.file, [&] {
        try {
            if (options.steps > 0) requireHorizonWithinLimits(arg.scenario, options.steps);
            return interruptible(cancel, poll, [&] { return sweepToJson(sweep(arg.scenario, axes, options)); });
        } catch (const InputError& e) {  // the grid's own checks ("--param"): not the file's
            if (e.path().rfind("--", 0) != 0) throw;
            raiseValueError("grid: " + e.message());
        }
    });
    return json;
}

py::object sweepPy(const py::handle& scenario, const py::dict& grid, bool run, std::optional<long long> steps,
                   int threads, std::optional<int> maxSettling, std::pair<long long, long long> shard,
                   const py::object& progress) {
    return jsonLoads(sweepJson(scenario, grid, run, steps, threads, maxSettling, shard, progress))["points"];
}

/// `formation-cli sweep --merge` of the shards' JSON texts (any order): the points of the whole sweep.
py::object mergeSweepShardsPy(const std::vector<std::string>& shardJson) {
    std::vector<std::pair<std::string, std::string>> named;
    for (std::size_t i = 0; i < shardJson.size(); ++i)
        named.emplace_back("shard " + std::to_string(i + 1), shardJson[i]);
    const std::string json = translated("", [&] { return mergeSweepShards(named); });
    return jsonLoads(json)["points"];
}

}  // namespace

void bindSweep(py::module_& m) {
    m.def("sweep", &sweepPy, py::arg("scenario"), py::arg("grid"), py::arg("run") = true, py::arg("steps") = py::none(),
          py::arg("threads") = 0, py::arg("max_settling") = py::none(),
          py::arg("shard") = std::pair<long long, long long>{0, 1}, py::arg("progress") = py::none(),
          "The analysis at every point of the grid {parameter: [values], ...} (the last parameter varies fastest): "
          "the list of points of `formation-cli sweep` (docs/cli.md), each a dict with the point's values and the "
          "figures of `analyze` (or its one-line error). run=False skips the simulation (--no-run); shard=(i, k) "
          "runs the points with index % k == i (--shard i+1/k).");
    m.def("_sweep_json", &sweepJson, py::arg("scenario"), py::arg("grid"), py::arg("run") = true,
          py::arg("steps") = py::none(), py::arg("threads") = 0, py::arg("max_settling") = py::none(),
          py::arg("shard") = std::pair<long long, long long>{0, 1}, py::arg("progress") = py::none(),
          "sweep() as the JSON text of `formation-cli sweep` (for a shard: what _merge_sweep_shards reads).");
    m.def("_merge_sweep_shards", &mergeSweepShardsPy, py::arg("shards"),
          "`formation-cli sweep --merge` of the shards' JSON texts: the points of the whole sweep.");
}

}  // namespace formation::python
