// (C1), (C2) with (14)-(15), Lemma 1 (12)-(13) and Lemma 2 (20).
#include "formation/analysis.h"
#include "test_support.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace formation;
using formation::testing::fiveRobots;

TEST(C1, UnreachableFollowersAreNamed) {
    EXPECT_TRUE(checkC1(paperExample()).holds);
    const Scenario s = fiveRobots({{1, 2}, {2, 3}, {4, 5}, {5, 4}});
    const C1Result r = checkC1(s);
    EXPECT_FALSE(r.holds);
    EXPECT_EQ(r.unreachable, (std::vector<int>{3, 4}));  // robots 4 and 5 (0-based 3, 4)
    // Edges into the leader do not help the followers.
    EXPECT_FALSE(checkC1(fiveRobots({{2, 1}, {3, 1}, {4, 1}, {5, 1}})).holds);
}

TEST(Lemma2, QuantizationErrorBoundEq20) {
    EXPECT_NEAR(quantizationErrorBound(0.05, 0.15), 0.0910122, 1e-7);  // docs/paper-notes.md, (20)
}

TEST(C2, AcyclicGraphHasNilpotentDfAf) {
    const C2Result r = checkC2(paperExample());
    ASSERT_EQ(r.eigenvalues.size(), 4u);
    for (auto l : r.eigenvalues) EXPECT_EQ(std::abs(l), 0.0);
    for (double e : r.epsilon) EXPECT_DOUBLE_EQ(e, 2.0);
    EXPECT_DOUBLE_EQ(*r.kappaMax, 1.0);
    EXPECT_TRUE(r.holds);
}

namespace {
/// Spectral radius of M in (12) for the given gain, computed directly.
double spectralRadiusOfM(const Scenario& sc, double kappa) {
    const int f = sc.robotCount() - 1;
    const Topology topo = Topology::fromEdges(sc.robotCount(), sc.edges);
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(f, f);
    for (int i = 1; i <= f; ++i)
        for (int j : topo.in(i))
            if (j > 0) k(i - 1, j - 1) = 1.0 / topo.degree(i);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2 * f, 2 * f);
    m.topLeftCorner(f, f) = (1 - kappa) * Eigen::MatrixXd::Identity(f, f) + (1 + kappa) * k;
    m.topRightCorner(f, f) = -k;
    m.bottomLeftCorner(f, f) = Eigen::MatrixXd::Identity(f, f);
    return m.eigenvalues().cwiseAbs().maxCoeff();
}
}  // namespace

TEST(C2, CycleGivesKappaMaxBelowOne) {
    // 1 -> 2 -> 3 -> 4 -> 2: D_f A_f has lambda^3 = 1/2, so complex eigenvalues
    // 0.794 e^{+-2 pi i/3} and eps = 0.2310 for them (15).
    Scenario sc = fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 2}, {1, 5}});
    const C2Result r = checkC2(sc);
    ASSERT_EQ(r.eigenvalues.size(), 4u);
    const double rad = std::cbrt(0.5);
    int complexCount = 0;
    for (auto l : r.eigenvalues) {
        if (std::abs(l) < 1e-12) continue;  // robot 5 (singleton block)
        EXPECT_NEAR(std::abs(l), rad, 1e-12);
        complexCount += std::abs(l.imag()) > 1e-6;
    }
    EXPECT_EQ(complexCount, 2);
    ASSERT_TRUE(r.kappaMax);
    const double km = *r.kappaMax;
    EXPECT_LT(km, 1.0);
    EXPECT_NEAR(km, 0.23103, 1e-4);
    // eps is the exact stability margin: rho(M) < 1 just below kappa_max, > 1 just above.
    EXPECT_LT(spectralRadiusOfM(sc, 0.99 * km), 1.0);
    EXPECT_GT(spectralRadiusOfM(sc, 1.01 * km), 1.0);
    sc.controller.kappa = 0.2;
    EXPECT_TRUE(checkC2(sc).holds);
    sc.controller.kappa = 0.25;
    EXPECT_FALSE(checkC2(sc).holds);
}

TEST(C2, EpsilonMatchesEq15Literally) {
    for (auto l : {std::complex<double>(0.3, 0.4), std::complex<double>(-0.5, 0.1), std::complex<double>(0.9, 0.0)}) {
        const double a = std::abs(1.0 - l);
        const double literal = 2 * a * a * (2 * (1 - l.real()) - a * a) / (std::pow(a, 4) + 4 * l.imag() * l.imag());
        EXPECT_NEAR(epsilonOf(l), literal, 1e-12);
    }
    EXPECT_EQ(epsilonOf({1.0, 0.0}), 0.0);
}

TEST(Lemma1, ReducedInverseEqualsDirect) {
    Scenario sc = fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 2}, {1, 5}, {3, 5}});
    sc.controller.kappa = 0.1;
    const auto bound = lemma1Bound(sc, 0.5);
    const auto direct = lemma1NormDirect(sc);
    ASSERT_TRUE(bound && direct);
    EXPECT_NEAR(*bound, 2 * 0.5 * *direct, 1e-9 * *direct);
    // Paper example: 2 d1bar ||(I - M)^{-1}|| with d1bar = 0.03 max|sin| over the horizon.
    const auto paper = lemma1Bound(paperExample(), 0.03);
    ASSERT_TRUE(paper);
    EXPECT_NEAR(*paper, 2 * 0.03 * *lemma1NormDirect(paperExample()), 1e-12);
}

TEST(Lemma1, SingularWhenFollowersFormAClosedGroup) {
    // Followers 4 and 5 only watch each other: D_f A_f has eigenvalue 1.
    const Scenario sc = fiveRobots({{1, 2}, {1, 3}, {4, 5}, {5, 4}});
    EXPECT_FALSE(lemma1Bound(sc, 0.03).has_value());
    EXPECT_FALSE(checkC2(sc).holds);
}

TEST(Analyze, ReportsEveryFigure) {
    const Report r = analyze(paperExample());
    EXPECT_TRUE(r.c1.holds);
    EXPECT_TRUE(r.c2.holds);
    double d1 = 0.02;  // max over t = 0..max(10 N, 20000) - 1 (Lemma 1 needs every t >= 0)
    for (int t = 0; t < 20000; ++t) d1 = std::max(d1, 0.03 * std::fabs(std::sin(0.05 * t)));
    EXPECT_EQ(r.d1Horizon, 20000);
    EXPECT_NEAR(r.d1Bar, d1, 1e-15);
    ASSERT_TRUE(r.theorem1Bound);
    EXPECT_NEAR(*r.theorem1Bound, 1.26597, 1e-4);
    EXPECT_TRUE(r.simulated);
    EXPECT_GT(r.run.performanceIndex, 0.0);
    EXPECT_LT(r.run.performanceIndex, *r.theorem1Bound);  // Theorem 1 holds on the run
    EXPECT_GT(r.run.minDistance, 0.0);
    const std::string json = reportToJson(r);
    for (const char* key :
         {"\"c1\"", "\"unreachable\"", "\"c2\"", "\"kappa_max\"", "\"eigenvalues\"", "\"epsilon\"", "\"d1_bar\"",
          "\"lemma1_bound\"", "\"quantization_error_bound\"", "\"theorem1_sum\"", "\"theorem1_bound\"",
          "\"performance_index\"", "\"saturated\"", "\"min_distance\"", "\"final_formation_error\""})
        EXPECT_NE(json.find(key), std::string::npos) << key;
}
