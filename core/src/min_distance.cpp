#include "formation/min_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {

namespace {
constexpr int kSmall = 64;  // closestPair() compares all pairs up to here: no bookkeeping
}

bool MinDistanceTracker::closer(const double* x, const double* y, int n, double best, double& d, int& first,
                                int& second) {
    if (n <= kSmall || n != n_ || !valid_) return search(x, y, n, best, d, first, second);
    // Largest movement relative to robot 1 since the full search (|.|_1 >= |.|_2).
    const double* rx = rx_.data();
    const double* ry = ry_.data();
    const double ox = x[0] - rx[0], oy = y[0] - ry[0];
    double drift = 0.0;
    for (int i = 0; i < n; ++i) drift = std::max(drift, std::fabs(x[i] - rx[i] - ox) + std::fabs(y[i] - ry[i] - oy));
    // A pair not kept was more than best' + margin apart and has come closer
    // by at most 2 drift (NaN positions fail the test and search in full).
    if (!(2.0 * drift + slack_ < margin_)) return search(x, y, n, best, d, first, second);
    ++steps_;
    double best2 = std::numeric_limits<double>::infinity();
    std::uint64_t bp = 0;
    for (const std::uint64_t p : pairs_) {  // increasing (i, j): the first of equal d2 wins, as in closestPair
        const int i = static_cast<int>(p >> 32), j = static_cast<int>(p & 0xffffffffu);
        const double dx = x[i] - x[j], dy = y[i] - y[j];  // closestPair's expression
        const double d2 = dx * dx + dy * dy;
        if (d2 < best2) {
            best2 = d2;
            bp = p;
        }
    }
    const double dd = std::sqrt(best2);
    if (!(dd < best)) return false;
    d = dd;
    first = static_cast<int>(bp >> 32);
    second = static_cast<int>(bp & 0xffffffffu);
    return true;
}

bool MinDistanceTracker::search(const double* x, const double* y, int n, double best, double& d, int& first,
                                int& second) {
    int a = 0, b = 0;
    const double dd = closestPair(x, y, n, grid_, &a, &b);
    ++fullSearches_;
    const bool improved = dd < best;
    if (improved) {
        d = dd;
        first = a;
        second = b;
    }
    const double bestAfter = improved ? dd : best;
    valid_ = false;
    if (n <= kSmall || !std::isfinite(bestAfter)) return improved;
    // The margin: doubled when the last window was short and cheap, halved
    // when too many pairs were kept; it starts at half the mean spacing.
    double minX = x[0], maxX = x[0], minY = y[0], maxY = y[0], scale = 0.0;
    for (int i = 0; i < n; ++i) {
        minX = std::min(minX, x[i]); maxX = std::max(maxX, x[i]);
        minY = std::min(minY, y[i]); maxY = std::max(maxY, y[i]);
        scale = std::max({scale, std::fabs(x[i]), std::fabs(y[i])});
    }
    if (!std::isfinite(scale)) return improved;
    if (n != n_ || !(margin_ > 0.0)) {
        margin_ = 0.5 * std::max(maxX - minX, maxY - minY) / std::sqrt(static_cast<double>(n));
    } else if (steps_ < 8 && pairs_.size() < static_cast<std::size_t>(n) / 2) {
        margin_ *= 2.0;
    }
    margin_ = std::max(margin_, 1e-9 * (1.0 + scale));
    n_ = n;
    for (int tries = 0;; ++tries) {
        collect(x, y, n, bestAfter + margin_);
        if (pairs_.size() <= 4 * static_cast<std::size_t>(n) || tries == 8) break;
        margin_ *= 0.25;
    }
    // Rounding: the positions, differences and distances are each within a
    // few ulps; 1e-12 of the coordinates' size and 1e-9 of the cut cover them.
    slack_ = 1e-12 * (1.0 + scale) + 1e-9 * (bestAfter + margin_);
    rx_.assign(x, x + n);
    ry_.assign(y, y + n);
    steps_ = 0;
    valid_ = true;
    return improved;
}

void MinDistanceTracker::collect(const double* x, const double* y, int n, double cut) {
    pairs_.clear();
    const double cut2 = cut * cut;
    // Cells of side >= cut (with a margin for the rounding of the cell index):
    // every pair within cut is in the same or adjacent cells.
    grid_.build(x, y, n, cut * (1.0 + 1e-6));
    const int cols = grid_.columns(), rows = grid_.rows();
    auto keep = [&](int i, int j) {
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        if (dx * dx + dy * dy <= cut2)
            pairs_.push_back(static_cast<std::uint64_t>(std::min(i, j)) << 32 | static_cast<std::uint64_t>(std::max(i, j)));
    };
    static constexpr int kOff[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (int cy = 0; cy < rows; ++cy)
        for (int cx = 0; cx < cols; ++cx) {
            const int* b = grid_.cellBegin(cx, cy);
            const int* e = grid_.cellEnd(cx, cy);
            for (const int* p = b; p != e; ++p) {
                for (const int* q = p + 1; q != e; ++q) keep(*p, *q);
                for (const auto& o : kOff) {
                    const int nx = cx + o[0], ny = cy + o[1];
                    if (nx < 0 || nx >= cols || ny >= rows) continue;
                    for (const int* q = grid_.cellBegin(nx, ny), *qe = grid_.cellEnd(nx, ny); q != qe; ++q) keep(*p, *q);
                }
            }
        }
    std::sort(pairs_.begin(), pairs_.end());
}

} // namespace formation
