// e-bar_inf (core/src/quantization_inf.cpp): the sup of ||g - v||_inf over the
// quantizer's error set, against a dense brute-force grid and the quantizer itself.
#include "formation/analysis.h"
#include "formation/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace formation;

namespace {

/// max ||g - v||_inf over a dense grid of v in the box and of the direction
/// error delta in [-pi/(2m), pi/(2m)], both tie rules of q (a lower bound of the sup).
double bruteForce(double s, double vbar, int m, int nv, int nd) {
    const double a = kPi / (2.0 * m);
    double best = 0.0;
    for (int ix = 0; ix <= nv; ++ix)
        for (int iy = 0; iy <= nv; ++iy) {
            const double vx = -vbar + 2.0 * vbar * ix / nv, vy = -vbar + 2.0 * vbar * iy / nv;
            const double r = std::hypot(vx, vy), phi = std::atan2(vy, vx);
            for (double q : {s * std::floor(r / s + 0.5), s * std::ceil(r / s - 0.5)})
                for (int id = 0; id <= nd; ++id) {
                    const double psi = phi - a + 2.0 * a * id / nd;
                    best = std::max({best, std::fabs(q * std::cos(psi) - vx), std::fabs(q * std::sin(psi) - vy)});
                }
        }
    return best;
}

}  // namespace

TEST(QuantizationErrorInf, PaperSetting) {
    const double e = quantizationErrorInf(0.05, 0.15, 4);
    EXPECT_NEAR(e, 0.0734633, 1e-7);
    EXPECT_LT(e, quantizationErrorBound(0.05, 0.15, 4));  // (20) bounds the 2-norm loosely
}

TEST(QuantizationErrorInf, AgainstADenseGrid) {
    struct Case {
        double s, vbar;
        int m;
    };
    for (const Case c : {Case{0.05, 0.15, 4}, Case{0.05, 0.15, 2}, Case{0.05, 0.15, 6}, Case{0.05, 0.15, 16},
                         Case{0.005, 0.15, 4}, Case{0.3, 0.15, 4}, Case{0.02, 0.1, 8}, Case{1.0, 0.15, 4}}) {
        const double e = quantizationErrorInf(c.s, c.vbar, c.m);
        const double grid = bruteForce(c.s, c.vbar, c.m, 240, 32);
        EXPECT_GE(e, grid) << c.s << " " << c.vbar << " " << c.m;  // an upper bound of the sup
        EXPECT_LE(e, grid + 2e-3 * c.vbar) << c.s << " " << c.vbar << " " << c.m;  // and close to it
    }
}

TEST(QuantizationErrorInf, BoundsTheQuantizer) {
    // K_i2, K_i3 and (1) themselves on random v in the box and headings.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int m : {2, 4, 6, 8}) {
        const double s = 0.05, vbar = 0.15, e = quantizationErrorInf(s, vbar, m);
        double worst = 0.0;
        for (int k = 0; k < 200000; ++k) {
            const Vec2 v{vbar * u(rng), vbar * u(rng)};
            const double theta = kPi * u(rng);
            const Vec2 g = displacement(theta, subcontrollerK3(subcontrollerK2(v, theta), s, m));
            worst = std::max({worst, std::fabs(g.x - v.x), std::fabs(g.y - v.y)});
        }
        EXPECT_LE(worst, e) << m;
        EXPECT_GT(worst, 0.98 * e) << m;  // the sup is nearly reached
    }
}

TEST(QuantizationErrorInf, BadInputIsNaN) {
    EXPECT_TRUE(std::isnan(quantizationErrorInf(0.0, 0.15, 4)));
    EXPECT_TRUE(std::isnan(quantizationErrorInf(0.05, -1.0, 4)));
}

TEST(QuantizationErrorInf, LargeRatioIsFast) {
    // vbar / s = 10^4 (the limits of the parameters): thousands of pieces.
    const double e = quantizationErrorInf(0.001, 10.0, 4);
    EXPECT_GT(e, 0.0);
    EXPECT_LT(e, quantizationErrorBound(0.001, 10.0, 4));
}
