#include "formation/robot_model.h"

#include <algorithm>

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
    if (w2 >= -p8 && w2 < p8) return 0;  // [-pi/8, pi/8)
    if (w2 >= -5.0 * p8 && w2 < -3.0 * p8) return 1;  // [-5pi/8, -3pi/8)
    if (w2 >= p8 && w2 < 3.0 * p8) return 2;  // [pi/8, 3pi/8)
    if (w2 >= -3.0 * p8 && w2 < -p8) return 3;  // [-3pi/8, -pi/8)
    if (w2 >= 3.0 * p8 && w2 < 5.0 * p8) return 4;  // [3pi/8, 5pi/8)
    if (w2 >= -7.0 * p8 && w2 < -5.0 * p8) return 5;  // [-7pi/8, -5pi/8)
    if (w2 >= 5.0 * p8 && w2 < 7.0 * p8) return 6;  // [5pi/8, 7pi/8)
    return 7;  // otherwise
}

Input subcontrollerK3(Polar w, double s) {
    // Rows of eq. (8): sign of w1, u2, u3.
    static constexpr struct {
        double sign;
        double u2;
        int u3;
    } kRows[8] = {
        {+1.0, 0.0, 0}, {+1.0, 0.0, 1},       {+1.0, kPi / 4.0, 0}, {+1.0, kPi / 4.0, 1},
        {-1.0, 0.0, 1}, {-1.0, kPi / 4.0, 0}, {-1.0, kPi / 4.0, 1}, {-1.0, 0.0, 0},
    };
    const auto& row = kRows[sectorOfK3(w.w2)];
    return {quantize(row.sign * w.w1, s), row.u2, row.u3};
}

int rotationSectorOf(double w2, int m) {
    if (std::isnan(w2)) return m;  // like sectorOfK3's "otherwise"
    // The boundaries (2k - 1) pi / (2m) are compared exactly, so the half-open
    // intervals hold at the boundaries; the division only gives a first guess.
    const double half = kPi / (2.0 * m);
    auto lower = [&](int k) { return (2.0 * k - 1.0) * half; };  // left end of sector k
    int k = static_cast<int>(std::floor(w2 / (2.0 * half) + 0.5));
    k = std::clamp(k, -m + 1, m);
    while (k > -m + 1 && w2 < lower(k)) --k;
    while (k < m && w2 >= lower(k + 1)) ++k;
    if (k == -m + 1 && w2 < lower(k)) return m;  // (-pi, -(m - 1/2) pi/m) belongs to sector m
    return k;
}

Input subcontrollerK3General(Polar w, double s, int m) {
    const int h = m / 2;
    const int k = rotationSectorOf(w.w2, m);
    const int j = ((k % h) + h) % h;
    const int o = (((k - j) / h) % 4 + 4) % 4;  // (k - j) pi/m in units of pi/2
    const double u2 = j * (kPi / m);
    switch (o) {
    case 0: return {quantize(w.w1, s), u2, 0};
    case 3: return {quantize(w.w1, s), u2, 1};
    case 1: return {quantize(-w.w1, s), u2, 1};
    default: return {quantize(-w.w1, s), u2, 0};
    }
}

}  // namespace formation
