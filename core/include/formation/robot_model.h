#pragma once
// Robot model (1) and the pure functions of the subcontrollers K_i1..K_i3
// (6)-(8), as read in docs/paper-notes.md.

#include "formation/types.h"

#include <cstdint>

namespace formation {

inline constexpr double kPi = 3.14159265358979323846;

/// Body width of a robot in metres: two robots closer than this have collided
/// (used for the collision figures and for drawing; the paper gives no size).
inline constexpr double kRobotWidth = 0.15;

/// wrap(a): the angle a mapped into (-pi, pi]. Non-finite input gives NaN.
double wrapAngle(double a);

/// q(a) = s * floor(a / s + 1/2): mid-tread uniform quantizer with step s (K_i3, eq. (8)).
inline double quantize(double a, double s) { return s * std::floor(a / s + 0.5); }

/// sat_c(v): each element of v clamped to [-c, c] (K_i1, eq. (6)).
inline Vec2 saturate(Vec2 v, double c) { return {std::fmin(std::fmax(v.x, -c), c), std::fmin(std::fmax(v.y, -c), c)}; }

/// The discrete-valued input u_i = (u_i1, u_i2, u_i3) of robot i.
struct Input {
    double u1 = 0.0;  ///< translational step, a multiple of s
    double u2 = 0.0;  ///< rotation, 0 or pi/4 (the values (8) produces)
    int u3 = 0;  ///< movement type: 0 straight, 1 lateral
};

/// g(theta, u) of eq. (1): the displacement x_i(t+1) - x_i(t) =
/// u1 * R(theta + u2) * [1 - u3, -u3]^T.
inline Vec2 displacement(double theta, const Input& u) {
    const double phi = theta + u.u2;
    const double c = std::cos(phi), s = std::sin(phi);
    const double a = 1.0 - u.u3, b = static_cast<double>(u.u3);
    return {u.u1 * (a * c + b * s), u.u1 * (a * s - b * c)};
}

/// K_i2, eq. (7): w_i = (||v_i||_2, wrap(atan2(v_i2, v_i1) - theta_i)).
struct Polar {
    double w1 = 0.0;
    double w2 = 0.0;
};
inline Polar subcontrollerK2(Vec2 v, double theta) { return {norm2(v), wrapAngle(std::atan2(v.y, v.x) - theta)}; }

/// Row (0..7) of eq. (8) that applies to w2 in (-pi, pi], in the order the
/// paper lists the rows (row 7 is "otherwise").
int sectorOfK3(double w2);

/// K_i3, eq. (8): the discrete input for w = (w1, w2) with step s.
Input subcontrollerK3(Polar w, double s);

/// The paper's rotation step is pi/4: m = 4 rotation divisions.
inline constexpr int kPaperRotationDivisions = 4;
/// Largest m accepted (an even integer >= 2; docs/scenario-format.md).
inline constexpr int kMaxRotationDivisions = 1024;

/// (8) generalised to a rotation step of pi/m (m even, >= 2; docs/rotation-step.md):
/// with 2m movement directions relative to theta_i, sector k (k = -m+1 .. m-1)
/// is w2 in [(k - 1/2) pi/m, (k + 1/2) pi/m) and sector m is the rest, [(m - 1/2) pi/m, pi] u (-pi, -(m - 1/2) pi/m).
/// Returns k in -m+1 .. m for w2 in (-pi, pi].
int rotationSectorOf(double w2, int m);

/// K_i3 for the rotation step pi/m: for sector k, j = k mod (m/2), u2 = j pi/m
/// and o = (k - j) pi/m (a multiple of pi/2, mod 2 pi) picks the row:
/// o = 0 -> (q(w1), u2, 0); o = 3pi/2 -> (q(w1), u2, 1);
/// o = pi/2 -> (q(-w1), u2, 1); o = pi -> (q(-w1), u2, 0).
/// For m = 4 this is (8) row by row (tests/core/rotation_test.cpp checks it);
/// subcontrollerK3(w, s, 4) is the paper's expression itself.
Input subcontrollerK3General(Polar w, double s, int m);

/// K_i3 with m rotation divisions: (8) for m = 4, subcontrollerK3General otherwise.
inline Input subcontrollerK3(Polar w, double s, int m) {
    return m == kPaperRotationDivisions ? subcontrollerK3(w, s) : subcontrollerK3General(w, s, m);
}

}  // namespace formation
