#pragma once
// The design assistant's suggestions (docs/analysis.md, "Suggestions"):
// the fewest edges that make (C1) hold, the edges whose addition (or removal)
// changes the Theorem 1 bound most, and the kappa for a stated target
// (settle within T steps, or E <= X), found by a bracketing search.

#include "formation/analysis.h"
#include "formation/scenario.h"

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace formation {

/// (C1) repair: one edge into each source component of the unreachable
/// followers (a strongly connected group no other unreachable follower
/// reaches), from the reachable robot nearest to it in the desired formation
/// (ties: the smaller indices). Empty when (C1) holds. Edges are 0-based.
std::vector<Edge> c1Repair(const Scenario& scenario);

/// The figures of one graph change, each equal to `analyze` of the changed file.
struct EdgeEffect {
    Edge edge;  ///< 0-based
    std::optional<double> theorem1Bound;
    std::optional<double> kappaMax;
    std::optional<int> settlingSteps;
    bool c1 = false, c2 = false;
    /// Theorem 1 guaranteed on the changed graph (a run of the kept suggestions: sat never acts).
    bool guaranteed = false;
    std::string note;  ///< why not guaranteed
};

struct EdgeRanking {
    std::optional<double> theorem1Bound;  ///< of the scenario as it is
    /// Why theorem1Bound is empty (the failing premise: (C1), (C2), or the series), else empty.
    std::string boundNote;
    std::vector<EdgeEffect>
        additions;  ///< best first (smallest finite bound; then by kappa_max); only those below theorem1Bound
    std::vector<EdgeEffect> removals;  ///< the removals that hurt least, first
    int candidates = 0;  ///< additions tried
    /// False above kImproveMaxRobots robots (note says why): one Theorem 1 sum
    /// per candidate would take hours; the lists are then empty.
    bool computed = true;
    std::string note;
};

/// Above this many robots, the candidate additions are the kImproveNearest
/// robots nearest to each follower in the desired formation, not every pair.
inline constexpr int kImproveAllPairsRobots = 60;
inline constexpr int kImproveNearest = 6;
/// Above this many robots the edges are not ranked (some 6 n Theorem 1 sums of size n).
inline constexpr int kImproveMaxRobots = 200;
/// An addition is an improvement when it lowers the bound by more than this (relative).
inline constexpr double kImproveRelative = 1e-6;

/// Ranks every candidate edge into a follower (edges into the leader do
/// nothing) by the Theorem 1 bound after adding it (keeping those that lower
/// it, with (C1) and (C2) holding), and every present edge by
/// the bound after removing it; keeps the `top` best of each. Quick and dense
/// stages only (the bound does not need the run). oneTBB over the candidates;
/// `progress(done, total)` after each candidate, from any thread;
/// the order does not depend on the threads. Throws InputError, Cancelled.
EdgeRanking rankEdges(const Scenario& scenario, int top, int threads = 0, const std::atomic<bool>* cancel = nullptr,
                      const std::function<void(int, int)>& progress = {});

/// A target for kappa: exactly one of the two.
struct KappaTarget {
    /// Settle within T steps in the worst case (settling_steps): the smallest
    /// bound among those where Theorem 1 is guaranteed.
    std::optional<int> maxSettling;
    /// With maxSettling: judge by rate_steps = ceil(ln 0.01 / ln rho(M)) instead (tests, comparisons).
    bool rate = false;
    std::optional<double> maxBound;  ///< E <= X: fastest settling among those
};

struct KappaAdvice {
    bool applicable = true;  ///< false: the law has no kappa (note says why)
    std::string note;
    std::optional<double> kappaMax;  ///< of (C2), the range searched is (0, kappa_max)
    std::optional<double> best;  ///< null when no kappa meets the target
    std::optional<double> theorem1Bound;  ///< at best
    std::optional<int> settlingSteps;  ///< at best: the certified worst case (Report::settlingSteps)
    std::optional<int> rateSteps;  ///< at best: ceil(ln 0.01 / ln rho(M))
    std::optional<double> transientPeak;  ///< at best: max_t ||T^t||_inf
    std::optional<double> rho;  ///< rho(M) at best
    /// Theorem 1 is guaranteed at best (the advice only picks such kappa; note
    /// says why when no kappa meeting the target is).
    bool guaranteed = false;
    /// The scenario's own kappa, for "now 90 steps, E <= 1.266".
    double current = 0.0;
    std::optional<double> currentBound;
    std::optional<int> currentSettling;
    std::optional<int> currentRate;
    int evaluations = 0;  ///< Theorem 1 sums computed
};

/// The kappa of (9) that meets `target`, to 1e-4 relative (docs/analysis.md).
/// Throws InputError (bad target, invalid scenario), Cancelled.
KappaAdvice adviseKappa(const Scenario& scenario, const KappaTarget& target, const std::atomic<bool>* cancel = nullptr);

/// The JSON of `formation-cli suggest` (docs/cli.md): c1_repair, improve,
/// remove, kappa (null without a target).
std::string suggestionsToJson(const Scenario& scenario, const std::vector<Edge>& repair, const EdgeRanking& ranking,
                              const std::optional<KappaAdvice>& kappa);

}  // namespace formation
