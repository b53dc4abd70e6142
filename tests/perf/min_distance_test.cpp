// MinDistanceTracker and FiguresObserver's minimum distance equal a closest
// pair search at every step (distance, pair and t compared with ==).
#include "formation/generate.h"
#include "formation/history.h"
#include "formation/min_distance.h"
#include "formation/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace formation;

namespace {

/// The running minimum the straightforward way: closestPair at every step.
struct Expected {
    double d = std::numeric_limits<double>::infinity();
    int t = 0, a = 0, b = 0;
};

} // namespace

// Points that drift, jitter, jump now and then and contract towards a point
// (so that the minimum keeps falling), in teams of 65 .. 3000.
TEST(MinDistanceTracker, EqualsClosestPairEveryStep) {
    for (const int n : {65, 400, 3000}) {
        std::mt19937_64 rng(static_cast<unsigned long long>(n));
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::vector<double> x(n), y(n);
        for (int i = 0; i < n; ++i) { x[i] = 50.0 * u(rng); y[i] = 20.0 * u(rng); }
        MinDistanceTracker tracker;
        NeighbourGrid grid;
        Expected e;
        int updates = 0;
        for (int t = 0; t < 400; ++t) {
            int a = 0, b = 0;
            const double ref = closestPair(x.data(), y.data(), n, grid, &a, &b);
            const bool want = ref < e.d;
            double d = -1.0;
            int p = -1, q = -1;
            const bool got = tracker.closer(x.data(), y.data(), n, e.d, d, p, q);
            ASSERT_EQ(got, want) << "n=" << n << " t=" << t;
            if (want) {
                ASSERT_EQ(d, ref) << "n=" << n << " t=" << t;
                ASSERT_EQ(p, a);
                ASSERT_EQ(q, b);
                e = {ref, t, a, b};
                ++updates;
            }
            const double jitter = t % 50 == 7 ? 2.0 : 0.01 * (1 + t % 5);
            const double shrink = t < 200 ? 0.995 : 1.0;
            for (int i = 0; i < n; ++i) {
                x[i] = shrink * x[i] + 0.3 + jitter * u(rng);  // a common drift the bound subtracts
                y[i] = shrink * y[i] - 0.1 + jitter * u(rng);
            }
            if (t == 300) x[1] = x[0], y[1] = y[0] + 1e-300;  // a tie-breaking near-zero distance
        }
        EXPECT_GT(updates, 3) << n;
        EXPECT_LT(tracker.fullSearches(), 400) << n;  // the kept pairs decided some steps
    }
}

TEST(MinDistanceTracker, FiguresEqualAClosestPairPerStep) {
    for (const auto& [n, avoid] : {std::pair{5, false}, std::pair{300, true}, std::pair{2000, false}}) {
        GenerateOptions g;
        g.robots = n;
        g.seed = 77u + static_cast<unsigned>(n);
        Scenario sc = generateScenario(g);
        sc.avoidance.enabled = avoid;
        sc.steps = 400;
        History h;
        FiguresObserver figures(sc.formation);
        simulate(sc, {}, {&h, &figures});
        Expected e;
        NeighbourGrid grid;
        for (int t = 0; t <= sc.steps; ++t) {
            std::vector<double> x(n), y(n);
            for (int i = 0; i < n; ++i) { x[i] = h.x(t, i); y[i] = h.y(t, i); }
            int a = 0, b = 0;
            const double d = closestPair(x.data(), y.data(), n, grid, &a, &b);
            if (d < e.d) e = {d, t, a, b};
        }
        const RunFigures& f = figures.figures();
        EXPECT_EQ(f.minDistance, e.d) << n;
        EXPECT_EQ(f.minDistanceTime, e.t) << n;
        EXPECT_EQ(f.minDistancePair[0], e.a) << n;
        EXPECT_EQ(f.minDistancePair[1], e.b) << n;
    }
}
