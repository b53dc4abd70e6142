#pragma once
// Observers that keep what a run produced: the full history (for the GUI and
// the CSV writer) and the running figures of the analysis.

#include "formation/csv_writer.h"
#include "formation/neighbour_grid.h"
#include "formation/simulator.h"

#include <ostream>
#include <vector>

namespace formation {

/// Every state and input of a run, row-major [t * n + i].
class History : public SimulationObserver {
public:
    void onFrame(const Frame& frame) override;
    bool needsTwinNorms() const override { return false; }  ///< keeps the twin's positions and v only

    int robotCount() const { return n_; }
    int steps() const { return steps_; }  ///< N: states exist for t = 0..N
    bool hasTwin() const { return !tx_.empty(); }

    double x(int t, int i) const { return x_[idx(t, i)]; }
    double y(int t, int i) const { return y_[idx(t, i)]; }
    double theta(int t, int i) const { return th_[idx(t, i)]; }
    Vec2 position(int t, int i) const { return {x(t, i), y(t, i)}; }
    Vec2 twinPosition(int t, int i) const { return {tx_[idx(t, i)], ty_[idx(t, i)]}; }
    /// Inputs exist for t = 0..N-1.
    Input input(int t, int i) const;
    Vec2 velocity(int t, int i) const { return {vx_[idx(t, i)], vy_[idx(t, i)]}; }
    Vec2 twinVelocity(int t, int i) const { return {tvx_[idx(t, i)], tvy_[idx(t, i)]}; }
    bool saturated(int t, int i) const { return sat_[idx(t, i)] != 0; }

    /// ||x(t) - x*(t)||_inf over all 2n coordinates (needs the twin).
    double twinDeviation(int t) const;
    /// Minimum inter-robot distance ||x_i(t) - x_j(t)||_2 at t (inf for n < 2).
    double minDistance(int t) const;

private:
    std::size_t idx(int t, int i) const { return static_cast<std::size_t>(t) * n_ + i; }
    int n_ = 0;
    int steps_ = -1;
    std::vector<double> x_, y_, th_, tx_, ty_;
    std::vector<double> u1_, u2_, vx_, vy_, tvx_, tvy_;
    std::vector<std::int8_t> u3_;
    std::vector<std::uint8_t> sat_;
};

/// The figures of a run the analysis reports, computed while it streams.
struct RunFigures {
    double performanceIndex = 0.0;  ///< max_tau ||x(tau) - x*(tau)||_inf (19)
    int performanceIndexTime = 0;
    bool saturated = false;  ///< sat_vbar acted at some t (Sect. 4 assumption)
    int firstSaturationTime = -1;
    double minDistance = 0.0;  ///< min over t, i != j of ||x_i - x_j||_2
    int minDistanceTime = 0;
    int minDistancePair[2] = {0, 0};
    double finalFormationError = 0.0;  ///< max_i ||x_i(N) - x_1(N) - (p_i - p_1)||_inf
};

class FiguresObserver : public SimulationObserver {
public:
    explicit FiguresObserver(std::vector<Vec2> formation) : formation_(std::move(formation)) {}
    void onFrame(const Frame& frame) override;
    bool needsTwinNorms() const override { return false; }
    const RunFigures& figures() const { return figures_; }

private:
    std::vector<Vec2> formation_;
    RunFigures figures_;
    NeighbourGrid grid_;  ///< reused by the per-step minimum distance
};

/// Smallest pairwise distance among the points, with the pair (i < j; ties to
/// the lexicographically smallest). Uniform grid, O(n) expected. +inf for n < 2.
double closestPair(const double* x, const double* y, int n, int* first = nullptr, int* second = nullptr);

}  // namespace formation
