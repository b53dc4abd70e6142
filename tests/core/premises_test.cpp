// The edges of the theory: lambda = 1 decided from the graph (closed groups),
// Lemma 1 and Theorem 1 when their premises fail, d-bar_1 over a longer
// horizon, and Theorem 1 near kappa_max (docs/analysis.md).
#include "formation/analysis.h"
#include "formation/error.h"
#include "test_support.h"
#include "theorem1_oracles.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

using namespace formation;
using formation::testing::fiveRobots;

namespace {

/// n robots on a line (leader first) with the paper's gains and the given 1-based edges.
Scenario lineOf(int n, const std::vector<std::pair<int, int>>& edges) {
    Scenario s = paperExample();
    s.robots.clear();
    s.formation.clear();
    for (int i = 0; i < n; ++i) {
        s.robots.push_back({-0.5 * i, 0.1 * (i % 3), 0.0});
        s.formation.push_back({-0.5 * i, 0.0});
    }
    s.edges.clear();
    for (auto [j, i] : edges) s.edges.push_back({j - 1, i - 1});
    return s;
}

/// Followers 3, 4, 5 each observing the other two (and nothing else); 2 follows the leader.
Scenario closedTriangle() { return fiveRobots({{1, 2}, {4, 3}, {5, 3}, {3, 4}, {5, 4}, {3, 5}, {4, 5}}); }

/// The cycle 1 -> 2 -> 3 -> 4 -> 2 and 4 -> 5, kappa_max = 0.2310.
Scenario fourCycle(double kappa) {
    Scenario s = fiveRobots({{1, 2}, {2, 3}, {3, 4}, {4, 2}, {4, 5}});
    s.controller.kappa = kappa;
    return s;
}

}  // namespace

TEST(ClosedGroup, EigenvalueOneIsDecidedFromTheGraph) {
    const Scenario sc = closedTriangle();
    const C2Result r = checkC2(sc);
    ASSERT_EQ(r.closedGroups.size(), 1u);
    EXPECT_EQ(r.closedGroups[0], (std::vector<int>{2, 3, 4}));
    ASSERT_FALSE(r.eigenvalues.empty());
    EXPECT_EQ(r.eigenvalues.front(), std::complex<double>(1.0, 0.0));  // exactly 1, not 0.9999999999999997
    EXPECT_EQ(r.epsilon.front(), 0.0);
    ASSERT_TRUE(r.kappaMax);
    EXPECT_EQ(*r.kappaMax, 0.0);
    EXPECT_FALSE(r.holds);
    EXPECT_NE(r.note.find("closed group"), std::string::npos) << r.note;
    // The existing law: I - k L_ff has the eigenvalue 1 there too, so rho = 1 and (C2) fails.
    Scenario ex = sc;
    ex.controller.law = Law::Existing;
    const C2Result e = checkC2(ex);
    EXPECT_FALSE(e.holds);
    EXPECT_EQ(e.eigenvalues.front(), std::complex<double>(1.0, 0.0));
}

TEST(ClosedGroup, NearOneEigenvalueIsNotSnapped) {
    // Followers 2..31 on a path observing both neighbours, 2 also observes the
    // leader: D_f A_f is irreducible and substochastic, rho = cos(pi / 61) < 1.
    std::vector<std::pair<int, int>> edges{{1, 2}};
    for (int i = 2; i < 31; ++i) {
        edges.push_back({i, i + 1});
        edges.push_back({i + 1, i});
    }
    const Scenario sc = lineOf(31, edges);
    const C2Result r = checkC2(sc);
    EXPECT_TRUE(r.closedGroups.empty());
    const std::complex<double> top = r.eigenvalues.front();
    EXPECT_LT(top.real(), 1.0 - 1e-4);  // not rounded to 1
    EXPECT_GT(top.real(), 0.998);
    // The same as the dense solver on the whole D_f A_f (one block here).
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(30, 30);
    const Topology topo = Topology::fromEdges(31, sc.edges);
    for (int i = 1; i < 31; ++i)
        for (int j : topo.in(i))
            if (j > 0) k(i - 1, j - 1) = 1.0 / topo.degree(i);
    EXPECT_NEAR(top.real(), k.eigenvalues().real().maxCoeff(), 1e-12);
    EXPECT_EQ(r.epsilon.front(), epsilonOf(top));
    EXPECT_GT(r.epsilon.front(), 1.0);
    EXPECT_GT(*r.kappaMax, 0.0);
    // A group that one edge from the leader opens is not closed.
    const Scenario open = fiveRobots({{1, 2}, {1, 3}, {4, 3}, {5, 3}, {3, 4}, {5, 4}, {3, 5}, {4, 5}});
    const C2Result o = checkC2(open);
    EXPECT_TRUE(o.closedGroups.empty());
    EXPECT_LT(std::abs(o.eigenvalues.front()), 1.0);
    EXPECT_TRUE(o.holds);
}

TEST(Premises, ClosedGroupGivesNoLemma1Bound) {
    const Report r = analyze(closedTriangle());
    EXPECT_FALSE(r.c2.holds);
    EXPECT_FALSE(r.lemma1Bound);
    EXPECT_NE(r.lemma1Note.find("closed group"), std::string::npos) << r.lemma1Note;
    EXPECT_FALSE(r.theorem1Guaranteed);
    const std::string json = reportToJson(r);
    EXPECT_NE(json.find("\"kappa_max\": 0.0"), std::string::npos) << json;
    EXPECT_NE(json.find("\"lemma1_note\""), std::string::npos);
    EXPECT_NE(json.find("\"closed_groups\""), std::string::npos);
}

TEST(Premises, FollowerWithoutInNeighbours) {
    // Robot 5 observes nobody: its error grows without bound, so no Lemma 1 bound.
    const Report r = analyze(fiveRobots({{1, 2}, {1, 3}, {2, 4}, {3, 4}}));
    EXPECT_FALSE(r.lemma1Bound);
    EXPECT_NE(r.lemma1Note.find("follower 5 has no in-neighbours"), std::string::npos) << r.lemma1Note;
    EXPECT_FALSE(r.theorem1Guaranteed);
    // Row 5 of F*^l never involves the leader, but robot 5 (no in-neighbours) is
    // a fixed root: row 5 of every term is zero and the series is finite, with
    // the tail certified by ||G^m J|| (docs/analysis.md); it is the series
    // without robot 5, and only a number, not a guarantee.
    ASSERT_TRUE(r.theorem1.finite) << r.theorem1.reason;
    EXPECT_GT(r.theorem1.sum, 0.0);  // against the dense F*^l: Theorem1.FollowersWithoutInNeighbours…
    EXPECT_NE(r.theorem1Note.find("follower 5 has no in-neighbours"), std::string::npos) << r.theorem1Note;
    // A follower the roots cannot reach (a closed group) still gives no finite sum, at once.
    const Report closed = analyze(fiveRobots({{1, 2}, {1, 3}, {4, 5}, {5, 4}}));
    EXPECT_FALSE(closed.theorem1.finite);
    EXPECT_EQ(closed.theorem1.terms, 0);
    EXPECT_NE(closed.theorem1.reason.find("cannot reach robot 4"), std::string::npos) << closed.theorem1.reason;
}

TEST(Premises, C2FailsOrSatActs) {
    Scenario sc = fourCycle(0.25);  // above kappa_max = 0.2310
    Report r = analyze(sc);
    EXPECT_FALSE(r.c2.holds);
    EXPECT_FALSE(r.lemma1Bound);
    EXPECT_NE(r.lemma1Note.find("(C2) fails"), std::string::npos) << r.lemma1Note;
    EXPECT_FALSE(r.theorem1Guaranteed);
    EXPECT_NE(r.theorem1Note.find("(C2) fails"), std::string::npos) << r.theorem1Note;

    Scenario sat = paperExample();
    sat.controller.vbar = 0.01;  // far below the 0.03 the leader asks for
    r = analyze(sat);
    ASSERT_TRUE(r.run.saturated);
    EXPECT_FALSE(r.lemma1Bound);
    EXPECT_NE(r.lemma1Note.find("sat acted"), std::string::npos) << r.lemma1Note;
    ASSERT_TRUE(r.theorem1Bound);  // the number is still there ...
    EXPECT_FALSE(r.theorem1Guaranteed);  // ... but not a guarantee
    EXPECT_NE(r.theorem1Note.find("sat acted"), std::string::npos) << r.theorem1Note;
    EXPECT_NE(reportToJson(r).find("\"theorem1_guaranteed\": false"), std::string::npos);

    Scenario avoid = paperExample();
    avoid.avoidance.enabled = true;
    r = analyze(avoid);
    EXPECT_FALSE(r.theorem1Guaranteed);
    EXPECT_FALSE(r.lemma1Bound);

    r = analyze(paperExample());
    EXPECT_TRUE(r.theorem1Guaranteed);
    EXPECT_TRUE(r.theorem1Note.empty()) << r.theorem1Note;
    EXPECT_TRUE(r.lemma1Bound);
    EXPECT_NE(reportToJson(r).find("\"theorem1_guaranteed\": true"), std::string::npos);
}

TEST(LeaderVelocity, BoundOverTheLongerHorizon) {
    const Scenario sc = paperExample();  // d_1 = (0.02, 0.03 sin(0.05 t)), N = 120
    const LeaderVelocityBound b = leaderVelocityBoundOver(sc.leaderVelocity, sc.steps);
    EXPECT_EQ(b.horizon, 20000);  // max(10 N, 20000)
    EXPECT_TRUE(b.bounded) << b.note;
    double m = 0.02;
    for (int t = 0; t < 20000; ++t) m = std::max(m, std::fabs(0.03 * std::sin(0.05 * t)));
    EXPECT_EQ(b.bar, m);
    const Report r = analyze(sc);
    EXPECT_EQ(r.d1Bar, m);
    EXPECT_EQ(r.d1Horizon, 20000);
    EXPECT_EQ(leaderVelocityHorizon(sc.leaderVelocity, 5000), 50000);
}

TEST(LeaderVelocity, PaperVelocitiesAreBoundedAtEveryHorizon) {
    // fig07, fig09, fig10 at every N in 50..1500: bounded, no caution (the old
    // last-tenth rule called the sampled sine "still growing" at 21 of 146 horizons).
    for (const LeaderVelocity& v : {LeaderVelocity{"0.02", "0.03*sin(0.05*t)"}, LeaderVelocity{"0.01", "0.02"},
                                    LeaderVelocity{"0.025", "-0.02*sin(0.04*t)"}})
        for (int n = 50; n <= 1500; ++n) {
            const LeaderVelocityBound b = leaderVelocityBoundOver(v, n);
            ASSERT_TRUE(b.bounded) << v.y << " N = " << n << ": " << b.note;
            ASSERT_TRUE(b.warning.empty()) << v.y << " N = " << n << ": " << b.warning;
        }
}

TEST(LeaderVelocity, UnboundedAndLateValuesAreCaught) {
    for (const char* x : {"0.01*t", "0.1*exp(-t) + 0.00005*t"})
        for (int n : {50, 120, 1500}) {
            const LeaderVelocityBound b = leaderVelocityBoundOver({x, "0"}, n);
            EXPECT_FALSE(b.bounded) << x << " N = " << n;
            EXPECT_NE(b.note.find("still grows"), std::string::npos) << b.note;
        }
    // A step at t = 1200 (sup 0.1): the horizon of 20000 samples sees it at every N.
    for (int n : {50, 100, 1500}) {
        const LeaderVelocityBound b = leaderVelocityBoundOver({"0.02*(t<1200 ? 1 : 5)", "0"}, n);
        EXPECT_TRUE(b.bounded);
        EXPECT_EQ(b.bar, 0.1) << n;
    }
    // Approaching its sup 0.02 from below: the sampled max understates it, so a caution says so.
    const LeaderVelocityBound c = leaderVelocityBoundOver({"0.02*(1 - 1/(t+1))", "0"}, 120);
    EXPECT_TRUE(c.bounded);
    EXPECT_LT(c.bar, 0.02);
    EXPECT_NE(c.warning.find("could be understated"), std::string::npos) << c.warning;
}

TEST(LeaderVelocity, DeclaredBoundIsUsedAndChecked) {
    Scenario sc = paperExample();
    sc.leaderVelocity.bound = 0.03;
    const Report r = analyze(sc);
    EXPECT_EQ(r.d1Bar, 0.03);
    EXPECT_TRUE(r.d1Declared);
    EXPECT_NE(reportToJson(r).find("\"d1_bar_declared\": true"), std::string::npos);
    sc.leaderVelocity = {"0.01*t", "0", 5.0};  // 0.01 t exceeds 5 at t = 501 (within 20000 samples)
    EXPECT_TRUE(checkDeclaredBound(sc.leaderVelocity, sc.steps).find("exceeds the declared bound 5") !=
                std::string::npos);
    try {
        analyze(sc);
        ADD_FAILURE() << "a d_1 sample above the declared bound was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("leader_velocity.bound"), std::string::npos) << e.what();
    }
    sc.leaderVelocity = {"0.02*(t<1200 ? 1 : 5)", "0", 0.03};  // sup 0.1 > 0.03: refused
    EXPECT_FALSE(checkDeclaredBound(sc.leaderVelocity, sc.steps).empty());
}

TEST(LeaderVelocity, GrowingExpressionGivesNoLemma1Bound) {
    Scenario sc = paperExample();
    sc.leaderVelocity = {"0.01*t", "0"};
    const LeaderVelocityBound b = leaderVelocityBoundOver(sc.leaderVelocity, sc.steps);
    EXPECT_FALSE(b.bounded);
    EXPECT_NE(b.note.find("still grows"), std::string::npos) << b.note;
    const Report r = analyze(sc);
    EXPECT_FALSE(r.lemma1Bound);
    EXPECT_NE(r.lemma1Note.find("still grows"), std::string::npos) << r.lemma1Note;
    EXPECT_NE(reportToJson(r).find("\"d1_warning\""), std::string::npos);
    // Not finite after the simulated horizon: no bound either, and no error.
    sc.leaderVelocity = {"0.02/(200-t)", "0"};
    const Report s = analyze(sc);
    EXPECT_FALSE(s.lemma1Bound);
    EXPECT_NE(s.lemma1Note.find("not finite at t = 200"), std::string::npos) << s.lemma1Note;
    // Bounded but not growing: a saturating ramp reaches its cap.
    sc.leaderVelocity = {"min(0.001*t, 0.02)", "0"};
    EXPECT_TRUE(leaderVelocityBoundOver(sc.leaderVelocity, sc.steps).bounded);
}

namespace {
/// sum_{l < terms} ||G^{l+1} - G^l||_inf on the 2n x 2n G, literally.
double bruteForceSum(const Scenario& s, int terms) {
    const int n = s.robotCount();
    const Topology topo = Topology::fromEdges(n, s.edges);
    Eigen::MatrixXd da = Eigen::MatrixXd::Zero(n, n), dl = Eigen::MatrixXd::Zero(n, n);
    for (int i = 1; i < n; ++i)
        for (int j : topo.in(i)) {
            da(i, j) = 1.0 / topo.degree(i);
            dl(i, j) = -1.0 / topo.degree(i);
            dl(i, i) = 1.0;
        }
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    g.topLeftCorner(n, n) = Eigen::MatrixXd::Identity(n, n) + da - s.controller.kappa * dl;
    g.topRightCorner(n, n) = -da;
    g.bottomLeftCorner(n, n).setIdentity();
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(2 * n, 2 * n);
    double sum = 0.0;
    for (int k = 0; k < terms; ++k) {
        const Eigen::MatrixXd next = g * p;
        sum += (next - p).cwiseAbs().rowwise().sum().maxCoeff();
        p = next;
    }
    return sum;
}
}  // namespace

TEST(Theorem1NearKappaMax, CycleAtKappa023IsFiniteAndCertified) {
    const Scenario sc = fourCycle(0.23);
    const Theorem1Result r = theorem1Sum(sc);
    ASSERT_TRUE(r.finite) << r.reason;
    EXPECT_NEAR(r.sum, 5270.33, 0.01);
    EXPECT_GT(r.terms, 20000);  // beyond the old cap
    const double brute = bruteForceSum(sc, r.terms);
    EXPECT_GE(r.sum, brute * (1.0 - 1e-13));  // an upper bound of the series (up to rounding)
    EXPECT_NEAR(r.sum, brute, 1e-9 * brute);
    const Report rep = analyze(sc);
    ASSERT_TRUE(rep.theorem1Bound);
    EXPECT_NEAR(*rep.theorem1Bound, 479.75, 0.01);
    EXPECT_EQ(rep.theorem1Guaranteed, !rep.run.saturated) << rep.theorem1Note;  // (C1), (C2) hold
    EXPECT_NE(reportToJson(rep).find("\"theorem1_terms\": " + std::to_string(r.terms)), std::string::npos);
}

TEST(Theorem1NearKappaMax, UpTo0999KappaMax) {
    const double km = *checkC2(fourCycle(0.1)).kappaMax;
    for (double f : {0.99, 0.999}) {
        const Scenario sc = fourCycle(f * km);
        const Theorem1Result r = theorem1Sum(sc);
        ASSERT_TRUE(r.finite) << f << ": " << r.reason;
        EXPECT_LE(r.tailBound, 1e-12 * r.sum) << f;  // certified to the full tolerance
        EXPECT_GE(r.sum, bruteForceSum(sc, std::min(r.terms, 50000)));
        // The same figure as the reference implementation (same recurrence and stop rule).
        const Theorem1Result ref = theorem1SumReference(sc);
        ASSERT_TRUE(ref.finite);
        EXPECT_NEAR(r.sum, ref.sum, 1e-9 * ref.sum) << f;
    }
}

TEST(Theorem1NearKappaMax, LooseCertificateWhenTermsRunOut) {
    const Scenario sc = fourCycle(0.23);
    Theorem1Options o;
    o.maxTerms = 20000;  // the old cap: not enough for 1e-12, but a certified tail exists
    const Theorem1Result r = theorem1Sum(sc, o);
    ASSERT_TRUE(r.finite) << r.reason;
    EXPECT_GT(r.tailBound, 1e-12 * r.partialSum);
    EXPECT_GE(r.sum, theorem1Sum(sc).sum);  // partial + certified tail >= the converged figure
}
