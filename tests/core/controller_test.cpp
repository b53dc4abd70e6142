// One step of (1) + (6)-(9) derived by hand, the existing law (5), and
// collision avoidance (11).
#include "formation/controller.h"
#include "formation/history.h"
#include "formation/simulator.h"

#include <gtest/gtest.h>

using namespace formation;

namespace {
Scenario twoRobots() {
    Scenario s;
    s.robots = {{0.0, 0.0, 0.0}, {-1.0, 0.3, kPi / 2}};
    s.formation = {{0.0, 0.0}, {-0.5, 0.0}};
    s.edges = {{0, 1}};
    s.leaderVelocity = {"0.03", "0.04"};
    s.controller = {Law::Proposed, 0.1, 0.05, 0.15, 0.05};
    s.steps = 2;
    return s;
}
}  // namespace

TEST(Controller, OneStepByHand) {
    const Scenario sc = twoRobots();
    const FormationController c(sc);
    LoopState st(sc.robots);
    StepInputs in;
    c.computeInputs(st, {0.03, 0.04}, true, in);
    const double h = 0.05 * std::sqrt(0.5);  // 0.05 along a diagonal

    // Leader: u~ = d_1 = (0.03, 0.04); xi = 0 so v = u~; w = (0.05, atan2(4,3) = 0.927)
    // lies in [pi/8, 3pi/8): row 3, u = [q(0.05), pi/4, 0] = [0.05, pi/4, 0].
    EXPECT_DOUBLE_EQ(in.ux[0], 0.03);
    EXPECT_DOUBLE_EQ(in.vy[0], 0.04);
    EXPECT_DOUBLE_EQ(in.u1[0], 0.05);
    EXPECT_DOUBLE_EQ(in.u2[0], kPi / 4);
    EXPECT_EQ(in.u3[0], 0);
    EXPECT_NEAR(in.gx[0], h, 1e-15);
    EXPECT_NEAR(in.gy[0], h, 1e-15);

    // Follower: r_21 = (-0.5, 0), x_2 - x_1 - r_21 = (-0.5, 0.3), y_1 = 0:
    // u~ = -0.1 (-0.5, 0.3) = (0.05, -0.03) = v; w1 = sqrt(0.0034) = 0.0583,
    // w2 = atan2(-0.03, 0.05) - pi/2 = -2.111 in [-7pi/8, -5pi/8): row 6,
    // u = [q(-0.0583), pi/4, 0] = [-0.05, pi/4, 0]; g = -0.05 (cos 3pi/4, sin 3pi/4).
    EXPECT_NEAR(in.ux[1], 0.05, 1e-15);
    EXPECT_NEAR(in.uy[1], -0.03, 1e-15);
    EXPECT_DOUBLE_EQ(in.u1[1], -0.05);
    EXPECT_DOUBLE_EQ(in.u2[1], kPi / 4);
    EXPECT_EQ(in.u3[1], 0);
    EXPECT_NEAR(in.gx[1], h, 1e-15);
    EXPECT_NEAR(in.gy[1], -h, 1e-15);

    FormationController::advance(st, in);
    EXPECT_NEAR(st.x[0], h, 1e-15);
    EXPECT_NEAR(st.y[0], h, 1e-15);
    EXPECT_NEAR(st.theta[0], kPi / 4, 1e-15);
    EXPECT_NEAR(st.ex[0], h - 0.03, 1e-15);  // xi_11(1) = g - v (6)
    EXPECT_NEAR(st.ey[0], h - 0.04, 1e-15);
    EXPECT_NEAR(st.yx[0], h, 1e-15);  // xi_10(1) = g (9)
    EXPECT_NEAR(st.x[1], -1.0 + h, 1e-15);
    EXPECT_NEAR(st.y[1], 0.3 - h, 1e-15);
    EXPECT_NEAR(st.theta[1], 3 * kPi / 4, 1e-15);
    EXPECT_NEAR(st.ex[1], h - 0.05, 1e-15);
    EXPECT_NEAR(st.ey[1], -h + 0.03, 1e-15);

    // t = 1: the leader's v now corrects the carried quantization error:
    // v = -xi_11 + d_1 = (0.06 - h, 0.08 - h).
    c.computeInputs(st, {0.03, 0.04}, true, in);
    EXPECT_NEAR(in.vx[0], 0.06 - h, 1e-15);
    EXPECT_NEAR(in.vy[0], 0.08 - h, 1e-15);
    // Follower: u~ = y_1 - kappa (x_2 - x_1 - r_21) = (h, h) - 0.1 (-0.5, 0.3 - 2h);
    // v = -xi_21 + u~.
    EXPECT_NEAR(in.ux[1], h + 0.05, 1e-15);
    EXPECT_NEAR(in.uy[1], h - 0.1 * (0.3 - 2 * h), 1e-15);
    EXPECT_NEAR(in.vx[1], -(h - 0.05) + h + 0.05, 1e-15);
}

TEST(Controller, SaturationFlagged) {
    Scenario sc = twoRobots();
    sc.controller.kappa = 0.9;  // u~_2 = -0.9 (-0.5, 0.3) = (0.45, -0.27): clipped to 0.15
    const FormationController c(sc);
    LoopState st(sc.robots);
    StepInputs in;
    c.computeInputs(st, {0.03, 0.04}, true, in);
    EXPECT_EQ(in.sat[0], 0);
    EXPECT_EQ(in.sat[1], 1);
    EXPECT_DOUBLE_EQ(in.vx[1], 0.15);
    EXPECT_DOUBLE_EQ(in.vy[1], -0.15);
}

TEST(Controller, ExistingLawEq5) {
    Scenario sc = twoRobots();
    sc.controller.law = Law::Existing;
    sc.controller.k = 0.2;
    sc.robots.push_back({0.5, 0.5, 0.0});
    sc.formation.push_back({0.2, 0.1});
    sc.edges.push_back({1, 2});
    sc.edges.push_back({0, 2});
    const FormationController c(sc);
    LoopState st(sc.robots);
    StepInputs in;
    c.computeInputs(st, {0.03, 0.04}, true, in);
    // u~_3 = -k sum_{j in {1,2}} (x_3 - x_j - (p_3 - p_j))
    const double ex = (0.5 - 0.0 - 0.2) + (0.5 + 1.0 - 0.7);
    const double ey = (0.5 - 0.0 - 0.1) + (0.5 - 0.3 - 0.1);
    EXPECT_NEAR(in.ux[2], -0.2 * ex, 1e-15);
    EXPECT_NEAR(in.uy[2], -0.2 * ey, 1e-15);
    EXPECT_DOUBLE_EQ(in.ux[0], 0.03);  // the leader still uses d_1
}

TEST(Controller, NoNeighboursMeansZeroDesiredVelocity) {
    Scenario sc = twoRobots();
    sc.edges.clear();
    const FormationController c(sc);
    LoopState st(sc.robots);
    StepInputs in;
    c.computeInputs(st, {0.03, 0.04}, true, in);
    EXPECT_EQ(in.ux[1], 0.0);
    EXPECT_EQ(in.uy[1], 0.0);
}

TEST(Controller, DuplicateEdgesCountOnce) {
    Scenario a = twoRobots();
    Scenario b = a;
    b.edges.push_back({0, 1});
    const FormationController ca(a), cb(b);
    LoopState st(a.robots);
    StepInputs ia, ib;
    ca.computeInputs(st, {0.03, 0.04}, true, ia);
    cb.computeInputs(st, {0.03, 0.04}, true, ib);
    EXPECT_EQ(ia.ux[1], ib.ux[1]);
    EXPECT_EQ(ia.uy[1], ib.uy[1]);
}

TEST(Controller, AvoidanceTermEq11) {
    Scenario sc = twoRobots();
    sc.edges.clear();
    sc.robots = {{0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.1, 0.2, 0.0}, {0.1, 0.0, 1.0}};
    sc.formation = {{0, 0}, {0, 0}, {0, 0}, {0, 0}};
    sc.avoidance = {true, 0.01, 0.15};
    const FormationController c(sc);
    LoopState st(sc.robots);
    StepInputs in;
    c.computeInputs(st, {0.0, 0.0}, true, in);
    // Robot 2 sees robot 1 at distance 0.1 (robot 4 is at distance 0: skipped,
    // robot 3 at 0.2 > r): + 0.01 (0.1, 0) / 0.1^3.
    EXPECT_NEAR(in.ux[1], 0.01 * 0.1 / 1e-3, 1e-12);
    EXPECT_NEAR(in.uy[1], 0.0, 1e-15);
    // Robot 3 is alone within r.
    EXPECT_EQ(in.ux[2], 0.0);
    EXPECT_EQ(in.uy[2], 0.0);
    // The leader ignores avoidance.
    EXPECT_EQ(in.ux[0], 0.0);
}

namespace {
double minDistanceOfRun(const Scenario& sc, int i, int j) {
    History h;
    SimulationOptions o;
    simulate(sc, o, {&h});
    double m = 1e9;
    for (int t = 0; t <= h.steps(); ++t) m = std::min(m, norm2(h.position(t, i) - h.position(t, j)));
    return m;
}
}  // namespace

TEST(Controller, AvoidanceKeepsTwoRobotsApart) {
    // Followers 2 and 3 start on each other's path: their targets are swapped
    // across the leader's line, so without (11) they meet head-on.
    Scenario sc;
    sc.robots = {{0.0, 0.0, 0.0}, {-0.5, 0.6, 0.0}, {-0.5, -0.6, 0.0}};
    sc.formation = {{0.0, 0.0}, {-0.5, -0.6}, {-0.5, 0.6}};
    sc.edges = {{0, 1}, {0, 2}};
    sc.leaderVelocity = {"0", "0"};
    sc.controller = {Law::Proposed, 0.05, 0.05, 0.15, 0.05};
    sc.avoidance = {false, 0.01, 0.3};
    sc.steps = 150;
    const double without = minDistanceOfRun(sc, 1, 2);
    sc.avoidance.enabled = true;
    const double with = minDistanceOfRun(sc, 1, 2);
    EXPECT_LT(without, 0.1);
    EXPECT_GT(with, 0.15);
}
