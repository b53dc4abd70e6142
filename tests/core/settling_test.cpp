// rho(M) and settling_steps (docs/analysis.md, "Settling") against M of (12)
// built entry by entry and its eigenvalues from Eigen.

#include "formation/analysis.h"
#include "test_support.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

using namespace formation;
using formation::testing::fiveRobots;

namespace {

/// The twin's tracking matrix built from its definition: M of (12) for (9),
/// I - k L_ff for (5), on the followers.
double directRadius(const Scenario& sc) {
    const int n = sc.robotCount(), f = n - 1;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (const Edge& e : sc.edges) A(e.to, e.from) = 1.0;
    Eigen::MatrixXd DA = Eigen::MatrixXd::Zero(f, f), DL = Eigen::MatrixXd::Zero(f, f), L = DL;
    for (int i = 1; i < n; ++i) {
        const double deg = A.row(i).sum();
        for (int j = 1; j < n; ++j) {
            L(i - 1, j - 1) = (i == j ? deg : 0.0) - A(i, j);
            if (deg > 0) DA(i - 1, j - 1) = A(i, j) / deg, DL(i - 1, j - 1) = L(i - 1, j - 1) / deg;
        }
    }
    Eigen::MatrixXd M;
    if (sc.controller.law == Law::Proposed) {
        const double kappa = sc.controller.kappa;
        M = Eigen::MatrixXd::Zero(2 * f, 2 * f);
        M.topLeftCorner(f, f) = Eigen::MatrixXd::Identity(f, f) + DA - kappa * DL;
        M.topRightCorner(f, f) = -DA;
        M.bottomLeftCorner(f, f) = Eigen::MatrixXd::Identity(f, f);
    } else {
        M = Eigen::MatrixXd::Identity(f, f) - sc.controller.k * L;
    }
    return M.eigenvalues().cwiseAbs().maxCoeff();
}

Report quick(const Scenario& sc) {
    AnalysisOptions o;
    o.simulate = false;
    return analyze(sc, o);
}

}  // namespace

TEST(Settling, AcyclicGraphGivesOneMinusKappaExactly) {
    Scenario sc = paperExample();  // 1->2, 1->3, 2->4, 3->5, 5->4: no follower cycle
    const Report r = quick(sc);
    ASSERT_TRUE(r.rhoM);
    EXPECT_EQ(*r.rhoM, 1.0 - 0.05);
    EXPECT_EQ(r.rateSteps, 90);  // ln 0.01 / ln 0.95 = 89.78
    sc.controller.kappa = 0.2;
    EXPECT_EQ(quick(sc).rateSteps, 21);  // ln 0.01 / ln 0.8 = 20.64
}

TEST(Settling, MatchesTheEigenvaluesOfMBuiltDirectly) {
    // Follower cycles (2 <-> 3, 3 -> 4 -> 5 -> 3) give complex and negative lambda.
    const std::vector<std::vector<std::pair<int, int>>> graphs{
        {{1, 2}, {3, 2}, {2, 3}, {2, 4}, {4, 5}},
        {{1, 2}, {2, 3}, {5, 3}, {3, 4}, {4, 5}},
        {{1, 2}, {1, 3}, {2, 3}, {3, 2}, {3, 4}, {4, 5}, {5, 4}, {2, 5}},
    };
    for (const auto& g : graphs) {
        for (double kappa : {0.01, 0.05, 0.3, 0.9}) {
            Scenario sc = fiveRobots(g);
            sc.controller.kappa = kappa;
            const Report r = quick(sc);
            ASSERT_TRUE(r.rhoM);
            // A repeated eigenvalue (a Jordan block) costs the general solver ~sqrt(eps):
            // 1e-7 relative, far below any change of the formula.
            EXPECT_NEAR(*r.rhoM, directRadius(sc), 1e-7 * *r.rhoM) << "kappa " << kappa;
            sc.controller.law = Law::Existing;
            sc.controller.k = kappa / 2;
            const Report e = quick(sc);
            ASSERT_TRUE(e.rhoM);
            EXPECT_NEAR(*e.rhoM, directRadius(sc), 1e-7 * *e.rhoM) << "k " << kappa / 2;
        }
    }
}

TEST(Settling, FollowerWithoutNeighboursNeverSettles) {
    Scenario sc = fiveRobots({{1, 2}, {1, 3}, {2, 4}});  // robot 5 observes nobody
    const Report r = quick(sc);
    ASSERT_TRUE(r.rhoM);
    EXPECT_EQ(*r.rhoM, 1.0);
    EXPECT_FALSE(r.settlingSteps);
    EXPECT_NEAR(*r.rhoM, directRadius(sc), 1e-12);
}

TEST(Settling, ClosedGroupNeverSettles) {
    Scenario sc = fiveRobots({{1, 2}, {2, 3}, {4, 5}, {5, 4}});  // 4 <-> 5 closed
    const Report r = quick(sc);
    ASSERT_TRUE(r.rhoM);
    EXPECT_GE(*r.rhoM, 1.0);
    EXPECT_FALSE(r.settlingSteps);
}

TEST(Settling, StepsFormula) {
    EXPECT_EQ(settlingStepsOf(0.0), 1);
    EXPECT_EQ(settlingStepsOf(0.005), 1);
    EXPECT_EQ(settlingStepsOf(0.1), 2);
    EXPECT_EQ(settlingStepsOf(0.5), 7);  // 6.64
    EXPECT_FALSE(settlingStepsOf(1.0));
    EXPECT_FALSE(settlingStepsOf(std::nullopt));
    EXPECT_FALSE(settlingStepsOf(NAN));
}
