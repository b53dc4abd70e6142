// Suggestions (formation/suggest.h): the (C1) repair, the edge ranking (each
// figure equal to analyze() of the changed graph) and the kappa advice
// against the closed form of a graph without follower cycles.

#include "formation/error.h"
#include "formation/generate.h"
#include "formation/suggest.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace formation;
using formation::testing::fiveRobots;

namespace {

Report quick(const Scenario& sc) {
    AnalysisOptions o;
    o.simulate = false;
    return analyze(sc, o);
}

}  // namespace

TEST(C1Repair, OneEdgeIntoEachSourceGroupFromTheNearestReachableRobot) {
    // Reachable: 1, 2. Unreachable: {3, 4} (a cycle) and 5, which 4 feeds: one source group.
    Scenario sc = fiveRobots({{1, 2}, {3, 4}, {4, 3}, {4, 5}});
    auto edges = c1Repair(sc);
    ASSERT_EQ(edges.size(), 1u);
    // Paper formation: the nearest reachable robot to 3 or 4 in p decides the edge.
    double best = INFINITY;
    Edge expect{};
    for (int u : {2, 3})
        for (int r : {0, 1}) {
            const double d = std::hypot(sc.formation[u].x - sc.formation[r].x, sc.formation[u].y - sc.formation[r].y);
            if (d < best) best = d, expect = {r, u};
        }
    EXPECT_EQ(edges[0], expect);
    sc.edges.push_back(edges[0]);
    EXPECT_TRUE(checkC1(sc).holds);
}

TEST(C1Repair, TwoUnreachableGroupsTwoEdges) {
    Scenario sc = fiveRobots({{1, 2}, {4, 3}, {3, 4}});  // {3, 4} and {5}
    const auto edges = c1Repair(sc);
    ASSERT_EQ(edges.size(), 2u);
    for (const Edge& e : edges) sc.edges.push_back(e);
    EXPECT_TRUE(checkC1(sc).holds);
    EXPECT_TRUE(c1Repair(sc).empty());
}

TEST(RankEdges, EveryFigureIsAnalyzeOfTheChangedGraph) {
    const Scenario sc = paperExample();
    const EdgeRanking r = rankEdges(sc, 100);
    EXPECT_EQ(r.candidates, 4 * 4 - 5);  // edges into followers not present
    ASSERT_FALSE(r.additions.empty());
    for (const EdgeEffect& e : r.additions) {
        Scenario changed = sc;
        changed.edges.push_back(e.edge);
        const Report a = quick(changed);
        EXPECT_EQ(e.theorem1Bound, a.theorem1Bound);
        EXPECT_EQ(e.kappaMax, a.c2.kappaMax);
        EXPECT_EQ(e.settlingSteps, a.settlingSteps);
        EXPECT_LT(*e.theorem1Bound, *r.theorem1Bound);  // improvements only
    }
    for (std::size_t k = 1; k < r.additions.size(); ++k)
        EXPECT_LE(*r.additions[k - 1].theorem1Bound, *r.additions[k].theorem1Bound);
    // 1 -> 4 (robot 4 also observes the leader) is the best: the same ranking as analyze on each.
    EXPECT_EQ(r.additions.front().edge, (Edge{0, 3}));
    for (const EdgeEffect& e : r.removals) {
        Scenario changed = sc;
        std::erase(changed.edges, e.edge);
        EXPECT_EQ(e.theorem1Bound, quick(changed).theorem1Bound);
    }
    EXPECT_EQ(rankEdges(sc, 2).additions.size(), 2u);
}

TEST(RankEdges, NotComputedAboveTheLimit) {
    GenerateOptions g;
    g.robots = kImproveMaxRobots + 1;
    const EdgeRanking r = rankEdges(generateScenario(g), 5);
    EXPECT_FALSE(r.computed);
    EXPECT_NE(r.note.find("not computed above"), std::string::npos);
    EXPECT_TRUE(r.additions.empty());
}

TEST(AdviseKappa, SettleWithinTIsTheClosedFormBoundary) {
    // No follower cycle: rho(M) = 1 - kappa and the bound grows with kappa. By
    // the rate the answer is the smallest kappa with (1 - kappa)^60 <= 0.01;
    // in the worst case kappa = 0.07388 settles in 77 steps.
    const Scenario sc = paperExample();
    KappaTarget t;
    t.maxSettling = 60;
    const KappaAdvice worst = adviseKappa(sc, t);
    if (worst.best) {  // the worst case needs a larger kappa than the rate
        EXPECT_LE(*worst.settlingSteps, 60);
        EXPECT_TRUE(worst.guaranteed);
        EXPECT_GT(*worst.best, 1.0 - std::pow(0.01, 1.0 / 60));
    } else {
        EXPECT_NE(worst.note.find("guaranteed"), std::string::npos);
    }
    t.rate = true;
    const KappaAdvice a = adviseKappa(sc, t);
    ASSERT_TRUE(a.best);
    const double exact = 1.0 - std::pow(0.01, 1.0 / 60);  // 0.07388
    EXPECT_NEAR(*a.best, exact, 1e-4 * exact);
    EXPECT_GE(*a.best, exact * (1 - 1e-12));  // on the feasible side
    EXPECT_EQ(a.rateSteps, 60);
    EXPECT_EQ(a.settlingSteps, 77);
    EXPECT_TRUE(a.guaranteed);
    Scenario at = sc;
    at.controller.kappa = *a.best;
    EXPECT_EQ(a.theorem1Bound, quick(at).theorem1Bound);
    EXPECT_NEAR(*a.theorem1Bound, 1.306, 5e-4);
    EXPECT_EQ(a.currentSettling, 116);
    EXPECT_EQ(a.currentRate, 90);
    EXPECT_EQ(a.currentBound, quick(sc).theorem1Bound);
    // Worst case 80: the crossing of the worst case, guaranteed there.
    t.rate = false;
    t.maxSettling = 80;
    const KappaAdvice w80 = adviseKappa(sc, t);
    ASSERT_TRUE(w80.best);
    EXPECT_LE(*w80.settlingSteps, 80);
    EXPECT_TRUE(w80.guaranteed);
    at.controller.kappa = *w80.best * (1 - 2e-4);
    EXPECT_GT(*quick(at).settlingSteps, 80);
    // 20 steps: met from kappa = 0.2, where sat acts from t = 0 (no longer advised).
    t.maxSettling = 20;
    const KappaAdvice fast = adviseKappa(sc, t);
    EXPECT_FALSE(fast.best);
    EXPECT_NE(fast.note.find("guaranteed"), std::string::npos);
}

/// The cycle 1->2->3->4->2 (kappa_max = 0.231), in formation with a still
/// leader: sat never acts, Theorem 1 is guaranteed at every kappa.
Scenario stillCycle() {
    Scenario sc = paperExample();
    sc.robots.resize(4);
    sc.formation.resize(4);
    for (std::size_t i = 0; i < 4; ++i) sc.robots[i] = {sc.formation[i].x, sc.formation[i].y, 0.0};
    sc.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 1}};
    sc.leaderVelocity = {"0", "0"};
    return sc;
}

TEST(AdviseKappa, NarrowFeasibleIntervalsOnTheCycleAreFound) {
    const Scenario sc = stillCycle();
    KappaTarget t;
    t.rate = true;
    for (int T : {41, 42, 43}) {  // rate-feasible only on narrow intervals the 48-point grid misses
        t.maxSettling = T;
        const KappaAdvice a = adviseKappa(sc, t);
        ASSERT_TRUE(a.best) << T << ": " << a.note;
        EXPECT_LE(*a.rateSteps, T);
        if (T == 41) {
            EXPECT_GE(*a.best, 0.11182);  // rho(M) <= 0.01^(1/41) on [0.111825, 0.11820]
            EXPECT_LE(*a.best, 0.11821);
        }
    }
    t.rate = false;
    for (int T : {56, 57}) {  // the worst case's minimum, 56, is met near kappa = 0.109-0.110
        t.maxSettling = T;
        const KappaAdvice a = adviseKappa(sc, t);
        ASSERT_TRUE(a.best) << T << ": " << a.note;
        EXPECT_LE(*a.settlingSteps, T);
        EXPECT_TRUE(a.guaranteed);
    }
    t.maxSettling = 55;
    const KappaAdvice none = adviseKappa(sc, t);
    EXPECT_FALSE(none.best);
    EXPECT_NE(none.note.find("56"), std::string::npos);
}

TEST(AdviseKappa, BoundTargetIsTheLargestKappaBelowIt) {
    const Scenario sc = paperExample();
    KappaTarget t;
    t.maxBound = 1.3;
    const KappaAdvice a = adviseKappa(sc, t);
    ASSERT_TRUE(a.best);
    EXPECT_LE(*a.theorem1Bound, 1.3);
    Scenario above = sc;
    above.controller.kappa = *a.best * (1 + 2e-4);  // just past the answer: the bound exceeds X
    EXPECT_GT(*quick(above).theorem1Bound, 1.3);
    t.maxBound = 1.0;  // below the bound's limit as kappa -> 0 (1.183)
    EXPECT_FALSE(adviseKappa(sc, t).best);
}

TEST(AdviseKappa, NotForTheExistingLawAndBadTargets) {
    Scenario sc = paperExample();
    KappaTarget t;
    EXPECT_THROW(adviseKappa(sc, t), InputError);
    t.maxSettling = 60;
    sc.controller.law = Law::Existing;
    const KappaAdvice a = adviseKappa(sc, t);
    EXPECT_FALSE(a.applicable);
    EXPECT_FALSE(a.best);
}

TEST(RankEdges, WithoutABoundTheNoteNamesTheFailingPremise) {
    Scenario sc = paperExample();
    // Followers 3 and 4 observe only each other (a closed group) and follower 5 no robot: (C1) fails and
    // no tail can be certified (a follower without in-neighbours alone would still give a finite series).
    sc.edges = {{0, 1}, {3, 2}, {2, 3}};
    const EdgeRanking r = rankEdges(sc, 3);
    ASSERT_FALSE(r.theorem1Bound);
    EXPECT_NE(r.boundNote.find("(C1) fails"), std::string::npos) << r.boundNote;
    const EdgeRanking ok = rankEdges(paperExample(), 3);
    ASSERT_TRUE(ok.theorem1Bound);
    EXPECT_EQ(ok.boundNote, "");
}
