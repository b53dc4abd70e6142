// Lemma 1, certified (core/src/lemma1_certified.cpp, docs/analysis.md): S_L
// against the dense impulse response of M (12), the bound attained by a
// worst input, and how it compares with the paper's (13).
#include "formation/analysis.h"
#include "formation/scenario_io.h"
#include "test_support.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace formation;
using formation::testing::fiveRobots;

namespace {

/// M of (12), dense: [[(1 - kappa) I + (1 + kappa) K, -K], [I, 0]], K = D_f A_f.
Eigen::MatrixXd denseM(const Scenario& s) {
    const int n = s.robotCount(), f = n - 1;
    const Topology topo = Topology::fromEdges(n, s.edges);
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(f, f);
    for (int i = 1; i < n; ++i)
        for (int j : topo.in(i))
            if (j != 0) k(i - 1, j - 1) = 1.0 / topo.degree(i);
    const double kap = s.controller.kappa;
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2 * f, 2 * f);
    m.topLeftCorner(f, f) = (1.0 - kap) * Eigen::MatrixXd::Identity(f, f) + (1.0 + kap) * k;
    m.topRightCorner(f, f) = -k;
    m.bottomLeftCorner(f, f) = Eigen::MatrixXd::Identity(f, f);
    return m;
}

/// h(l) = top of M^l [1; 0], l = 0..terms-1 (one row per l).
std::vector<Eigen::VectorXd> impulse(const Scenario& s, int terms) {
    const Eigen::MatrixXd m = denseM(s);
    const int f = static_cast<int>(m.rows()) / 2;
    Eigen::VectorXd w = Eigen::VectorXd::Zero(2 * f);
    w.head(f).setOnes();
    std::vector<Eigen::VectorXd> h;
    for (int l = 0; l < terms; ++l) {
        h.push_back(w.head(f));
        w = m * w;
    }
    return h;
}

/// max_i sum_l |h_i(l) - h_i(l-1)|, h(-1) = 0; and max_i sum_l |h_i(l)|.
std::pair<double, double> denseSums(const Scenario& s, int terms) {
    const auto h = impulse(s, terms);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(h[0].size()), a = d, prev = d;
    for (const auto& v : h) {
        d += (v - prev).cwiseAbs();
        a += v.cwiseAbs();
        prev = v;
    }
    return {d.maxCoeff(), a.maxCoeff()};
}

Scenario counterexample() {
    return loadScenarioFile(std::string(FD_SOURCE_DIR) + "/tests/data/cases/lemma1-counterexample-3cycle.json")
        .scenario;
}

}  // namespace

TEST(Lemma1Certified, EqualsTheDenseImpulseResponse) {
    for (const Scenario& s : {paperExample(), fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 5}}),
                              fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 2}, {1, 5}, {5, 3}}), counterexample()}) {
        const Theorem1Result r = lemma1Series(s);
        ASSERT_TRUE(r.finite) << r.reason;
        const double dense = denseSums(s, r.terms + 20000).first;
        EXPECT_NEAR(r.sum, dense, 1e-9 * dense);
        EXPECT_GE(r.sum, dense * (1.0 - 1e-12));  // an upper bound
    }
}

TEST(Lemma1Certified, AWorstInputReachesIt) {
    // d_1(j) = d-bar sign(h(t-2-j) - h(t-1-j)) drives row i of the twin's error
    // recursion to d-bar sum_{l<t} |h(l) - h(l-1)| at t (summation by parts).
    const Scenario s = counterexample();
    const Eigen::MatrixXd m = denseM(s);
    const int f = static_cast<int>(m.rows()) / 2, t = 6000;
    const auto h = impulse(s, t);
    const double dbar = 5e-5;
    for (int i = 0; i < f; ++i) {
        auto hi = [&](int l) { return l < 0 ? 0.0 : h[static_cast<std::size_t>(l)](i); };
        std::vector<double> d(static_cast<std::size_t>(t) + 1, 0.0);  // d[j + 1] = d_1(j), d_1(-1) = 0
        double expect = 0.0;
        for (int j = 0; j < t; ++j) {
            const double g = hi(t - 2 - j) - hi(t - 1 - j);
            d[static_cast<std::size_t>(j) + 1] = g >= 0.0 ? dbar : -dbar;
            expect += std::fabs(g) * dbar;
        }
        Eigen::VectorXd w = Eigen::VectorXd::Zero(2 * f);  // (e(t), e(t-1)), starting in formation
        for (int j = 0; j < t; ++j) {
            w = (m * w).eval();
            w.head(f).array() += d[static_cast<std::size_t>(j)] - d[static_cast<std::size_t>(j) + 1];
        }
        EXPECT_NEAR(std::fabs(w(i)), expect, 1e-9 * expect);
    }
    const double worst = dbar * denseSums(s, t).first;
    EXPECT_LE(worst, dbar * lemma1Series(s).sum);
    EXPECT_GT(worst, 8.0 * *lemma1Bound(s, dbar));  // (13) is exceeded 8.3-fold at t = 6000
}

TEST(Lemma1Certified, Counterexample) {
    const Report r = analyze(counterexample());
    ASSERT_TRUE(r.lemma1Bound) << r.lemma1Note;
    ASSERT_TRUE(r.lemma1Paper);
    EXPECT_NEAR(*r.lemma1Paper, 0.004766, 1e-6);
    EXPECT_NEAR(*r.lemma1Bound, 0.052957, 1e-6);
    EXPECT_FALSE(r.run.saturated);
}

TEST(Lemma1Certified, WithoutOscillationItIsBelowThePapers) {
    // On fig07's graph (fig09 and fig10 share it) h_i(l) >= 0: then (13) is a
    // bound too, 2 d-bar sum_l h_i(l) <= 2 d-bar ||(I - M)^{-1}||, and the
    // certified bound (summation by parts) is below both; it does not equal (13).
    const Scenario s = paperExample();
    const auto h = impulse(s, 4000);
    for (const auto& v : h) EXPECT_GE(v.minCoeff(), -1e-12);
    const auto [sbp, l1] = denseSums(s, 4000);
    const double paper = *lemma1Bound(s, 1.0);  // 2 ||(I - M)^{-1}||
    EXPECT_LE(2.0 * l1, paper);
    EXPECT_LE(sbp, 2.0 * l1);
    EXPECT_NEAR(lemma1Series(s).sum, 4.8975, 1e-9);
    EXPECT_NEAR(paper, 4.859976745889885 / 0.0299998564561104, 1e-6);
    // The counterexample oscillates: (13) is below the certified figure there.
    const Scenario c = counterexample();
    double lowest = 0.0;
    for (const auto& v : impulse(c, 4000)) lowest = std::min(lowest, v.minCoeff());
    EXPECT_LT(lowest, -0.1);
    EXPECT_GT(lemma1Series(c).sum, *lemma1Bound(c, 1.0));
}
