#include "formation/robot_model.h"

namespace formation {

double wrapAngle(double a) {
    if (!std::isfinite(a)) return std::nan("");
    if (a > -kPi && a <= kPi) {
        // Already in range. Still normalise through the same arithmetic as
        // below only when needed, so in-range angles are returned unchanged.
        return a;
    }
    double r = std::fmod(a + kPi, 2.0 * kPi);
    if (r <= 0.0) r += 2.0 * kPi;
    return r - kPi;
}

int sectorOfK3(double w2) {
    constexpr double p8 = kPi / 8.0;
    if (w2 >= -p8 && w2 < p8) return 0;                 // [-pi/8, pi/8)
    if (w2 >= -5.0 * p8 && w2 < -3.0 * p8) return 1;    // [-5pi/8, -3pi/8)
    if (w2 >= p8 && w2 < 3.0 * p8) return 2;            // [pi/8, 3pi/8)
    if (w2 >= -3.0 * p8 && w2 < -p8) return 3;          // [-3pi/8, -pi/8)
    if (w2 >= 3.0 * p8 && w2 < 5.0 * p8) return 4;      // [3pi/8, 5pi/8)
    if (w2 >= -7.0 * p8 && w2 < -5.0 * p8) return 5;    // [-7pi/8, -5pi/8)
    if (w2 >= 5.0 * p8 && w2 < 7.0 * p8) return 6;      // [5pi/8, 7pi/8)
    return 7;                                           // otherwise
}

Input subcontrollerK3(Polar w, double s) {
    // Rows of eq. (8): sign of w1, u2, u3.
    static constexpr struct { double sign; double u2; int u3; } kRows[8] = {
        {+1.0, 0.0, 0},       {+1.0, 0.0, 1},       {+1.0, kPi / 4.0, 0}, {+1.0, kPi / 4.0, 1},
        {-1.0, 0.0, 1},       {-1.0, kPi / 4.0, 0}, {-1.0, kPi / 4.0, 1}, {-1.0, 0.0, 0},
    };
    const auto& row = kRows[sectorOfK3(w.w2)];
    return {quantize(row.sign * w.w1, s), row.u2, row.u3};
}

} // namespace formation
