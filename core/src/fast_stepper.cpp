#include "formation/fast_stepper.h"

#include <algorithm>
#include <cmath>

namespace formation {

namespace {

/// Rows of eq. (8): sign of w1, u2, u3 (the same table as subcontrollerK3).
struct Row {
    double sign;
    double u2;
    int u3;
};
constexpr Row kRows[8] = {
    {+1.0, 0.0, 0},       {+1.0, 0.0, 1},       {+1.0, kPi / 4.0, 0}, {+1.0, kPi / 4.0, 1},
    {-1.0, 0.0, 1},       {-1.0, kPi / 4.0, 0}, {-1.0, kPi / 4.0, 1}, {-1.0, 0.0, 0},
};
/// Octant o (o = 0 is [-pi/8, pi/8), counter-clockwise) to the row of (8).
constexpr int kOctantRow[8] = {0, 2, 4, 6, 7, 5, 1, 3};
constexpr double kC8 = 0.92387953251128673848;  // cos(pi/8)
constexpr double kS8 = 0.38268343236508978178;  // sin(pi/8)

int referenceSector(double vx, double vy, double theta) {
    return sectorOfK3(subcontrollerK2({vx, vy}, theta).w2);
}

} // namespace

int sectorFast(double vx, double vy, double theta, double c, double s) {
    // (a, b) = R(-theta) v has the angle alpha = atan2(v) - theta. The sector
    // boundaries of (8) lie on the four lines at beta = pi/8, 3pi/8, 5pi/8,
    // 7pi/8; d_k = b cos(beta_k) - a sin(beta_k) = |v| sin(alpha - beta_k)
    // tells the side of each. The computed d_k and the reference angle are
    // both within ~1e-14 |v| of exact, so when every |d_k| > 1e-9 (|vx|+|vy|)
    // (i.e. alpha is more than ~1e-9 rad from every boundary) both agree;
    // otherwise (also for v = 0 and NaN) the reference expression decides.
    const double a = vx * c + vy * s, b = vy * c - vx * s;
    const double d1 = b * kC8 - a * kS8, d2 = b * kS8 - a * kC8;
    const double d3 = -b * kS8 - a * kC8, d4 = -b * kC8 - a * kS8;
    const double tol = 1e-9 * (std::fabs(vx) + std::fabs(vy));
    const double m = std::fmin(std::fmin(std::fabs(d1), std::fabs(d2)), std::fmin(std::fabs(d3), std::fabs(d4)));
    if (!(m > tol)) return referenceSector(vx, vy, theta);
    const int p = (d1 > 0.0) + (d2 > 0.0) + (d3 > 0.0) + (d4 > 0.0);
    return kOctantRow[d1 > 0.0 ? p : (8 - p) & 7];
}

FastStepper::FastStepper(const Scenario& sc) {
    const FormationController reference(sc);  // validation and the CSR of N_i
    const Topology& topo = reference.topology();
    n_ = topo.n;
    law_ = sc.controller.law;
    kappa_ = sc.controller.kappa;
    k_ = sc.controller.k;
    vbar_ = sc.controller.vbar;
    step_ = sc.controller.step;
    avoid_ = sc.avoidance.enabled;
    kappaPhi_ = sc.avoidance.kappaPhi;
    radius_ = sc.avoidance.radius;
    offset_ = topo.offset;
    nbr_ = topo.neighbours;
    rx_.resize(nbr_.size());
    ry_.resize(nbr_.size());
    degree_.resize(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i) {
        degree_[i] = static_cast<double>(topo.degree(i));
        const Vec2 pi = sc.formation[static_cast<std::size_t>(i)];
        for (int e = offset_[i]; e < offset_[i + 1]; ++e) {
            const Vec2 pj = sc.formation[static_cast<std::size_t>(nbr_[e])];
            rx_[e] = pi.x - pj.x;  // r_ij, the same rounding as the reference
            ry_[e] = pi.y - pj.y;
        }
    }
    // NaN never equals a theta, so every robot is refreshed on first use.
    cacheTheta_.assign(static_cast<std::size_t>(n_), std::nan(""));
    c0_.resize(static_cast<std::size_t>(n_));
    s0_.resize(static_cast<std::size_t>(n_));
    c1_.resize(static_cast<std::size_t>(n_));
    s1_.resize(static_cast<std::size_t>(n_));
    close_.reserve(64);
}

void FastStepper::refreshTrig(int i, double theta) {
    // Exactly the angles displacement() of (1) evaluates: theta + u2, u2 in {0, pi/4}.
    cacheTheta_[i] = theta;
    c0_[i] = std::cos(theta + 0.0);
    s0_[i] = std::sin(theta + 0.0);
    c1_[i] = std::cos(theta + kPi / 4.0);
    s1_[i] = std::sin(theta + kPi / 4.0);
}

void FastStepper::desiredVelocity(const LoopState& s, Vec2 d1, StepInputs& out) {
    const double* x = s.x.data();
    const double* y = s.y.data();
    const double* yx = s.yx.data();
    const double* yy = s.yy.data();
    double* ux = out.ux.data();
    double* uy = out.uy.data();
    ux[0] = d1.x;  // leader: u-tilde_1 = d_1(t), in-edges ignored (9)
    uy[0] = d1.y;
    const bool proposed = law_ == Law::Proposed;
    for (int i = 1; i < n_; ++i) {
        const int e0 = offset_[i], e1 = offset_[i + 1];
        double ax = 0.0, ay = 0.0;
        if (e0 != e1) {
            const double xi = x[i], yi = y[i];
            if (proposed) {  // (9)
                for (int e = e0; e < e1; ++e) {
                    const int j = nbr_[e];
                    ax += yx[j] - kappa_ * (xi - x[j] - rx_[e]);
                    ay += yy[j] - kappa_ * (yi - y[j] - ry_[e]);
                }
                ax /= degree_[i];
                ay /= degree_[i];
            } else {  // (5)
                for (int e = e0; e < e1; ++e) {
                    const int j = nbr_[e];
                    ax -= k_ * (xi - x[j] - rx_[e]);
                    ay -= k_ * (yi - y[j] - ry_[e]);
                }
            }
        }
        ux[i] = ax;
        uy[i] = ay;
    }
}

void FastStepper::addAvoidance(const LoopState& s, StepInputs& out) {
    // (11): + kappa_phi sum_{j in N'_i(x)} (x_i - x_j) / ||x_i - x_j||^3 over
    // all robots j != i within r (distance 0 skipped), in increasing j.
    const double* x = s.x.data();
    const double* y = s.y.data();
    const double r2 = radius_ * radius_;
    grid_.build(x, y, n_, radius_);
    const bool exhaustive = !grid_.outliers().empty();  // not reached from simulate() (finite states)
    const double reach = radius_ * (1.0 + 1e-9);         // cell rounding margin
    for (int i = 1; i < n_; ++i) {
        close_.clear();
        const double xi = x[i], yi = y[i];
        auto test = [&](int j) {
            if (j == i) return;
            const double dx = xi - x[j], dy = yi - y[j];
            const double d2 = dx * dx + dy * dy;
            if (d2 > r2 || d2 == 0.0) return;
            close_.push_back(j);
        };
        if (exhaustive) {
            for (int j = 0; j < n_; ++j) test(j);
        } else {
            grid_.forEachCandidate(xi, yi, reach, test);
            if (close_.size() > 1) std::sort(close_.begin(), close_.end());
        }
        double ax = out.ux[i], ay = out.uy[i];
        for (int j : close_) {
            const double dx = xi - x[j], dy = yi - y[j];
            const double d2 = dx * dx + dy * dy;
            const double d = std::sqrt(d2);
            const double c = kappaPhi_ / (d2 * d);
            ax += c * dx;
            ay += c * dy;
        }
        out.ux[i] = ax;
        out.uy[i] = ay;
    }
}

void FastStepper::computeInputs(const LoopState& s, Vec2 d1, bool quantized, StepInputs& out) {
    out.resize(n_);
    desiredVelocity(s, d1, out);
    if (avoid_) addAvoidance(s, out);
    const double c = vbar_;
    const double* th = s.theta.data();
    for (int i = 0; i < n_; ++i) {
        // K_i1 (6): v_i = sat_vbar(-xi_i1 + u-tilde_i)
        const double rx = -s.ex[i] + out.ux[i], ry = -s.ey[i] + out.uy[i];
        const double vx = std::fmin(std::fmax(rx, -c), c), vy = std::fmin(std::fmax(ry, -c), c);
        out.vx[i] = vx;
        out.vy[i] = vy;
        out.sat[i] = (vx != rx || vy != ry) ? 1 : 0;
        if (!quantized) {  // the unquantized twin: g = v
            out.u1[i] = std::hypot(vx, vy);
            out.u2[i] = 0.0;
            out.u3[i] = 0;
            out.gx[i] = vx;
            out.gy[i] = vy;
            continue;
        }
        const double theta = th[i];
        if (!(cacheTheta_[i] == theta)) refreshTrig(i, theta);
        const Row& row = kRows[sectorFast(vx, vy, theta, c0_[i], s0_[i])];  // (7), (8)
        // q(sign * ||v||_2): sqrt agrees with hypot to ~2 ulp, which can only
        // matter within 1e-9 of a step of q; there the reference norm is used.
        double z = row.sign * std::sqrt(vx * vx + vy * vy) / step_ + 0.5;
        double fz = std::floor(z);
        if (!(z - fz > 1e-9 && z - fz < 1.0 - 1e-9 && std::fabs(z) < 1e6)) {
            z = row.sign * std::hypot(vx, vy) / step_ + 0.5;
            fz = std::floor(z);
        }
        const double u1 = step_ * fz;
        out.u1[i] = u1;
        out.u2[i] = row.u2;
        out.u3[i] = static_cast<std::int8_t>(row.u3);
        // g(theta, u) of (1), the same expression as displacement().
        const bool turn = row.u2 != 0.0;
        const double cp = turn ? c1_[i] : c0_[i], sp = turn ? s1_[i] : s0_[i];
        const double a = 1.0 - row.u3, b = static_cast<double>(row.u3);
        out.gx[i] = u1 * (a * cp + b * sp);
        out.gy[i] = u1 * (a * sp - b * cp);
    }
}

bool FastStepper::advance(LoopState& s, const StepInputs& in) {
    const int n = s.size();
    double acc = 0.0;
    for (int i = 0; i < n; ++i) {
        const double gx = in.gx[i], gy = in.gy[i];
        s.x[i] += gx;
        s.y[i] += gy;
        const double th = s.theta[i] + in.u2[i];
        s.theta[i] = (th > -kPi && th <= kPi) ? th : wrapAngle(th);
        s.ex[i] = gx - in.vx[i];  // xi_i1(t+1) = g - v (6)
        s.ey[i] = gy - in.vy[i];
        s.yx[i] = gx;             // xi_i0(t+1) = g (9)
        s.yy[i] = gy;
        acc += s.x[i] + s.y[i] + s.ex[i] + s.ey[i];
    }
    return std::isfinite(acc);
}

} // namespace formation
