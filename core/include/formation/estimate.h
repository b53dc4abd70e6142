#pragma once
// An estimate of the performance index E of (19) from below: the sup over
// starts x(0) of sup_tau ||x(tau) - x*(tau)||_inf, taken over random starts
// near the desired formation and then raised by a local search. The method,
// its random stream and why shards merge exactly are in docs/estimate.md.

#include "formation/scenario.h"

#include <atomic>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace formation {

/// Share of the budget the local search spends (budget * 10 / 100, rounded down).
inline constexpr int kEstimateLocalPercent = 10;
/// Hill-climbing chains of the local search, started from the best valid random starts.
inline constexpr int kEstimateChains = 4;
/// Fine histogram bins per e-bar of (20); the reported histogram groups them.
inline constexpr int kEstimateFineBinsPerEbar = 1024;
/// Bins of the reported histogram (at most).
inline constexpr int kEstimateHistogramBins = 40;
inline constexpr long long kEstimateMaxSamples = 1000000000LL;
inline constexpr double kEstimateMaxSpread = 1e6;

struct EstimateOptions {
    long long samples = 10000;  ///< budget: random samples + local-search samples
    std::uint64_t seed = 1;
    double spread = 1.0;  ///< R: follower offsets uniform in [-R, R]^2
    int threads = 0;  ///< 0: every core
    int shardIndex = 0;  ///< 0-based; shards run the random phase only
    int shardCount = 1;
    /// Compared against instead of the Theorem 1 bound (a conjectured tighter
    /// bound; also how the tests reach the violation path).
    std::optional<double> bound;
    const std::atomic<bool>* cancel = nullptr;  ///< raise to stop (throws Cancelled)
    std::atomic<long long>* progress = nullptr;  ///< incremented once per evaluated sample
};

/// What happened to the samples of one phase.
struct EstimatePhase {
    long long samples = 0;
    long long valid = 0;  ///< sat_vbar never acted in either system (Sect. 4)
    long long saturated = 0;  ///< sat_vbar acted (not counted in the estimate)
    long long failed = 0;  ///< a state became non-finite (not counted)
    long long violations = 0;  ///< valid samples whose index exceeds the bound in force
    std::optional<double> max;  ///< largest index of a valid sample
};

/// A valid random sample: its index in the random stream and its score.
struct EstimateSample {
    long long index = 0;
    double score = 0.0;
};

/// Where the worst start came from.
struct EstimateOrigin {
    bool local = false;  ///< false: random sample `index`; true: chain `chain`, step `index`
    int chain = 0;
    long long index = 0;
};

struct EstimateResult {
    // What was asked (shards of one run agree on all of it).
    std::string scenarioJson;  ///< toJson of the scenario
    std::uint64_t seed = 1;
    double spread = 1.0;
    long long budget = 0;  ///< --samples
    int shardIndex = 0, shardCount = 1;
    bool complete = false;  ///< false for a shard (random phase of its part only)

    // Figures of the scenario itself.
    std::optional<double> theorem1Bound;
    std::optional<double> bound;  ///< the bound in force (Theorem 1's or the option's)
    bool boundFromOption = false;
    double quantizationErrorBound = 0.0;  ///< e-bar of (20)
    double fileIndex = 0.0;  ///< index of the start in the file
    bool fileSaturated = false;

    EstimatePhase random, local;
    int chains = 0;
    long long improvements = 0;  ///< accepted local-search steps that raised a chain's score
    std::vector<EstimateSample> top;  ///< best valid random samples, score desc then index asc
    /// Fine histogram of the valid indices: bin floor(score / fineWidth) -> count.
    double fineWidth = 0.0;
    std::map<long long, long long> fine, fineLocal;  ///< all valid samples / those of the local search

    std::optional<double> estimate;  ///< the largest valid index (e_estimate)
    std::vector<RobotPose> start;  ///< its start
    EstimateOrigin origin;

    long long samples() const { return random.samples + local.samples; }
    long long valid() const { return random.valid + local.valid; }
    long long violations() const { return random.violations + local.violations; }
};

struct EstimateHistogram {
    std::vector<double> edges;  ///< size counts.size() + 1, edges[0] = 0
    std::vector<long long> counts, localCounts;
};
/// At most kEstimateHistogramBins equal bins from 0 covering every valid index
/// (each bin a whole number of fine bins, so shards merge exactly).
EstimateHistogram estimateHistogram(const EstimateResult& result);

/// Random sample `index` of the stream `seed` (docs/estimate.md): the leader
/// at its start, follower i at x_1(0) + r_i1 + U[-R, R]^2, headings U(-pi, pi].
std::vector<RobotPose> estimateSampleStart(const Scenario& scenario, std::uint64_t seed, double spread,
                                           long long index);

/// Index (19) of one start over the scenario's horizon, or nullopt when sat
/// acted in either system or a state became non-finite.
std::optional<double> estimateScore(const Scenario& scenario, const std::vector<RobotPose>& start);

/// The whole estimate (shardCount = 1) or the random phase of one shard.
/// Throws InputError for an invalid scenario or option, Cancelled when cancelled.
EstimateResult estimateE(const Scenario& scenario, const EstimateOptions& options);

/// Shards of one run (any order) combined, then the local search: the same
/// result as one run over all samples. Throws InputError naming the shard
/// (by its position in `shards`) that does not fit.
EstimateResult mergeEstimates(std::vector<EstimateResult> shards, const EstimateOptions& options,
                              const std::vector<std::string>& names);

/// The JSON `formation-cli estimate` prints (docs/cli.md); a shard's carries
/// what --merge needs.
std::string estimateToJson(const EstimateResult& result);
/// Reads a shard written by estimateToJson. Throws InputError(path, message).
EstimateResult estimateFromJson(const std::string& text);

/// The scenario with its start replaced by the worst start.
Scenario withStart(const Scenario& scenario, const std::vector<RobotPose>& start);

}  // namespace formation
