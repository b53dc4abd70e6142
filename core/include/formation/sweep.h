#pragma once
// Sweeps: the analysis of formation/pipeline.h at every point of a grid of one
// or two scenario parameters (docs/cli.md, `sweep`; docs/analysis.md, "Sweeps").
// Each point is exactly `analyze` of the scenario with those values written in;
// the points run in parallel (oneTBB) and the result does not depend on the
// number of threads.

#include "formation/analysis.h"
#include "formation/scenario.h"

#include <atomic>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace formation {

/// A scenario parameter a sweep can vary, by its scenario key.
struct SweepParameter {
    const char* key;  ///< "kappa", ..., "rotation_divisions"
    const char* path;  ///< "controller.kappa": the field errors name
    bool integer;  ///< rotation_divisions: even integers 2..1024
    double (*get)(const Scenario&);
    void (*set)(Scenario&, double);
};

/// The sweepable parameters: every ParameterSpec (laws.h) and rotation_divisions.
std::span<const SweepParameter> sweepParameters();
/// nullptr for an unknown key.
const SweepParameter* findSweepParameter(std::string_view key);
/// Empty when `value` is allowed for the parameter (the file format's rules,
/// formation/rules.h), else the message naming the value.
std::string checkSweepValue(const SweepParameter& parameter, double value);

/// One axis of the grid.
struct SweepAxis {
    const SweepParameter* parameter = nullptr;
    std::vector<double> values;
};

/// count values from `from` to `to` inclusive, evenly spaced (count 1: from);
/// log: evenly spaced in ln (from, to > 0). The ends are exactly from and to.
/// Throws InputError("--from", ...) for a bad range.
std::vector<double> sweepRange(double from, double to, int count, bool log);
inline constexpr int kMaxSweepPoints = 1000000;

struct SweepOptions {
    bool run = true;  ///< simulate each point (the run's figures and the premises that need them)
    int steps = -1;  ///< horizon override as `analyze --steps`
    int threads = 0;  ///< 0: every core
    /// Only points whose settling_steps <= maxSettling compete for `best`.
    std::optional<int> maxSettling;
    const std::atomic<bool>* cancel = nullptr;  ///< raise to stop (throws Cancelled)
    /// Called after each finished point with (points done, points total), from any thread.
    std::function<void(int, int)> progress;
    int shardIndex = 0;  ///< 0-based: run only the points with index % shardCount == shardIndex
    int shardCount = 1;
};

struct SweepPoint {
    int index = 0;  ///< 0-based in the whole grid (the last axis varies fastest); files print it 1-based
    std::vector<double> values;  ///< one per axis
    /// Empty when the analysis ran; else its one-line error (an input or
    /// numerical error at this point; the other points still run).
    std::string error;
    Report report;
};

struct SweepResult {
    std::vector<const SweepParameter*> parameters;
    std::vector<std::vector<double>> axes;  ///< the grid's values per axis
    bool run = true;
    std::optional<int> maxSettling;
    int shardIndex = 0, shardCount = 1;
    std::vector<SweepPoint> points;  ///< in index order
    /// Position in `points` of the point with the smallest finite Theorem 1
    /// bound among those where (C1) and (C2) hold (and that settle in time).
    std::optional<std::size_t> best;
};

/// The scenario with the point's values written in (validated; throws InputError).
Scenario withValues(const Scenario& scenario, const std::vector<const SweepParameter*>& parameters,
                    const std::vector<double>& values);

/// Throws InputError for a value outside a parameter's limits (before any work)
/// and Cancelled; errors of single points are kept in SweepPoint::error.
SweepResult sweep(const Scenario& scenario, const std::vector<SweepAxis>& axes, const SweepOptions& options = {});

/// `best` of a result (also after merging shards): the smallest Theorem 1
/// bound among the points where it is guaranteed (theorem1_guaranteed: (C1),
/// (C2), sat never acting, avoidance off) and, with maxSettling, the worst-case
/// settling_steps <= maxSettling; null when there is none.
std::optional<std::size_t> bestPoint(const std::vector<SweepPoint>& points, std::optional<int> maxSettling);

/// The JSON `formation-cli sweep` prints (docs/cli.md).
std::string sweepToJson(const SweepResult& result);
/// One CSV row per point: the values, then the figures (docs/cli.md).
std::string sweepToCsv(const SweepResult& result);
/// Merges the JSON of every shard of one sweep into the JSON of the whole
/// sweep (as one run without --shard). Throws InputError naming the file.
std::string mergeSweepShards(const std::vector<std::pair<std::string, std::string>>& namedShardJson);
/// The CSV of a whole sweep (sweepToCsv's columns) from its JSON, e.g. a
/// merge of shards: equal byte for byte to sweepToCsv() of the one run.
std::string sweepCsvFromJson(const std::string& wholeSweepJson);

}  // namespace formation
