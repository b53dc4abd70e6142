// FastStepper against FormationController (the reference): the row of (8),
// and whole runs on random scenarios with both laws, with and without (11).

#include "formation/controller.h"
#include "formation/fast_stepper.h"
#include "formation/generate.h"
#include "formation/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace formation;

namespace {

int referenceRow(double vx, double vy, double theta) { return sectorOfK3(wrapAngle(std::atan2(vy, vx) - theta)); }

void expectSameRow(double vx, double vy, double theta) {
    const int fast = sectorFast(vx, vy, theta, std::cos(theta + 0.0), std::sin(theta + 0.0));
    ASSERT_EQ(fast, referenceRow(vx, vy, theta)) << "v = (" << vx << ", " << vy << "), theta = " << theta;
}

}  // namespace

TEST(SectorFast, RandomDirections) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ang(-4.0, 4.0), mag(-20.0, 1.0);
    for (int k = 0; k < 200000; ++k) {
        const double r = std::pow(10.0, mag(rng)), a = ang(rng), th = ang(rng);
        expectSameRow(r * std::cos(a), r * std::sin(a), th);
    }
}

TEST(SectorFast, NearEveryBoundary) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> th(-kPi, kPi);
    int fallbacks = 0;
    for (int k = 0; k < 20000; ++k) {
        const double theta = th(rng);
        for (int b = -8; b <= 8; ++b) {
            for (double eps : {0.0, 1e-17, -1e-17, 1e-15, -1e-15, 1e-12, -1e-12, 1e-9, -1e-9, 1e-7, -1e-7}) {
                const double a = theta + b * kPi / 8.0 + eps;
                expectSameRow(0.1 * std::cos(a), 0.1 * std::sin(a), theta);
                ++fallbacks;
            }
        }
    }
    EXPECT_GT(fallbacks, 0);
}

TEST(SectorFast, ZeroSignedZeroAndAxes) {
    for (double theta : {0.0, -0.0, kPi, -kPi + 1e-16, kPi / 4.0, -kPi / 4.0, 1.0, -3.0, 7.0 * kPi / 8.0})
        for (double vx : {0.0, -0.0, 1e-300, -1e-300, 0.15, -0.15})
            for (double vy : {0.0, -0.0, 1e-300, -1e-300, 0.15, -0.15}) expectSameRow(vx, vy, theta);
    EXPECT_EQ(sectorFast(std::nan(""), 0.1, 0.0, 1.0, 0.0), referenceRow(std::nan(""), 0.1, 0.0));
}

namespace {

/// Runs both steppers side by side from the scenario's start for `steps` and
/// returns the largest difference of positions (and checks every input).
double maxDifference(const Scenario& sc, int steps, int* rotations = nullptr) {
    const FormationController ref(sc);
    FastStepper fast(sc);
    LoopState a(sc.robots), b(sc.robots);
    StepInputs ia, ib;
    const double d1x = 0.02;
    double worst = 0.0;
    int turns = 0;
    for (int t = 0; t < steps; ++t) {
        const Vec2 d1{d1x, 0.01 * std::sin(0.02 * t)};
        const bool quantized = true;
        ref.computeInputs(a, d1, quantized, ia);
        fast.computeInputs(b, d1, quantized, ib);
        for (int i = 0; i < sc.robotCount(); ++i) {
            EXPECT_EQ(ia.u2[i], ib.u2[i]);
            EXPECT_EQ(ia.u3[i], ib.u3[i]);
            EXPECT_EQ(ia.sat[i], ib.sat[i]);
            turns += ia.u2[i] != 0.0;
        }
        FormationController::advance(a, ia);
        EXPECT_TRUE(FastStepper::advance(b, ib));
        for (int i = 0; i < sc.robotCount(); ++i)
            worst = std::max(
                {worst, std::fabs(a.x[i] - b.x[i]), std::fabs(a.y[i] - b.y[i]), std::fabs(a.theta[i] - b.theta[i])});
    }
    if (rotations) *rotations = turns;
    return worst;
}

}  // namespace

class FastStepperEquality : public ::testing::TestWithParam<std::tuple<Law, bool>> {};

TEST_P(FastStepperEquality, RandomScenarios500Steps) {
    const auto [law, avoidance] = GetParam();
    for (int n : {1, 2, 5, 37, 150}) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            GenerateOptions g;
            g.robots = n;
            g.seed = seed + 100u * static_cast<unsigned>(n);
            g.degree = 1 + static_cast<int>(seed);
            Scenario sc = generateScenario(g);
            sc.controller.law = law;
            sc.avoidance.enabled = avoidance;
            sc.avoidance.radius = 0.45;  // several neighbours within r in the scattered start
            sc.avoidance.kappaPhi = 0.02;
            int rotations = 0;
            const double diff = maxDifference(sc, 500, &rotations);
            EXPECT_LE(diff, 1e-12) << "n = " << n << ", seed " << g.seed;
            EXPECT_EQ(diff, 0.0) << "not bit-identical: n = " << n << ", seed " << g.seed;
            if (n >= 37) {
                EXPECT_GT(rotations, 0);
            }  // the rotating rows of (8) are exercised
        }
    }
}

INSTANTIATE_TEST_SUITE_P(LawsAndAvoidance, FastStepperEquality,
                         ::testing::Combine(::testing::Values(Law::Proposed, Law::Existing), ::testing::Bool()),
                         [](const auto& info) {
                             return std::string(std::get<0>(info.param) == Law::Proposed ? "Proposed" : "Existing") +
                                    (std::get<1>(info.param) ? "WithAvoidance" : "NoAvoidance");
                         });

namespace {
struct Recorder : SimulationObserver {
    std::vector<double> x, y, tx, ty, u1;
    void onFrame(const Frame& f) override {
        x.insert(x.end(), f.state->x.begin(), f.state->x.end());
        y.insert(y.end(), f.state->y.begin(), f.state->y.end());
        tx.insert(tx.end(), f.twin->x.begin(), f.twin->x.end());
        ty.insert(ty.end(), f.twin->y.begin(), f.twin->y.end());
        if (f.twinInputs) u1.insert(u1.end(), f.twinInputs->u1.begin(), f.twinInputs->u1.end());
    }
};
}  // namespace

TEST(FastStepper, SimulateMatchesReferenceWithTwin) {
    GenerateOptions g;
    g.robots = 60;
    g.seed = 5;
    Scenario sc = generateScenario(g);
    sc.avoidance.enabled = true;
    Recorder fast, ref;
    SimulationOptions o;
    o.steps = 300;
    simulate(sc, o, {&fast});
    o.reference = true;
    simulate(sc, o, {&ref});
    ASSERT_EQ(fast.x.size(), ref.x.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < fast.x.size(); ++k)
        worst = std::max({worst, std::fabs(fast.x[k] - ref.x[k]), std::fabs(fast.y[k] - ref.y[k]),
                          std::fabs(fast.tx[k] - ref.tx[k]), std::fabs(fast.ty[k] - ref.ty[k])});
    EXPECT_LE(worst, 1e-12);
    EXPECT_EQ(fast.u1, ref.u1);
}

TEST(FastStepper, DetectsNonFiniteState) {
    Scenario sc = paperExample();
    LoopState s(sc.robots);
    StepInputs in;
    FastStepper fast(sc);
    fast.computeInputs(s, {0.02, 0.0}, true, in);
    in.gx[2] = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(FastStepper::advance(s, in));
}

TEST(FastStepper, QuantizerStepsAndSectorBoundariesOfTheLeader) {
    // v_1 = d_1 (xi = 0) placed on, and next to, every step of q and every
    // sector boundary of (8), for both the counting and the sqrt variant of q.
    for (double step : {0.05, 0.004}) {
        Scenario sc = paperExample();
        sc.controller.step = step;
        const FormationController ref(sc);
        FastStepper fast(sc);
        for (int k = 1; k <= 6; ++k) {
            for (double rel : {-1e-12, -2e-16, 0.0, 2e-16, 1e-12}) {
                for (int b = 0; b < 16; ++b) {
                    const double a = (k - 0.5) * step * (1.0 + rel), phi = b * kPi / 8.0;
                    LoopState s(sc.robots);
                    s.theta[0] = 0.3 * (b % 3);
                    const Vec2 d1{a * std::cos(phi + s.theta[0]), a * std::sin(phi + s.theta[0])};
                    StepInputs ia, ib;
                    ref.computeInputs(s, d1, true, ia);
                    fast.computeInputs(s, d1, true, ib);
                    ASSERT_EQ(ia.u1[0], ib.u1[0]) << "k " << k << " rel " << rel << " b " << b;
                    ASSERT_EQ(ia.u2[0], ib.u2[0]);
                    ASSERT_EQ(ia.u3[0], ib.u3[0]);
                    ASSERT_EQ(ia.gx[0], ib.gx[0]);
                    ASSERT_EQ(ia.gy[0], ib.gy[0]);
                }
            }
        }
    }
}

TEST(FastStepper, InDegreesZeroToSixLeaderInEdgesAndForeignStates) {
    // Robot 1 (the leader) has in-edges (ignored), robot 3 none, robot 7 six
    // (more than the two handled without a loop); a second, unrelated state
    // is stepped with the same FastStepper every other step (its trig cache
    // must not hand one state's cos/sin to the other), and v-bar / s = 40
    // makes |z| of q large. Everything equal to the reference, bit for bit.
    GenerateOptions g;
    g.robots = 9;
    g.seed = 3;
    Scenario base = generateScenario(g);
    base.edges.erase(std::remove_if(base.edges.begin(), base.edges.end(), [](const Edge& e) { return e.to == 2; }),
                     base.edges.end());
    base.edges.push_back({4, 0});
    for (int j : {0, 1, 2, 3, 4, 5}) base.edges.push_back({j, 6});
    for (Law law : {Law::Proposed, Law::Existing}) {
        for (double step : {0.05, 0.00375}) {
            Scenario sc = base;
            sc.controller.law = law;
            sc.controller.step = step;
            const FormationController ref(sc);
            FastStepper fast(sc);
            LoopState a(sc.robots), b(sc.robots), c(sc.robots), d(sc.robots);
            for (auto& th : c.theta) th = wrapAngle(th + 1.0);
            d.theta = c.theta;
            StepInputs ia, ib;
            for (int t = 0; t < 300; ++t) {
                const Vec2 d1{0.03, 0.02 * std::cos(0.05 * t)};
                LoopState& r = t % 2 ? a : c;
                LoopState& f = t % 2 ? b : d;
                ref.computeInputs(r, d1, true, ia);
                fast.computeInputs(f, d1, true, ib);
                for (int i = 0; i < sc.robotCount(); ++i) {
                    ASSERT_EQ(ia.ux[i], ib.ux[i]) << "t " << t << " robot " << i + 1;
                    ASSERT_EQ(ia.uy[i], ib.uy[i]) << "t " << t << " robot " << i + 1;
                    ASSERT_EQ(ia.u1[i], ib.u1[i]) << "t " << t << " robot " << i + 1;
                    ASSERT_EQ(ia.u2[i], ib.u2[i]);
                    ASSERT_EQ(ia.u3[i], ib.u3[i]);
                    ASSERT_EQ(ia.sat[i], ib.sat[i]);
                    ASSERT_EQ(ia.gx[i], ib.gx[i]);
                    ASSERT_EQ(ia.gy[i], ib.gy[i]);
                }
                FormationController::advance(r, ia);
                ASSERT_TRUE(FastStepper::advance(f, ib));
                ASSERT_EQ(r.x, f.x);
                ASSERT_EQ(r.theta, f.theta);
                ASSERT_EQ(r.ex, f.ex);
                ASSERT_EQ(r.yx, f.yx);
            }
        }
    }
}
