// The sharp Theorem 1 (docs/analysis.md, "The sharp Theorem 1"): the stacked
// recursion replayed with a run's own quantization errors, S_B against a
// dense straightforward computation, and the figures of fig07 / fig11.
#include "formation/analysis.h"
#include "formation/simulator.h"
#include "test_support.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace formation;
using formation::testing::fiveRobots;

namespace {

/// G of the stacked recursion, dense and written out from (9) / (5):
/// proposed [[I + DA - kappa DL, -DA], [I, 0]] (2n), existing I - k L (n).
Eigen::MatrixXd denseG(const Scenario& s) {
    const int n = s.robotCount();
    const Topology topo = Topology::fromEdges(n, s.edges);
    const bool proposed = s.controller.law == Law::Proposed;
    Eigen::MatrixXd top = Eigen::MatrixXd::Identity(n, n), mem = Eigen::MatrixXd::Zero(n, n);
    for (int i = 1; i < n; ++i) {
        const int deg = topo.degree(i);
        if (deg == 0) continue;
        for (int j : topo.in(i)) {
            if (proposed) {
                top(i, j) += (1.0 + s.controller.kappa) / deg;
                mem(i, j) = 1.0 / deg;
            } else {
                top(i, j) += s.controller.k;
            }
        }
        top(i, i) -= proposed ? s.controller.kappa : s.controller.k * deg;
    }
    if (!proposed) return top;
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    g.topLeftCorner(n, n) = top;
    g.topRightCorner(n, n) = -mem;
    g.bottomLeftCorner(n, n) = Eigen::MatrixXd::Identity(n, n);
    return g;
}

/// max_r sum_{l=1..terms} ||row_r((G^l - G^{l-1}) B)||_1 over the position rows, literally.
double denseSB(const Scenario& s, int terms) {
    const int n = s.robotCount();
    const Eigen::MatrixXd g = denseG(s);
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(g.rows(), g.cols());
    Eigen::VectorXd rows = Eigen::VectorXd::Zero(n);
    for (int l = 1; l <= terms; ++l) {
        const Eigen::MatrixXd next = g * p;
        rows += (next - p).topLeftCorner(n, n).cwiseAbs().rowwise().sum();
        p = next;
    }
    return rows.maxCoeff();
}

/// x, x*, xi = g - v of the quantized run, per t.
struct Recorder : SimulationObserver {
    std::vector<Eigen::VectorXd> x, xs, y, ys, xi, xiy;
    bool saturated = false;
    void onFrame(const Frame& f) override {
        const int n = f.state->size();
        auto vec = [n](const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), n); };
        x.push_back(vec(f.state->x));
        y.push_back(vec(f.state->y));
        xs.push_back(vec(f.twin->x));
        ys.push_back(vec(f.twin->y));
        if (f.inputs) {
            xi.push_back(vec(f.inputs->gx) - vec(f.inputs->vx));
            xiy.push_back(vec(f.inputs->gy) - vec(f.inputs->vy));
            for (auto* in : {f.inputs, f.twinInputs})
                for (auto v : in->sat) saturated = saturated || v != 0;
        }
    }
};

/// max over t of |Delta(t+1) - G Delta(t) - B (xi(t) - xi(t-1))| in both coordinates.
double replayError(const Scenario& s, int steps) {
    Recorder rec;
    SimulationOptions so;
    so.steps = steps;
    simulate(s, so, {&rec});
    EXPECT_FALSE(rec.saturated);
    const int n = s.robotCount();
    const bool proposed = s.controller.law == Law::Proposed;
    const Eigen::MatrixXd g = denseG(s);
    double worst = 0.0;
    for (int coord = 0; coord < 2; ++coord) {
        const auto& x = coord ? rec.y : rec.x;
        const auto& xs = coord ? rec.ys : rec.xs;
        const auto& xi = coord ? rec.xiy : rec.xi;
        auto delta = [&](int t) {
            Eigen::VectorXd d(g.rows());
            d.head(n) = x[t] - xs[t];
            if (proposed) d.tail(n) = t > 0 ? Eigen::VectorXd(x[t - 1] - xs[t - 1]) : Eigen::VectorXd::Zero(n);
            return d;
        };
        for (int t = 1; t + 1 < static_cast<int>(x.size()) && t < static_cast<int>(xi.size()); ++t) {
            Eigen::VectorXd rhs = g * delta(t);
            rhs.head(n) += xi[t] - xi[t - 1];
            worst = std::max(worst, (delta(t + 1) - rhs).cwiseAbs().maxCoeff());
        }
    }
    return worst;
}

Scenario existingWithoutSat() {
    Scenario s = paperExample();
    s.controller.law = Law::Existing;
    s.controller.vbar = 0.5;  // sat never acts from the file's start
    return s;
}

}  // namespace

TEST(Theorem1Sharp, RecursionReplaysTheProposedRun) {
    const Scenario s = paperExample();  // fig07
    EXPECT_LE(replayError(s, 300), 1e-12);
}

TEST(Theorem1Sharp, RecursionReplaysTheExistingRun) { EXPECT_LE(replayError(existingWithoutSat(), 300), 1e-12); }

TEST(Theorem1Sharp, EqualsTheDenseSumOnSmallGraphs) {
    std::vector<Scenario> cases{paperExample(), fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 5}}),
                                fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 2}, {1, 5}, {5, 3}}), existingWithoutSat()};
    Scenario exTree = fiveRobots({{1, 2}, {2, 3}, {2, 4}, {4, 5}});
    exTree.controller.law = Law::Existing;
    cases.push_back(exTree);
    for (const Scenario& s : cases) {
        const Theorem1Result r = theorem1SharpSum(s);
        ASSERT_TRUE(r.finite) << r.reason;
        const double dense = denseSB(s, r.terms + 2000);
        EXPECT_NEAR(r.sum, dense, 1e-9 * std::max(1.0, dense));
        EXPECT_GE(r.sum, dense - 1e-12 * dense);  // an upper bound
    }
}

TEST(Theorem1Sharp, Fig07AndFig11Figures) {
    const Scenario s = paperExample();
    const Theorem1Result sharp = theorem1SharpSum(s), paper = theorem1Sum(s);
    ASSERT_TRUE(sharp.finite);
    const double einf = quantizationErrorInf(s.controller.step, s.controller.vbar, 4);
    const double bound = (1.0 + sharp.sum) * einf;
    EXPECT_NEAR(bound, 0.47438, 1e-5);
    EXPECT_LT(bound, (1.0 + paper.sum) * quantizationErrorBound(s.controller.step, s.controller.vbar));
    EXPECT_LE(sharp.sum, paper.sum);  // max over rows outside the sum, B's columns only
    // Existing law: B = I_n, so S_B is the same series with the max outside:
    // on fig11's graph it equals (21)'s sum (one row dominates every term).
    Scenario ex = paperExample();
    ex.controller.law = Law::Existing;
    const Theorem1Result exSharp = theorem1SharpSum(ex), exPaper = theorem1Sum(ex);
    ASSERT_TRUE(exSharp.finite);
    EXPECT_LE(exSharp.sum, exPaper.sum * (1.0 + 1e-12));
    EXPECT_NEAR((1.0 + exSharp.sum) * einf, 0.32107, 1e-5);
}

TEST(Theorem1Sharp, RunStaysBelowTheSharpBound) {
    const Report r = analyze(paperExample());
    ASSERT_TRUE(r.theorem1Sharp);
    EXPECT_TRUE(r.theorem1Guaranteed);
    EXPECT_LE(r.run.performanceIndex, *r.theorem1Sharp);
    EXPECT_LT(*r.theorem1Sharp, *r.theorem1Bound);
    EXPECT_EQ(r.quantizationErrorInf, quantizationErrorInf(0.05, 0.15, 4));
}
