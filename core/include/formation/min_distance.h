#pragma once
// The minimum inter-robot distance over a run, min over t and i != j of
// ||x_i(t) - x_j(t)||_2, without a closest-pair search at every step: only
// pairs that can come closer than the best distance so far are examined.

#include "formation/neighbour_grid.h"

#include <cstdint>
#include <vector>

namespace formation {

class MinDistanceTracker {
public:
    /// Called for the positions of t = 0, 1, ... of one run (n fixed; best
    /// never increasing: the running minimum). When
    /// closestPair(x, y, n) of this step is < best, returns true with that
    /// distance and pair (first < second, ties to the lexicographically
    /// smallest), exactly as closestPair() gives them; otherwise false.
    ///
    /// How: at a full search (the first step, and whenever the bound below
    /// runs out) it keeps every pair within cut = best' + margin (best' the
    /// best after that step) and the positions. While every robot has moved
    /// by less than margin / 2 relative to robot 1 since then, a pair not kept
    /// is still farther apart than best' >= best, so the kept pairs decide.
    bool closer(const double* x, const double* y, int n, double best, double& d, int& first, int& second);

    /// Forgets the kept pairs (a new run starts).
    void reset() { valid_ = false; margin_ = 0.0; }

    /// Full closest-pair searches so far (for tests and benchmarks).
    int fullSearches() const { return fullSearches_; }

private:
    bool search(const double* x, const double* y, int n, double best, double& d, int& first, int& second);
    void collect(const double* x, const double* y, int n, double cut);

    NeighbourGrid grid_;
    int n_ = -1;
    bool valid_ = false;
    double margin_ = 0.0;      ///< cut - best' of the kept pairs
    double slack_ = 0.0;       ///< rounding allowance of the bound
    int steps_ = 0;            ///< steps since the last full search
    int fullSearches_ = 0;
    std::vector<double> rx_, ry_;          ///< positions at the last full search
    std::vector<std::uint64_t> pairs_;     ///< kept pairs i << 32 | j, i < j, sorted
};

} // namespace formation
