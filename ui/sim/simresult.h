#pragma once
// The immutable result of one simulation + analysis run for a scenario
// snapshot. Shared through shared_ptr<const SimResult>, so views can keep it
// and scrub through t without copying or recomputing anything.

#include "formation/analysis.h"
#include "formation/history.h"
#include "formation/scenario.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

namespace fd {

/// Centre distance below which two robot bodies touch (metres): the core's
/// robot width (the paper gives no size).
inline constexpr double kRobotBodyWidth = formation::kRobotWidth;

/// Per-t series derived from the history once, in the worker.
struct SimSeries {
    std::vector<double> twinDeviation;  ///< ||x(t) - x*(t)||_inf, t = 0..N (empty without twin)
    std::vector<double> minDistance;  ///< min_{i != j} ||x_i(t) - x_j(t)||_2, t = 0..N
    /// ||x_i(t) - x_1(t) - (p_i - p_1)||_inf for the first kMaxFormationSeries
    /// followers: formationError[k] is robot k + 2 (1-based), t = 0..N.
    std::vector<std::vector<double>> formationError;
    std::vector<double> maxFormationError;  ///< max over all followers, t = 0..N
    /// The twin's tracking error max_i ||x*_i(t) - x*_1(t) - r_i1||_inf, t = 0..N
    /// (empty without the twin): what Lemma 1, eq. (13), bounds.
    std::vector<double> maxTwinFormationError;
    /// Desired leader trajectory x_1(0) + sum_{tau < t} d_1(tau), t = 0..N.
    std::vector<formation::Vec2> desiredLeader;
    /// Measured max_{t,i} ||g(theta_i, u_i) - v_i||_inf, the quantization error
    /// e_i(t) that Lemma 2, eq. (20), bounds.
    double maxQuantizationError = 0.0;
    /// Collision times: t where minDistance < kRobotBodyWidth.
    std::vector<int> collisionTimes;
    static constexpr int kMaxFormationSeries = 20;
};

struct SimResult {
    std::uint64_t generation = 0;
    formation::Scenario scenario;  ///< the snapshot this result belongs to

    /// One-line reason when the scenario could not be analysed at all
    /// (invalid input); then hasReport is false and history is null.
    QString error;
    bool hasReport = false;
    formation::Report report;  ///< report.run / report.simulated filled from the run
    /// False for the early result sent before Lemma 1 and Theorem 1 (the slow
    /// dense parts) are computed; the final result of the same generation follows.
    bool complete = true;
    /// True for the quick result sent after (C1), (C2) and the other cheap figures of a large
    /// run, before its simulation: no history yet, the run's rows are being computed.
    bool simulating = false;

    /// Null when the simulation failed; simError says why (e.g. a state that
    /// became non-finite at t).
    std::shared_ptr<const formation::History> history;
    QString simError;
    SimSeries series;
    double elapsedMs = 0.0;

    bool ok() const { return error.isEmpty(); }
    int steps() const { return history ? history->steps() : 0; }
};

using SimResultPtr = std::shared_ptr<const SimResult>;

}  // namespace fd
