#include "formation/neighbour_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {

namespace {

struct Box {
    double minX, maxX, minY, maxY;
};

/// The bounding box of the finite points (minX > maxX when there is none).
Box finiteBox(const double* x, const double* y, int n) {
    Box b{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
        b.minX = std::min(b.minX, x[i]);
        b.maxX = std::max(b.maxX, x[i]);
        b.minY = std::min(b.minY, y[i]);
        b.maxY = std::max(b.maxY, y[i]);
    }
    return b;
}

}  // namespace

int NeighbourGrid::cellX(double x) const {
    const double c = std::floor((x - minX_) * inv_);
    if (!(c >= 0.0)) return c < 0.0 ? -1 : 0;  // NaN maps to cell 0 (never used for outliers)
    return c >= cols_ ? cols_ : static_cast<int>(c);
}

int NeighbourGrid::cellY(double y) const {
    const double c = std::floor((y - minY_) * inv_);
    if (!(c >= 0.0)) return c < 0.0 ? -1 : 0;
    return c >= rows_ ? rows_ : static_cast<int>(c);
}

void NeighbourGrid::build(const double* x, const double* y, int n, double cellSize) {
    outliers_.clear();
    const auto [minX, maxX, minY, maxY] = finiteBox(x, y, n);
    cols_ = rows_ = 0;
    if (!(minX <= maxX)) {  // no finite point
        for (int i = 0; i < n; ++i) outliers_.push_back(i);
        return;
    }
    minX_ = minX;
    minY_ = minY;
    const double maxCells = 2.0 * n + 64.0;
    double side = (cellSize > 0.0 && std::isfinite(cellSize)) ? cellSize : 1.0;
    for (;;) {
        const double cx = std::floor((maxX - minX) / side) + 1.0, cy = std::floor((maxY - minY) / side) + 1.0;
        if (cx * cy <= maxCells) {
            cols_ = static_cast<int>(cx);
            rows_ = static_cast<int>(cy);
            break;
        }
        side = std::max(side * 2.0, std::sqrt((maxX - minX) * (maxY - minY) / maxCells));
    }
    side_ = side;
    inv_ = 1.0 / side;
    const std::size_t cells = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
    start_.assign(cells + 1, 0);
    cellOf_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
            cellOf_[i] = -1;
            outliers_.push_back(i);
            continue;
        }
        const int c = static_cast<int>(cellIndex(std::min(cellX(x[i]), cols_ - 1), std::min(cellY(y[i]), rows_ - 1)));
        cellOf_[i] = c;
        ++start_[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    items_.resize(static_cast<std::size_t>(start_[cells]));
    // Stable counting sort: indices within a cell stay increasing. start_[c]
    // is used as the insertion cursor and restored afterwards.
    for (int i = 0; i < n; ++i)
        if (cellOf_[i] >= 0) items_[static_cast<std::size_t>(start_[cellOf_[i]]++)] = i;
    for (std::size_t c = cells; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
}

double closestPair(const double* x, const double* y, int n, NeighbourGrid& grid, int* first, int* second) {
    double best2 = std::numeric_limits<double>::infinity();
    int bi = 0, bj = 0;
    auto consider = [&](int i, int j) {  // i < j
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        const double d2 = dx * dx + dy * dy;
        if (d2 < best2 || (d2 == best2 && (i < bi || (i == bi && j < bj)))) {
            best2 = d2;
            bi = i;
            bj = j;
        }
    };
    if (n < 2) return best2;
    if (n <= 64) {
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) consider(i, j);
    } else {
        const auto [minX, maxX, minY, maxY] = finiteBox(x, y, n);
        // A pair closer than the cell side h lies in the same or adjacent
        // cells, so the answer is exact once the best pair found is within h
        // (ties included: every pair at distance <= h is examined).
        double h = std::max(maxX - minX, maxY - minY) / std::sqrt(static_cast<double>(n));
        if (!(h > 0.0) || !std::isfinite(h)) h = 1.0;
        for (;;) {
            grid.build(x, y, n, h);
            h = grid.cellSide();
            const int cols = grid.columns(), rows = grid.rows();
            for (int cy = 0; cy < rows; ++cy)
                for (int cx = 0; cx < cols; ++cx) {
                    const int* b = grid.cellBegin(cx, cy);
                    const int* e = grid.cellEnd(cx, cy);
                    for (const int* p = b; p != e; ++p) {
                        for (const int* q = p + 1; q != e; ++q) consider(*p, *q);
                        // Half of the 8 neighbours: each unordered pair of cells once.
                        static constexpr int kOff[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
                        for (const auto& o : kOff) {
                            const int nx = cx + o[0], ny = cy + o[1];
                            if (nx < 0 || nx >= cols || ny >= rows) continue;
                            for (const int *q = grid.cellBegin(nx, ny), *qe = grid.cellEnd(nx, ny); q != qe; ++q)
                                consider(std::min(*p, *q), std::max(*p, *q));
                        }
                    }
                }
            // (1 - 1e-9): a pair at distance ~h split by rounding of the cell index.
            const double safe = h * (1.0 - 1e-9);
            if (best2 <= safe * safe || grid.columns() * static_cast<long long>(grid.rows()) <= 1) break;
            h *= 4.0;
        }
    }
    if (first) *first = bi;
    if (second) *second = bj;
    return std::sqrt(best2);
}

}  // namespace formation
