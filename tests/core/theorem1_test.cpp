// Theorem 1 (21)-(22): the reproduction figures of docs/paper-notes.md and the stop rule.
#include "formation/analysis.h"
#include "formation/error.h"
#include "test_support.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <unsupported/Eigen/KroneckerProduct>

using namespace formation;
using formation::testing::fiveRobots;

namespace {
double bound(const Scenario& s) {
    const Theorem1Result r = theorem1Sum(s);
    EXPECT_TRUE(r.finite) << r.reason;
    return (1.0 + r.sum) * quantizationErrorBound(s.controller.step, s.controller.vbar);
}

/// sum_{l < L} ||F*^{l+1} - F*^l|| on the full 4n x 4n F* of (22), literally.
double bruteForceSum(const Scenario& s, int terms) {
    const int n = s.robotCount();
    const Topology topo = Topology::fromEdges(n, s.edges);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n), d = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
        for (int j : topo.in(i)) a(i, j) = 1.0;
    for (int i = 1; i < n; ++i) d(i, i) = topo.degree(i) ? 1.0 / topo.degree(i) : 0.0;
    const Eigen::MatrixXd l = Eigen::MatrixXd(a.rowwise().sum().asDiagonal()) - a;
    const Eigen::MatrixXd i2 = Eigen::MatrixXd::Identity(2, 2);
    const Eigen::MatrixXd in = Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(4 * n, 4 * n);
    const Eigen::MatrixXd top = in + d * a - s.controller.kappa * d * l;  // concrete: kroneckerProduct
    const Eigen::MatrixXd da = d * a;  // takes plain matrices
    f.topLeftCorner(2 * n, 2 * n) = Eigen::kroneckerProduct(top, i2);
    f.topRightCorner(2 * n, 2 * n) = -Eigen::kroneckerProduct(da, i2);
    f.bottomLeftCorner(2 * n, 2 * n) = Eigen::MatrixXd::Identity(2 * n, 2 * n);
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(4 * n, 4 * n);
    double sum = 0.0;
    for (int k = 0; k < terms; ++k) {
        const Eigen::MatrixXd next = f * p;
        sum += (next - p).cwiseAbs().rowwise().sum().maxCoeff();
        p = next;
    }
    return sum;
}
}  // namespace

TEST(Theorem1, NotesReproductionFigures) {
    EXPECT_NEAR(bound(fiveRobots({{1, 2}, {1, 3}, {2, 4}, {3, 5}, {5, 4}})), 1.26597, 1e-4);  // paper: E <= 1.266
    EXPECT_NEAR(bound(fiveRobots({{1, 2}, {1, 3}, {1, 4}, {1, 5}})), 0.65529, 1e-4);  // star
    EXPECT_NEAR(bound(fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 5}})), 1.94928, 1e-4);  // chain
}

TEST(Theorem1, ReductionEqualsFullKroneckerMatrix) {
    Scenario s = fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 2}, {1, 5}, {3, 5}});
    s.controller.kappa = 0.1;
    const Theorem1Result r = theorem1Sum(s);
    ASSERT_TRUE(r.finite) << r.reason;
    const double brute = bruteForceSum(s, 3000);
    EXPECT_NEAR(r.sum, brute, 1e-9);
    EXPECT_GE(r.sum, brute - 1e-12);  // the reported sum includes a certified tail: an upper bound
}

TEST(Theorem1, TailBoundIsCertified) {
    const Scenario s = fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 5}});
    Theorem1Options loose;
    loose.tolerance = 1e-3;
    const Theorem1Result early = theorem1Sum(s, loose);
    const Theorem1Result full = theorem1Sum(s);
    ASSERT_TRUE(early.finite && full.finite);
    EXPECT_LT(early.terms, full.terms);
    // The early stop's partial sum + tail bound never undercuts the converged sum.
    EXPECT_GE(early.sum, full.partialSum);
    EXPECT_LE(early.partialSum, full.partialSum);
}

TEST(Theorem1, DivergenceIsDetected) {
    // A cycle with kappa far above kappa_max: F*^l grows.
    Scenario s = fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 2}, {1, 5}});
    s.controller.kappa = 0.9;
    const Theorem1Result r = theorem1Sum(s);
    EXPECT_FALSE(r.finite);
    EXPECT_NE(r.reason.find("diverges"), std::string::npos) << r.reason;
}

TEST(Theorem1, ExistingLawUsesRemark1Matrix) {
    Scenario s = fiveRobots({{1, 2}, {1, 3}, {2, 4}, {3, 5}, {5, 4}});
    s.controller.law = Law::Existing;
    const Theorem1Result r = theorem1Sum(s);
    ASSERT_TRUE(r.finite) << r.reason;
    // F = I - k L (leader row zero), n x n; brute force sum.
    const int n = 5;
    const Topology topo = Topology::fromEdges(n, s.edges);
    Eigen::MatrixXd f = Eigen::MatrixXd::Identity(n, n);
    for (int i = 1; i < n; ++i) {
        f(i, i) -= s.controller.k * topo.degree(i);
        for (int j : topo.in(i)) f(i, j) += s.controller.k;
    }
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(n, n);
    double sum = 0;
    for (int k = 0; k < 5000; ++k) {
        const Eigen::MatrixXd next = f * p;
        sum += (next - p).cwiseAbs().rowwise().sum().maxCoeff();
        p = next;
    }
    EXPECT_NEAR(r.sum, sum, 1e-9);
}

TEST(Theorem1, SingleRobot) {
    Scenario s = paperExample();
    s.robots.resize(1);
    s.formation.resize(1);
    s.edges.clear();
    const Theorem1Result r = theorem1Sum(s);
    ASSERT_TRUE(r.finite);
    EXPECT_DOUBLE_EQ(r.sum, 2.0);  // ||G - I|| = 2 from the block [I, -I]; G^2 = G
}

TEST(Theorem1, CancelAndProgress) {
    const Scenario s = fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 5}});
    std::atomic<bool> cancel{true};
    Theorem1Options o;
    o.cancel = &cancel;
    EXPECT_THROW(theorem1Sum(s, o), Cancelled);
    Theorem1Options p;
    int calls = 0;
    p.progress = [&](int, double) { return ++calls < 2; };
    EXPECT_THROW(theorem1Sum(s, p), Cancelled);
    EXPECT_EQ(calls, 2);
}

TEST(Theorem1, FollowersWithoutInNeighboursGiveAFiniteSeries) {
    // fig07 without 3 -> 5: robot 5 has no in-neighbours, (C1) fails only
    // through it. F*^l still converges (robot 5 is a second fixed root): the
    // series is finite and certified with ||G^m J|| (docs/analysis.md), but the
    // bound is not guaranteed.
    const Scenario s = fiveRobots({{1, 2}, {1, 3}, {2, 4}, {5, 4}});
    const Theorem1Result r = theorem1Sum(s);
    ASSERT_TRUE(r.finite) << r.reason;
    EXPECT_NEAR(r.sum, bruteForceSum(s, 4000), 1e-9 * r.sum);
    EXPECT_NEAR(r.sum, 8.35, 0.01);
    const Report rep = analyze(s);
    ASSERT_TRUE(rep.theorem1Bound);
    EXPECT_NEAR(*rep.theorem1Bound, 0.851, 1e-3);
    EXPECT_FALSE(rep.theorem1Guaranteed);
    EXPECT_NE(rep.theorem1Note.find("no in-neighbours"), std::string::npos) << rep.theorem1Note;
    const Theorem1Result sharp = theorem1SharpSum(s);
    ASSERT_TRUE(sharp.finite) << sharp.reason;
    EXPECT_LE(sharp.sum, r.sum);
    // A robot the roots cannot reach (a closed group 3 <-> 4) is still refused.
    const Theorem1Result closed = theorem1Sum(fiveRobots({{1, 2}, {3, 4}, {4, 3}, {2, 5}}));
    EXPECT_FALSE(closed.finite);
    EXPECT_NE(closed.reason.find("not certified"), std::string::npos) << closed.reason;
}
