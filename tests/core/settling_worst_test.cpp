// The certified worst-case settling (docs/analysis.md, "Settling") against
// ||M^t||_inf from dense powers of M of (12) built entry by entry.

#include "formation/analysis.h"
#include "test_support.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

using namespace formation;
using formation::testing::fiveRobots;

namespace {

Eigen::MatrixXd trackingMatrix(const Scenario& sc) {
    const int n = sc.robotCount(), f = n - 1;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (const Edge& e : sc.edges) A(e.to, e.from) = 1.0;
    Eigen::MatrixXd DA = Eigen::MatrixXd::Zero(f, f), L = DA;
    for (int i = 1; i < n; ++i) {
        const double deg = A.row(i).sum();
        for (int j = 1; j < n; ++j) {
            L(i - 1, j - 1) = (i == j ? deg : 0.0) - A(i, j);
            if (deg > 0) DA(i - 1, j - 1) = A(i, j) / deg;
        }
    }
    if (sc.controller.law != Law::Proposed) return Eigen::MatrixXd::Identity(f, f) - sc.controller.k * L;
    const double kappa = sc.controller.kappa;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * f, 2 * f);
    M.topLeftCorner(f, f) = (1.0 - kappa) * Eigen::MatrixXd::Identity(f, f) + (1.0 + kappa) * DA;
    M.topRightCorner(f, f) = -DA;
    M.bottomLeftCorner(f, f) = Eigen::MatrixXd::Identity(f, f);
    return M;
}

/// The last t <= horizon with ||M^t|| > 0.01, plus one, and the largest ||M^t||.
std::pair<int, double> dense(const Scenario& sc, int horizon) {
    const Eigen::MatrixXd M = trackingMatrix(sc);
    Eigen::MatrixXd P = Eigen::MatrixXd::Identity(M.rows(), M.cols());
    int last = 0;
    double peak = 1.0;
    for (int t = 1; t <= horizon; ++t) {
        P = P * M;
        const double norm = P.cwiseAbs().rowwise().sum().maxCoeff();
        if (norm > 0.01) last = t;
        peak = std::max(peak, norm);
    }
    return {last + 1, peak};
}

Scenario chain(int followers) {
    Scenario sc = paperExample();
    sc.robots.resize(static_cast<std::size_t>(followers) + 1);
    sc.formation.clear();
    sc.edges.clear();
    for (int i = 0; i <= followers; ++i) {
        sc.robots[static_cast<std::size_t>(i)] = {-0.5 * i, 0.1 * i, 0.0};
        sc.formation.push_back({-0.5 * i, 0.0});
        if (i > 0) sc.edges.push_back({i - 1, i});
    }
    return sc;
}

/// The cycle 1->2->3->4->2 (kappa_max = 0.231): M has oscillating modes.
Scenario cycle() {
    Scenario sc = paperExample();
    sc.robots.resize(4);
    sc.formation.resize(4);
    sc.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 1}};
    return sc;
}

Report quick(const Scenario& sc) {
    AnalysisOptions o;
    o.simulate = false;
    return analyze(sc, o);
}

}  // namespace

TEST(SettlingWorst, Fig07IsWorseThanTheRate) {
    const Scenario sc = paperExample();  // kappa = 0.05, rho(M) = 0.95
    const Report r = quick(sc);
    EXPECT_EQ(r.rateSteps, 90);
    ASSERT_TRUE(r.settlingSteps);
    EXPECT_EQ(*r.settlingSteps, 116);
    ASSERT_TRUE(r.transientPeak);
    EXPECT_NEAR(*r.transientPeak, 3.92375, 1e-5);
    const auto [steps, peak] = dense(sc, 1500);
    EXPECT_EQ(*r.settlingSteps, steps);
    EXPECT_NEAR(*r.transientPeak, peak, 1e-12 * peak);
}

TEST(SettlingWorst, AdvisedKappaOnFig07) {
    Scenario sc = paperExample();
    sc.controller.kappa = 0.07388;
    const Report r = quick(sc);
    EXPECT_EQ(r.rateSteps, 61);
    EXPECT_EQ(r.settlingSteps, 77);
    EXPECT_EQ(*r.settlingSteps, dense(sc, 1500).first);
}

TEST(SettlingWorst, ChainOfSixteenFollowers) {
    const Scenario sc = chain(16);
    const Report r = quick(sc);
    EXPECT_EQ(r.rateSteps, 90);
    ASSERT_TRUE(r.settlingSteps && r.transientPeak);
    EXPECT_EQ(*r.settlingSteps, 158);
    EXPECT_GT(*r.transientPeak, 31.0);
    EXPECT_LT(*r.transientPeak, 32.0);
    const auto [steps, peak] = dense(sc, 2000);
    EXPECT_EQ(*r.settlingSteps, steps);
    EXPECT_NEAR(*r.transientPeak, peak, 1e-12 * peak);
}

TEST(SettlingWorst, CycleAndExistingLawMatchDensePowers) {
    Scenario sc = cycle();
    for (double kappa : {0.02, 0.115, 0.2}) {
        sc.controller.kappa = kappa;
        const Report r = quick(sc);
        ASSERT_TRUE(r.settlingSteps) << kappa;
        EXPECT_EQ(*r.settlingSteps, dense(sc, 4000).first) << kappa;
        EXPECT_GE(*r.settlingSteps, *r.rateSteps) << kappa;  // ||M^t|| >= rho(M)^t
        EXPECT_NEAR(*r.transientPeak, dense(sc, 4000).second, 1e-12 * *r.transientPeak) << kappa;
    }
    Scenario ex = paperExample();
    ex.controller.law = Law::Existing;
    const Report r = quick(ex);
    ASSERT_TRUE(r.settlingSteps);
    EXPECT_EQ(*r.settlingSteps, dense(ex, 4000).first);
    EXPECT_GE(*r.settlingSteps, *r.rateSteps);
}

TEST(SettlingWorst, NeverSettlesSaysWhy) {
    const Report r = quick(fiveRobots({{1, 2}, {1, 3}, {2, 4}}));  // robot 5 observes nobody
    EXPECT_FALSE(r.settlingSteps);
    EXPECT_FALSE(r.transientPeak);
    EXPECT_NE(r.settlingNote.find("never settles"), std::string::npos);
    const WorstSettling w = worstCaseSettling(paperExample(), std::nullopt, 1.0);  // 1000 steps suffice
    EXPECT_EQ(w.steps, 116);
    EXPECT_GE(w.horizon, 116);
}
