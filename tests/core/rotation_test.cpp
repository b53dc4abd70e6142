// The rotation step pi/m (docs/rotation-step.md):
// K_i3 for general even m, e-bar(m) of Lemma 2, the file key and the runs.
#include "formation/analysis.h"
#include "formation/error.h"
#include "formation/history.h"
#include "formation/robot_model.h"
#include "formation/scenario_io.h"
#include "formation/simulator.h"

#include <gtest/gtest.h>

#include <random>

using namespace formation;

namespace {

/// A row of the hand-made tables: sector k, sign of w1, u2 in units of pi/m, u3.
struct HandRow {
    int k;
    double sign;
    int j;
    int u3;
};

void expectTable(int m, const std::vector<HandRow>& rows) {
    const double s = 0.05, w1 = 0.1234, theta = -0.7;
    const double unit = kPi / m;
    for (const HandRow& r : rows) {
        SCOPED_TRACE("m = " + std::to_string(m) + ", sector " + std::to_string(r.k));
        for (double f : {-0.5, -0.2, 0.0, 0.3, 0.4999}) {  // [(k - 1/2), (k + 1/2)) pi/m, closed end included
            double w2 = (r.k + f) * unit;
            if (w2 > kPi) w2 -= 2 * kPi;  // sector m reaches past pi
            EXPECT_EQ(rotationSectorOf(w2, m), r.k) << "w2 = " << w2;
            const Input u = subcontrollerK3General({w1, w2}, s, m);
            EXPECT_EQ(u.u1, quantize(r.sign * w1, s));
            EXPECT_DOUBLE_EQ(u.u2, r.j * unit);
            EXPECT_EQ(u.u3, r.u3);
            // The robot moves along theta + k pi/m, the sector's centre.
            const Vec2 g = displacement(theta, u);
            EXPECT_NEAR(g.x, 0.1 * std::cos(theta + r.k * unit), 1e-12);
            EXPECT_NEAR(g.y, 0.1 * std::sin(theta + r.k * unit), 1e-12);
        }
    }
}

}  // namespace

TEST(RotationStep, GeneralFormulaIsEq8ForFourDivisions) {
    // Every boundary of (8), one ulp either side, and a dense sweep of (-pi, pi].
    std::vector<double> w2s;
    for (int b = -7; b <= 7; b += 2) {
        const double at = b * kPi / 8;
        w2s.insert(w2s.end(), {at, std::nextafter(at, -10.0), std::nextafter(at, 10.0)});
    }
    w2s.insert(w2s.end(), {kPi, std::nextafter(kPi, 0.0), std::nextafter(-kPi, 0.0), 0.0, -0.0});
    for (int i = 1; i < 20000; ++i) w2s.push_back(-kPi + 2 * kPi * i / 20000.0);
    for (double w2 : w2s) {
        for (double w1 : {0.0, 0.024999, 0.025, 0.1234, 0.2}) {
            const Input a = subcontrollerK3({w1, w2}, 0.05);
            const Input b = subcontrollerK3General({w1, w2}, 0.05, 4);
            ASSERT_EQ(a.u1, b.u1) << "w2 = " << w2;
            ASSERT_EQ(a.u2, b.u2) << "w2 = " << w2;
            ASSERT_EQ(a.u3, b.u3) << "w2 = " << w2;
        }
    }
}

TEST(RotationStep, TwoDivisionsHandTable) {
    // u2 is always 0: straight, lateral right, lateral left, backwards.
    expectTable(2, {{0, +1, 0, 0}, {-1, +1, 0, 1}, {1, -1, 0, 1}, {2, -1, 0, 0}});
}

TEST(RotationStep, SixDivisionsHandTable) {
    expectTable(6, {{0, +1, 0, 0},
                    {1, +1, 1, 0},
                    {2, +1, 2, 0},
                    {3, -1, 0, 1},
                    {4, -1, 1, 1},
                    {5, -1, 2, 1},
                    {6, -1, 0, 0},
                    {-1, +1, 2, 1},
                    {-2, +1, 1, 1},
                    {-3, +1, 0, 1},
                    {-4, -1, 2, 0},
                    {-5, -1, 1, 0}});
}

TEST(RotationStep, EightDivisionsHandTable) {
    expectTable(8, {{0, +1, 0, 0},
                    {3, +1, 3, 0},
                    {4, -1, 0, 1},
                    {6, -1, 2, 1},
                    {8, -1, 0, 0},
                    {-2, +1, 2, 1},
                    {-4, +1, 0, 1},
                    {-5, -1, 3, 0},
                    {-7, -1, 1, 0}});
}

TEST(RotationStep, BoundariesAreHalfOpen) {
    for (int m : {2, 6, 8, 16}) {
        SCOPED_TRACE("m = " + std::to_string(m));
        for (int k = -m + 1; k <= m - 1; ++k) {
            const double lower = (2.0 * k - 1.0) * (kPi / (2.0 * m));
            EXPECT_EQ(rotationSectorOf(lower, m), k);
            EXPECT_EQ(rotationSectorOf(std::nextafter(lower, -10.0), m), k == -m + 1 ? m : k - 1);
        }
        EXPECT_EQ(rotationSectorOf(kPi, m), m);
        EXPECT_EQ(rotationSectorOf(std::nextafter(-kPi, 0.0), m), m);
        EXPECT_EQ(rotationSectorOf((2.0 * m - 1.0) * (kPi / (2.0 * m)), m), m);
    }
}

TEST(RotationStep, QuantizationErrorBoundOfLemma2) {
    // Hand values of sqrt((s/2)^2 + (1 - cos(pi/(2m))) (4 vbar^2 + sqrt(2) s vbar)), s = 0.05, vbar = 0.15.
    EXPECT_NEAR(quantizationErrorBound(0.05, 0.15, 2), 0.173470433824, 1e-11);
    EXPECT_NEAR(quantizationErrorBound(0.05, 0.15, 6), 0.063663858062, 1e-11);
    EXPECT_NEAR(quantizationErrorBound(0.05, 0.15, 8), 0.050577936312, 1e-11);
    EXPECT_NEAR(quantizationErrorBound(0.05, 0.15, 16), 0.033308381616, 1e-11);
    EXPECT_EQ(quantizationErrorBound(0.05, 0.15, 4), quantizationErrorBound(0.05, 0.15));
    EXPECT_NEAR(quantizationErrorBound(0.05, 0.15, 4), 0.0910122055, 1e-10);
}

TEST(RotationStep, Lemma2HoldsForEveryDivision) {
    // ||g(theta, u) - v||_2 <= e-bar(m) for every v with ||v||_inf <= vbar.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> box(-0.15, 0.15), angle(-kPi, kPi);
    for (int m : {2, 4, 6, 8, 16}) {
        const double bound = quantizationErrorBound(0.05, 0.15, m);
        double worst = 0.0;
        for (int i = 0; i < 20000; ++i) {
            const Vec2 v{box(rng), box(rng)};
            const double theta = angle(rng);
            const Vec2 g = displacement(theta, subcontrollerK3(subcontrollerK2(v, theta), 0.05, m));
            worst = std::max(worst, norm2(g - v));
        }
        EXPECT_LE(worst, bound) << "m = " << m;
        EXPECT_GT(worst, 0.5 * bound) << "m = " << m;  // the bound is not loose by orders of magnitude
    }
}

TEST(RotationStep, FileKeyAndVersion) {
    Scenario s = paperExample();
    const std::string paper = toJson(s);
    EXPECT_NE(paper.find("\"version\": 1"), std::string::npos);
    EXPECT_EQ(paper.find("rotation_divisions"), std::string::npos);  // optional when m = 4
    s.controller.rotationDivisions = 8;
    const std::string eight = toJson(s);
    EXPECT_NE(eight.find("\"version\": 2"), std::string::npos);
    EXPECT_NE(eight.find("\"rotation_divisions\": 8"), std::string::npos);
    EXPECT_EQ(parseScenario(eight).scenario, s);

    auto errorOf = [](std::string text) {
        try {
            parseScenario(text);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    auto replaced = [](std::string text, const std::string& from, const std::string& to) {
        return text.replace(text.find(from), from.size(), to);
    };
    // A version-1 file must not carry m != 4 (a version-1 reader would run m = 4).
    EXPECT_EQ(errorOf(replaced(eight, "\"version\": 2", "\"version\": 1")),
              "controller.rotation_divisions: 8 needs \"version\": 2 (version 1 files have m = 4)");
    EXPECT_EQ(errorOf(replaced(eight, "\"rotation_divisions\": 8", "\"rotation_divisions\": 3")),
              "controller.rotation_divisions: must be an even integer in 2..1024, got 3");
    EXPECT_EQ(errorOf(replaced(eight, "\"rotation_divisions\": 8", "\"rotation_divisions\": 0")),
              "controller.rotation_divisions: must be an even integer in 2..1024, got 0");
    EXPECT_EQ(errorOf(replaced(eight, "\"version\": 2", "\"version\": 3")).substr(0, 9), "version: ");
    const std::string v1WithFour = replaced(replaced(eight, "\"version\": 2", "\"version\": 1"),
                                            "\"rotation_divisions\": 8", "\"rotation_divisions\": 4");
    EXPECT_EQ(parseScenario(v1WithFour).scenario, paperExample());
    s.controller.rotationDivisions = 5;
    EXPECT_THROW(requireValid(s), InputError);
}

TEST(RotationStep, RunsUseMultiplesOfPiOverM) {
    for (int m : {2, 8, 16}) {
        SCOPED_TRACE("m = " + std::to_string(m));
        Scenario s = paperExample();
        s.controller.rotationDivisions = m;
        History fast, reference;
        simulate(s, {}, {&fast});
        SimulationOptions ro;
        ro.reference = true;
        simulate(s, ro, {&reference});
        bool rotated = false;
        for (int t = 0; t < s.steps; ++t)
            for (int i = 0; i < s.robotCount(); ++i) {
                const double u2 = fast.input(t, i).u2;
                const double j = u2 / (kPi / m);
                ASSERT_EQ(j, std::round(j));
                ASSERT_GE(j, 0);
                ASSERT_LT(j, m / 2);
                rotated = rotated || u2 != 0.0;
                ASSERT_EQ(fast.position(t, i).x, reference.position(t, i).x);
                ASSERT_EQ(fast.theta(t, i), reference.theta(t, i));
            }
        EXPECT_EQ(rotated, m > 2);
    }
}
