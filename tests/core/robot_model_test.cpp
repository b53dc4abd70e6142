// Robot model (1), q, wrap and every row of K_i3 (8).
#include "formation/robot_model.h"

#include <gtest/gtest.h>

using namespace formation;

TEST(Wrap, MapsIntoHalfOpenInterval) {
    EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);  // pi stays pi
    EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);  // -pi is outside (-pi, pi]
    EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
    EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
    EXPECT_NEAR(wrapAngle(-3 * kPi), kPi, 1e-12);
    EXPECT_NEAR(wrapAngle(kPi + 0.25), -kPi + 0.25, 1e-12);
    EXPECT_NEAR(wrapAngle(-kPi - 0.25), kPi - 0.25, 1e-12);
    EXPECT_NEAR(wrapAngle(7 * kPi / 4), -kPi / 4, 1e-12);
    EXPECT_NEAR(wrapAngle(1e6), std::remainder(1e6, 2 * kPi), 1e-9);
    EXPECT_TRUE(std::isnan(wrapAngle(INFINITY)));
    for (double a = -20.0; a < 20.0; a += 0.137) {
        const double w = wrapAngle(a);
        EXPECT_GT(w, -kPi);
        EXPECT_LE(w, kPi);
        EXPECT_NEAR(std::cos(w), std::cos(a), 1e-12);
        EXPECT_NEAR(std::sin(w), std::sin(a), 1e-12);
    }
}

TEST(Quantizer, MidTreadWithStepS) {
    const double s = 0.05;
    EXPECT_EQ(quantize(0.0, s), 0.0);
    EXPECT_EQ(quantize(0.02, s), 0.0);  // below s/2 -> 0 (the golden run's t = 0)
    EXPECT_DOUBLE_EQ(quantize(0.025, s), 0.05);  // s/2 rounds up: floor(1/2 + 1/2) = 1
    EXPECT_DOUBLE_EQ(quantize(0.0249, s), 0.0);
    EXPECT_DOUBLE_EQ(quantize(-0.025, s), 0.0);  // floor(-1/2 + 1/2) = 0
    EXPECT_DOUBLE_EQ(quantize(-0.0251, s), -0.05);
    EXPECT_DOUBLE_EQ(quantize(0.074, s), 0.05);
    EXPECT_DOUBLE_EQ(quantize(0.076, s), 0.1);
    EXPECT_DOUBLE_EQ(quantize(1.0, 0.3), 0.9);
}

TEST(Saturation, ClampsEachElement) {
    const Vec2 v = saturate({0.2, -0.4}, 0.15);
    EXPECT_EQ(v.x, 0.15);
    EXPECT_EQ(v.y, -0.15);
    EXPECT_EQ(saturate({0.1, -0.1}, 0.15), (Vec2{0.1, -0.1}));
}

TEST(Displacement, StraightLateralAndBackwards) {
    // u3 = 0 walks along theta + u2; u3 = 1 walks to the right of it (docs/paper-notes.md, (1)).
    Vec2 g = displacement(0.0, {0.05, 0.0, 0});
    EXPECT_NEAR(g.x, 0.05, 1e-15);
    EXPECT_NEAR(g.y, 0.0, 1e-15);
    g = displacement(0.0, {0.05, 0.0, 1});
    EXPECT_NEAR(g.x, 0.0, 1e-15);
    EXPECT_NEAR(g.y, -0.05, 1e-15);
    g = displacement(kPi / 2, {-0.1, kPi / 4, 0});
    EXPECT_NEAR(g.x, 0.1 * std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(g.y, -0.1 * std::sqrt(0.5), 1e-15);
}

namespace {
struct Row {
    double lo, hi;  // sector [lo, hi) in units of pi/8
    double sign, u2;
    int u3;
    double direction;  // expected direction of motion relative to theta, units of pi/4
};
// Eq. (8) row by row, with the direction docs/paper-notes.md derives for each.
const Row kRows[8] = {
    {-1, 1, +1, 0.0, 0, 0}, {-5, -3, +1, 0.0, 1, -2},     {1, 3, +1, kPi / 4, 0, 1}, {-3, -1, +1, kPi / 4, 1, -1},
    {3, 5, -1, 0.0, 1, 2},  {-7, -5, -1, kPi / 4, 0, -3}, {5, 7, -1, kPi / 4, 1, 3}, {7, 9, -1, 0.0, 0, 4},
};
}  // namespace

TEST(SubcontrollerK3, EveryRowOfEq8) {
    const double s = 0.05, w1 = 0.1234, theta = 0.3;
    for (int r = 0; r < 8; ++r) {
        const Row& row = kRows[r];
        for (double f : {0.0, 0.5, 0.999}) {  // inside [lo, hi), including the closed end
            double w2 = (row.lo + f * (row.hi - row.lo)) * kPi / 8;
            if (w2 > kPi) w2 -= 2 * kPi;  // "otherwise" row covers [7pi/8, pi] and (-pi, -7pi/8)
            if (f == 0.0 && r == 7) w2 = 7 * kPi / 8;
            SCOPED_TRACE("row " + std::to_string(r + 1) + " w2 = " + std::to_string(w2));
            EXPECT_EQ(sectorOfK3(w2), r);
            const Input u = subcontrollerK3({w1, w2}, s);
            EXPECT_DOUBLE_EQ(u.u1, quantize(row.sign * w1, s));
            EXPECT_DOUBLE_EQ(u.u2, row.u2);
            EXPECT_EQ(u.u3, row.u3);
            // The robot moves along theta + (centre of the sector).
            const Vec2 g = displacement(theta, u);
            const double dir = theta + row.direction * kPi / 4;
            EXPECT_NEAR(g.x, 0.1 * std::cos(dir), 1e-12);
            EXPECT_NEAR(g.y, 0.1 * std::sin(dir), 1e-12);
        }
    }
}

TEST(SubcontrollerK3, SectorBoundariesAreHalfOpen) {
    const double p8 = kPi / 8;
    EXPECT_EQ(sectorOfK3(-p8), 0);
    EXPECT_EQ(sectorOfK3(p8), 2);
    EXPECT_EQ(sectorOfK3(std::nextafter(p8, 0.0)), 0);
    EXPECT_EQ(sectorOfK3(3 * p8), 4);
    EXPECT_EQ(sectorOfK3(-3 * p8), 3);
    EXPECT_EQ(sectorOfK3(-5 * p8), 1);
    EXPECT_EQ(sectorOfK3(5 * p8), 6);
    EXPECT_EQ(sectorOfK3(-7 * p8), 5);
    EXPECT_EQ(sectorOfK3(7 * p8), 7);
    EXPECT_EQ(sectorOfK3(kPi), 7);
    EXPECT_EQ(sectorOfK3(std::nextafter(-kPi, 0.0)), 7);
}

TEST(SubcontrollerK2, PolarForm) {
    const Polar w = subcontrollerK2({0.03, 0.04}, 0.5);
    EXPECT_DOUBLE_EQ(w.w1, 0.05);
    EXPECT_NEAR(w.w2, std::atan2(0.04, 0.03) - 0.5, 1e-15);
    EXPECT_NEAR(subcontrollerK2({-1.0, -0.001}, 3.0).w2, wrapAngle(std::atan2(-0.001, -1.0) - 3.0), 1e-15);
}
