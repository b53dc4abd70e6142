// The blocked Theorem 1 sum against the straightforward reference.

#include "formation/analysis.h"
#include "formation/error.h"
#include "formation/generate.h"
#include "theorem1_oracles.h"

#include <gtest/gtest.h>

#include <atomic>

using namespace formation;

namespace {
void expectSame(const Scenario& sc) {
    const Theorem1Result fast = theorem1Sum(sc), ref = theorem1SumReference(sc);
    ASSERT_EQ(fast.finite, ref.finite) << fast.reason << " / " << ref.reason;
    EXPECT_NEAR(fast.sum, ref.sum, 1e-9 * std::max(1.0, ref.sum));
    EXPECT_NEAR(fast.partialSum, ref.partialSum, 1e-9 * std::max(1.0, ref.partialSum));
    EXPECT_NEAR(fast.terms, ref.terms, 1);  // a borderline stop may differ by one term (rounding of the sums)
    EXPECT_EQ(fast.reason.substr(0, 18), ref.reason.substr(0, 18));
}
}  // namespace

TEST(Theorem1Fast, MatchesReferenceOnRandomScenarios) {
    for (int n : {1, 2, 5, 17, 40, 90}) {
        for (std::uint64_t seed : {1u, 2u}) {
            GenerateOptions g;
            g.robots = n;
            g.seed = seed;
            g.degree = static_cast<int>(seed) + 1;
            Scenario sc = generateScenario(g);
            expectSame(sc);
            sc.controller.law = Law::Existing;
            expectSame(sc);
        }
    }
}

TEST(Theorem1Fast, MatchesReferenceWithCyclesAndDivergence) {
    GenerateOptions g;
    g.robots = 30;
    g.seed = 3;
    Scenario sc = generateScenario(g);
    sc.edges.push_back({20, 5});  // a cycle among the followers
    sc.edges.push_back({29, 10});
    expectSame(sc);
    sc.controller.kappa = 1.9;  // far above kappa_max: diverges
    expectSame(sc);
    EXPECT_FALSE(theorem1Sum(sc).finite);
}

TEST(Theorem1Fast, MatchesReferenceWithRelabelledRobots) {
    // Followers observing robots with larger indices: the column order of the
    // blocks is not the index order.
    GenerateOptions g;
    g.robots = 45;
    g.seed = 8;
    Scenario sc = generateScenario(g);
    const int n = sc.robotCount();
    auto relabel = [n](int i) { return i == 0 ? 0 : n - i; };
    for (Edge& e : sc.edges) e = {relabel(e.from), relabel(e.to)};
    expectSame(sc);
    sc.controller.law = Law::Existing;
    expectSame(sc);
}

TEST(Theorem1Fast, ProgressAndCancel) {
    GenerateOptions g;
    g.robots = 60;
    Scenario sc = generateScenario(g);
    int calls = 0;
    Theorem1Options o;
    o.progress = [&](int terms, double) {
        ++calls;
        return terms < 100;
    };
    EXPECT_THROW(theorem1Sum(sc, o), Cancelled);
    EXPECT_GE(calls, 2);
    std::atomic<bool> cancel{true};
    Theorem1Options c;
    c.cancel = &cancel;
    EXPECT_THROW(theorem1Sum(sc, c), Cancelled);
}

TEST(Theorem1Fast, RowsEqualColumnsOnGeneratedScenariosAndTrees) {
    // The row version (theorem1Sum) against the column version it replaced, on
    // `formation-cli generate --robots N --seed 3` scenarios (degree 2) and trees (degree 1).
    for (int degree : {2, 1}) {
        GenerateOptions g;
        g.robots = 600;
        g.seed = 3;
        g.degree = degree;
        const Scenario sc = generateScenario(g);
        const Theorem1Result rows = theorem1Sum(sc), cols = theorem1SumColumns(sc);
        ASSERT_TRUE(rows.finite && cols.finite) << rows.reason << " / " << cols.reason;
        EXPECT_NEAR(rows.sum, cols.sum, 1e-9 * cols.sum) << degree;
        EXPECT_NEAR(rows.terms, cols.terms, 1) << degree;
    }
}
