// e-bar_inf: the sup of ||xi||_inf, xi = g - v the quantization error of (8)
// (docs/rotation-step.md for pi/m), over every v in the sat box
// [-vbar, vbar]^2 and every heading theta, for the step s and m rotation
// divisions (docs/analysis.md, "The sharp Theorem 1").
//
// With r = ||v||_2, phi = arg v, K_i3 moves the robot by q along phi - delta,
// |delta| <= a = pi/(2m) (every delta is reached by some heading), with
// q = s round(r / s) (either tie rule). By the symmetries of the box
// (vx <-> vy swaps the coordinates of xi, vx -> -vx and vy -> -vy flip them),
// the sup of ||xi||_inf is the sup of |xi_x| over phi in [0, pi/2]:
//
//   f_q(r, phi) = max_{|psi - phi| <= a} |q cos psi - r cos phi|
//               = max over c in {cos(phi - a), cos(phi + a), 1 if phi <= a} of |q c - r cos phi|
//
// (|q c - x| is convex in c, so the extremes of cos over the window suffice).
// q = k s on the closed piece r in [(k - 1/2) s, (k + 1/2) s] (both tie
// rules), where f_q is convex in r, so its maximum over the piece is at
// r = (k - 1/2) s or r = min((k + 1/2) s, R(phi)), R(phi) = vbar / max(cos, sin)
// the box's edge; r >= rho holds on phi in [acos(vbar/rho), asin(vbar/rho)].
// Every branch is then |A cos(phi + gamma) + K| on a known interval (r
// constant, or r = R with r cos phi = vbar below pi/4): closed form. The one
// exception, r = R above pi/4 (r cos phi = vbar cot phi), is maximised by a
// best-first branch and bound with |h''| <= q + 4 vbar (an interval's
// maximum is at most its larger end value + (q + 4 vbar) h^2 / 8) to
// kTolerance vbar. The figure returned is the largest value found plus that
// tolerance and a rounding margin: an upper bound at most 1e-12 vbar above the sup.

#include "formation/analysis.h"
#include "formation/robot_model.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

namespace formation {

namespace {

constexpr double kTolerance = 1e-13;  ///< relative to vbar (the branch and bound)
constexpr double kRounding = 1e-13;  ///< relative to vbar: rounding of the evaluations

/// max over phi in [p0, p1] of |A cos(phi + gamma) + K|.
double sinusoidMax(double amp, double gamma, double k, double p0, double p1) {
    const double u0 = p0 + gamma, u1 = p1 + gamma;
    auto contains = [&](double x) {  // some x + 2 pi j in [u0, u1]
        const double j = std::ceil((u0 - x) / (2.0 * kPi));
        return x + 2.0 * kPi * j <= u1;
    };
    const double c0 = std::cos(u0), c1 = std::cos(u1);
    const double cmax = contains(0.0) ? 1.0 : std::max(c0, c1), cmin = contains(kPi) ? -1.0 : std::min(c0, c1);
    return std::max(std::fabs(amp * cmax + k), std::fabs(amp * cmin + k));
}

/// max over [p0, p1] of |q c - r cos phi| for the branches c of the window,
/// r constant: q cos(phi + beta) - r cos phi = A cos(phi + gamma).
double constantRadius(double q, double r, double a, double p0, double p1) {
    double best = 0.0;
    for (double beta : {-a, a}) {
        const double re = q * std::cos(beta) - r, im = q * std::sin(beta);
        best = std::max(best, sinusoidMax(std::hypot(re, im), std::atan2(im, re), 0.0, p0, p1));
    }
    if (p0 <= a) best = std::max(best, sinusoidMax(r, 0.0, -q, p0, std::min(p1, a)));  // |r cos phi - q|
    return best;
}

/// The same on the box's edge r = R(phi), [p0, p1] inside [0, pi/2].
double onTheEdge(double q, double vbar, double a, double p0, double p1) {
    double best = 0.0;
    const double quarter = kPi / 4.0;
    if (p0 < quarter) {  // r cos phi = vbar
        const double e1 = std::min(p1, quarter);
        for (double beta : {-a, a}) best = std::max(best, sinusoidMax(q, beta, -vbar, p0, e1));
        if (p0 <= a) best = std::max(best, std::fabs(q - vbar));
    }
    if (p1 <= quarter) return best;
    // r cos phi = vbar cot phi: h(phi) = +-(q cos(phi + beta) - vbar cot phi), |h''| <= q + 4 vbar.
    const double lo = std::max(p0, quarter), curv = q + 4.0 * vbar, tol = kTolerance * vbar;
    for (double beta : {-a, a})
        for (double sign : {-1.0, 1.0}) {
            auto h = [&](double phi) { return sign * (q * std::cos(phi + beta) - vbar / std::tan(phi)); };
            struct Cell {
                double p0, p1, h0, h1, ub;
                bool operator<(const Cell& o) const { return ub < o.ub; }
            };
            auto cell = [&](double x0, double x1, double h0, double h1) {
                return Cell{x0, x1, h0, h1, std::max(h0, h1) + curv * (x1 - x0) * (x1 - x0) / 8.0};
            };
            std::priority_queue<Cell> open;
            const double h0 = h(lo), h1 = h(p1);
            best = std::max({best, h0, h1});
            open.push(cell(lo, p1, h0, h1));
            while (!open.empty()) {
                const Cell c = open.top();
                open.pop();
                if (c.ub <= best + tol) break;
                const double mid = 0.5 * (c.p0 + c.p1), hm = h(mid);
                best = std::max(best, hm);
                open.push(cell(c.p0, mid, c.h0, hm));
                open.push(cell(mid, c.p1, hm, c.h1));
            }
        }
    return best;
}

/// [first, second] of phi in [0, pi/2] with R(phi) >= rho (empty: first > second).
std::pair<double, double> reach(double vbar, double rho) {
    if (rho <= vbar) return {0.0, kPi / 2.0};
    if (rho > std::sqrt(2.0) * vbar) return {1.0, 0.0};
    return {std::acos(vbar / rho), std::asin(vbar / rho)};
}

/// The piece q with r in [lo, hi]: max over phi of f_q at r = lo and r = min(hi, R(phi)).
double piece(double q, double lo, double hi, double vbar, double a) {
    double best = 0.0;
    const auto [l0, l1] = reach(vbar, lo);
    if (l0 > l1) return 0.0;  // the piece lies outside the box
    best = constantRadius(q, lo, a, l0, l1);
    const auto [h0, h1] = reach(vbar, hi);
    if (h0 <= h1) {
        best = std::max(best, constantRadius(q, hi, a, h0, h1));  // R >= hi
        if (l0 < h0) best = std::max(best, onTheEdge(q, vbar, a, l0, h0));  // lo <= R < hi
        if (h1 < l1) best = std::max(best, onTheEdge(q, vbar, a, h1, l1));
    } else {
        best = std::max(best, onTheEdge(q, vbar, a, l0, l1));
    }
    return best;
}

}  // namespace

double quantizationErrorInf(double s, double vbar, int m) {
    if (!(s > 0.0) || !(vbar > 0.0) || m < 1 || !std::isfinite(s) || !std::isfinite(vbar)) return std::nan("");
    const double a = kPi / (2.0 * m), ca = std::cos(a);
    double best = 0.0;
    const double rmax = std::sqrt(2.0) * vbar;
    // Pieces inside the disc r <= vbar allow every phi: max_phi f_q(r, .) = |q e^{-i a} - r|,
    // largest at the largest such piece's ends.
    auto amplitude = [&](double q, double r) { return std::sqrt(std::max(0.0, q * q + r * r - 2.0 * q * r * ca)); };
    const long long inner = static_cast<long long>(std::floor(vbar / s - 0.5));  // (k + 1/2) s <= vbar
    for (long long k = std::max(0LL, inner - 1); k <= inner; ++k) {
        const double q = static_cast<double>(k) * s;
        best = std::max({best, amplitude(q, std::max(0.0, (static_cast<double>(k) - 0.5) * s)),
                         amplitude(q, (static_cast<double>(k) + 0.5) * s)});
    }
    for (long long k = std::max(0LL, inner + 1);; ++k) {
        const double q = static_cast<double>(k) * s;
        const double lo = std::max(0.0, (static_cast<double>(k) - 0.5) * s), hi = (static_cast<double>(k) + 0.5) * s;
        if (lo > rmax) break;
        // Without the box: an upper bound of the piece; skip it when it cannot win.
        if (std::max(amplitude(q, lo), amplitude(q, std::min(hi, rmax))) <= best) continue;
        best = std::max(best, piece(q, lo, hi, vbar, a));
    }
    return best + (kTolerance + kRounding) * vbar;
}

}  // namespace formation
