// The law units (formation/laws.h), the parameter registry and the rules
// (formation/rules.h) the loader, validate() and the controller share.
#include "formation/controller.h"
#include "formation/error.h"
#include "formation/fast_stepper.h"
#include "formation/laws.h"
#include "formation/rules.h"
#include "formation/scenario_io.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <string>

using namespace formation;

TEST(Laws, RegistryByKeyAndId) {
    ASSERT_EQ(allLaws().size(), 2u);
    EXPECT_EQ(findLaw("proposed")->id(), Law::Proposed);
    EXPECT_EQ(findLaw("existing")->id(), Law::Existing);
    EXPECT_EQ(findLaw("pid"), nullptr);
    EXPECT_STREQ(lawOf(Law::Proposed).equation(), "(9)");
    EXPECT_STREQ(lawOf(Law::Existing).equation(), "(5)");
}

TEST(Laws, ParametersInFileOrderWithPathsAndAccessors) {
    const char* keys[] = {"kappa", "k", "vbar", "step", "kappa_phi", "radius"};
    const char* paths[] = {"controller.kappa",
                           "controller.k",
                           "controller.vbar",
                           "controller.step",
                           "collision_avoidance.kappa_phi",
                           "collision_avoidance.radius"};
    const auto all = allParameters();
    ASSERT_EQ(all.size(), 6u);
    Scenario sc = paperExample();
    for (std::size_t i = 0; i < all.size(); ++i) {
        EXPECT_STREQ(all[i]->key, keys[i]);
        EXPECT_STREQ(all[i]->path, paths[i]);
        EXPECT_EQ(findParameter(keys[i]), all[i]);
        all[i]->set(sc, 0.125 + static_cast<double>(i));
        EXPECT_EQ(all[i]->get(sc), 0.125 + static_cast<double>(i));
    }
    EXPECT_EQ(sc.controller.kappa, 0.125);
    EXPECT_EQ(sc.controller.k, 1.125);
    EXPECT_EQ(sc.avoidance.radius, 5.125);
    EXPECT_EQ(findParameter("steps"), nullptr);
    // A law's own parameters: kappa belongs to (9), k to (5).
    ASSERT_EQ(laws::proposed().parameters().size(), 1u);
    EXPECT_STREQ(laws::proposed().parameters()[0]->key, "kappa");
    EXPECT_STREQ(laws::existing().parameters()[0]->key, "k");
}

TEST(Laws, ChecksThatApply) {
    EXPECT_TRUE(laws::proposed().lemma1().applies);
    EXPECT_FALSE(laws::existing().lemma1().applies);
    EXPECT_NE(std::string(laws::existing().lemma1().reason).find("(9)"), std::string::npos);
    EXPECT_TRUE(laws::existing().theorem1().applies);
}

TEST(Laws, FollowerVelocityByHand) {
    // Follower 3 (index 2) with in-neighbours 1 and 2 (indices 0, 1).
    Scenario sc = formation::testing::fiveRobots({{1, 2}, {1, 3}, {2, 3}, {2, 4}, {3, 5}});
    LoopState s(sc.robots);
    s.yx = {0.01, 0.02, 0, 0, 0};
    s.yy = {0.03, -0.01, 0, 0, 0};
    const int nb[] = {0, 1};
    ControllerParams p = sc.controller;
    p.kappa = 0.1;
    p.k = 0.2;
    // d_j = x_3 - x_j - (p_3 - p_j): robots (0, 0), (-0.3, 0.9), (0.4, -0.5); targets (0, 0), (-0.4, 0.3), (-0.4, -0.3)
    const double d0x = 0.4 - 0.0 - (-0.4 - 0.0), d0y = -0.5 - 0.0 - (-0.3 - 0.0);
    const double d1x = 0.4 - (-0.3) - (-0.4 - (-0.4)), d1y = -0.5 - 0.9 - (-0.3 - 0.3);
    const Vec2 a = laws::proposed().followerVelocity(2, nb, s, sc.formation, p);
    EXPECT_NEAR(a.x, ((0.01 - 0.1 * d0x) + (0.02 - 0.1 * d1x)) / 2.0, 1e-15);
    EXPECT_NEAR(a.y, ((0.03 - 0.1 * d0y) + (-0.01 - 0.1 * d1y)) / 2.0, 1e-15);
    const Vec2 b = laws::existing().followerVelocity(2, nb, s, sc.formation, p);
    EXPECT_NEAR(b.x, -0.2 * (d0x + d1x), 1e-15);
    EXPECT_NEAR(b.y, -0.2 * (d0y + d1y), 1e-15);
}

TEST(Laws, MatrixRowsOfC2AndTheorem1) {
    ControllerParams p;
    p.kappa = 0.05;
    p.k = 0.2;
    // (9): D_f A_f rows 1/|N_i|; G's top rows I + DA - kappa DL and DA (docs/paper-notes.md, (22)).
    EXPECT_EQ(laws::proposed().c2Row(4, p).self, 0.0);
    EXPECT_EQ(laws::proposed().c2Row(4, p).neighbour, 0.25);
    EXPECT_EQ(laws::proposed().theorem1Row(4, p).self, 0.95);
    EXPECT_EQ(laws::proposed().theorem1Row(4, p).neighbour, 1.05 / 4);
    EXPECT_EQ(laws::proposed().theorem1Row(4, p).memory, 0.25);
    EXPECT_TRUE(laws::proposed().theorem1HasMemory());
    // (5): I - k L.
    EXPECT_DOUBLE_EQ(laws::existing().c2Row(3, p).self, 1.0 - 0.6);
    EXPECT_EQ(laws::existing().c2Row(3, p).neighbour, 0.2);
    EXPECT_EQ(laws::existing().theorem1Row(3, p).memory, 0.0);
    EXPECT_FALSE(laws::existing().theorem1HasMemory());
}

TEST(Laws, BothHaveFastKernels) {
    Scenario sc = paperExample();
    EXPECT_TRUE(FastStepper::supports(sc));
    sc.controller.law = Law::Existing;
    EXPECT_TRUE(FastStepper::supports(sc));
    EXPECT_EQ(laws::existing().fastKernel(sc.controller)->form, FastKernel::Form::NeighbourSum);
    EXPECT_EQ(laws::existing().fastKernel(sc.controller)->gain, sc.controller.k);
}

TEST(Rules, MessagesNameTheValue) {
    EXPECT_EQ(rules::positive(0.5), "");
    EXPECT_EQ(rules::positive(-2), "must be a finite number > 0, got -2");
    EXPECT_EQ(rules::edgeEnds(1, 4, 3), "robot 4 does not exist (robots are 1..3)");
    EXPECT_EQ(rules::edgeEnds(2, 2, 3), "self-loop on robot 2 is not allowed");
    EXPECT_EQ(rules::steps(0), "must be an integer in 1..1000000, got 0");
    EXPECT_EQ(rules::formationCount(4, 5), "has 4 entries but there are 5 robots");
}

TEST(Rules, ControllerLoaderAndValidateAgree) {
    Scenario sc = paperExample();
    sc.controller.vbar = -0.5;
    const std::string want = "controller.vbar: must be a finite number > 0, got -0.5";
    // The controller's error names the field and the value (it used to give no value).
    try {
        const FormationController c(sc);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), want);
    }
    try {
        parseScenario(toJson(sc));
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), want);
    }
    const std::vector<Diagnostic> d = validate(sc);
    ASSERT_FALSE(d.empty());
    EXPECT_EQ(d.front().text(), want);
}

TEST(Rules, ControllerStepsStatesTheStartRulesWouldRefuse) {
    // Two robots on one point with (11) on: refused for a run from the file's
    // start, but the controller acts on any state (distance 0 is skipped).
    Scenario sc = paperExample();
    sc.avoidance.enabled = true;
    sc.robots[2] = sc.robots[1];
    EXPECT_THROW(requireValid(sc), InputError);
    EXPECT_NO_THROW(FormationController{sc});
}
