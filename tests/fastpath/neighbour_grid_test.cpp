// NeighbourGrid and the grid closest pair against brute force.

#include "formation/neighbour_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace formation;

namespace {

struct Points {
    std::vector<double> x, y;
    int n() const { return static_cast<int>(x.size()); }
};

Points randomPoints(int n, std::uint64_t seed, double extent, bool lattice = false) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, extent);
    Points p;
    for (int i = 0; i < n; ++i) {
        if (lattice) {  // many exact ties and duplicates
            p.x.push_back(std::floor(u(rng)) * 0.25);
            p.y.push_back(std::floor(u(rng)) * 0.25);
        } else {
            p.x.push_back(u(rng));
            p.y.push_back(u(rng));
        }
    }
    return p;
}

double bruteClosest(const Points& p, int* a, int* b) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < p.n(); ++i)
        for (int j = i + 1; j < p.n(); ++j) {
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
            const double d2 = dx * dx + dy * dy;
            if (d2 < best) {
                best = d2;
                *a = i;
                *b = j;
            }
        }
    return std::sqrt(best);
}

}  // namespace

TEST(NeighbourGrid, CandidatesCoverEveryPointWithinRadius) {
    NeighbourGrid grid;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const Points p = randomPoints(400, seed, seed % 2 ? 5.0 : 500.0);
        const double r = 0.3 * static_cast<double>(seed);
        grid.build(p.x.data(), p.y.data(), p.n(), r);
        EXPECT_LE(static_cast<double>(grid.columns()) * grid.rows(), 2.0 * p.n() + 64.0);
        for (int i = 0; i < p.n(); ++i) {
            std::vector<int> fromGrid, brute;
            grid.forEachCandidate(p.x[i], p.y[i], r, [&](int j) {
                const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
                if (dx * dx + dy * dy <= r * r) fromGrid.push_back(j);
            });
            for (int j = 0; j < p.n(); ++j) {
                const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
                if (dx * dx + dy * dy <= r * r) brute.push_back(j);
            }
            std::sort(fromGrid.begin(), fromGrid.end());
            ASSERT_EQ(fromGrid, brute) << "point " << i << ", seed " << seed;
        }
    }
}

TEST(NeighbourGrid, NonFinitePointsAreOutliers) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> x{0.0, std::nan(""), 1.0}, y{0.0, 0.0, inf};
    NeighbourGrid grid;
    grid.build(x.data(), y.data(), 3, 0.5);
    EXPECT_EQ(grid.outliers(), (std::vector<int>{1, 2}));
    int count = 0;
    grid.forEachCandidate(0.0, 0.0, 10.0, [&](int) { ++count; });
    EXPECT_EQ(count, 1);
}

TEST(ClosestPair, MatchesBruteForce) {
    NeighbourGrid grid;
    for (int n : {2, 3, 64, 65, 200, 1500}) {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            for (bool lattice : {false, true}) {
                const Points p = randomPoints(n, seed * 31 + n, lattice ? 40.0 : 10.0, lattice);
                int a = -1, b = -1, ga = -1, gb = -1;
                const double want = bruteClosest(p, &a, &b);
                const double got = closestPair(p.x.data(), p.y.data(), p.n(), grid, &ga, &gb);
                ASSERT_EQ(got, want) << "n = " << n << ", seed " << seed;
                EXPECT_EQ(ga, a);  // ties: the lexicographically smallest pair, like brute force
                EXPECT_EQ(gb, b);
            }
        }
    }
}

TEST(ClosestPair, SparseSetWithOneClosePairAndFarOutlier) {
    Points p = randomPoints(300, 9, 1000.0);
    p.x.push_back(p.x[17] + 1e-6);
    p.y.push_back(p.y[17]);
    p.x.push_back(1e8);
    p.y.push_back(-1e8);
    NeighbourGrid grid;
    int a = 0, b = 0;
    EXPECT_NEAR(closestPair(p.x.data(), p.y.data(), p.n(), grid, &a, &b), 1e-6, 1e-12);
    EXPECT_EQ(a, 17);
    EXPECT_EQ(b, 300);
    EXPECT_TRUE(std::isinf(closestPair(p.x.data(), p.y.data(), 1, grid)));
}
