#pragma once
// A uniform grid over a point set, rebuilt in O(n) without allocation once
// its buffers have grown. Used for the neighbours N'_i(x) of the collision
// avoidance term (10)-(11) and for the per-step minimum distance.

#include <cstdint>
#include <vector>

namespace formation {

class NeighbourGrid {
public:
    /// Buckets the n points into square cells of side >= cellSize (the side
    /// grows when the bounding box would need more than about 2n + 64 cells).
    /// Within a cell the indices are increasing. Non-finite points are left
    /// out (listed by outliers()). cellSize must be > 0.
    void build(const double* x, const double* y, int n, double cellSize);

    double cellSide() const { return side_; }
    int columns() const { return cols_; }
    int rows() const { return rows_; }
    /// Indices of the points in cell (cx, cy); empty outside the grid.
    const int* cellBegin(int cx, int cy) const { return items_.data() + start_[cellIndex(cx, cy)]; }
    const int* cellEnd(int cx, int cy) const { return items_.data() + start_[cellIndex(cx, cy) + 1]; }
    int cellX(double x) const;
    int cellY(double y) const;
    const std::vector<int>& outliers() const { return outliers_; }

    /// Calls f(j) for every point j (any order) whose cell may hold a point
    /// within `radius` of (px, py); the caller tests the distance.
    template <class F>
    void forEachCandidate(double px, double py, double radius, F&& f) const {
        if (cols_ == 0) return;
        const int x0 = clampX(cellX(px - radius)), x1 = clampX(cellX(px + radius));
        const int y0 = clampY(cellY(py - radius)), y1 = clampY(cellY(py + radius));
        for (int cy = y0; cy <= y1; ++cy)
            for (int cx = x0; cx <= x1; ++cx)
                for (const int *p = cellBegin(cx, cy), *e = cellEnd(cx, cy); p != e; ++p) f(*p);
    }

private:
    std::size_t cellIndex(int cx, int cy) const {
        return static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(cx);
    }
    int clampX(int c) const { return c < 0 ? 0 : (c >= cols_ ? cols_ - 1 : c); }
    int clampY(int c) const { return c < 0 ? 0 : (c >= rows_ ? rows_ - 1 : c); }

    double minX_ = 0.0, minY_ = 0.0, side_ = 1.0, inv_ = 1.0;
    int cols_ = 0, rows_ = 0;
    std::vector<int> start_;  ///< size cells + 1
    std::vector<int> items_;  ///< point indices grouped by cell
    std::vector<int> cellOf_;  ///< cell of each point, -1 for outliers
    std::vector<int> outliers_;
};

/// Smallest pairwise distance among the points, with the pair (first < second).
/// Ties go to the lexicographically smallest pair. O(n) expected with the grid
/// (which is rebuilt in `grid`, so a caller can reuse its buffers). +inf for n < 2.
double closestPair(const double* x, const double* y, int n, NeighbourGrid& grid, int* first = nullptr,
                   int* second = nullptr);

}  // namespace formation
