#include "formation/fast_stepper.h"

#include <algorithm>
#include <cmath>

namespace formation {

namespace {

constexpr double kSign[2] = {1.0, -1.0};
constexpr double kU2[2] = {0.0, kPi / 4.0};  // u_i2 of the rows of (8)
constexpr double kC8 = 0.92387953251128673848;  // cos(pi/8)
constexpr double kS8 = 0.38268343236508978178;  // sin(pi/8)
/// Sign pattern (bit k: d_{k+1} > 0) to the row of (8); -1 for patterns that
/// no angle produces. Octants counter-clockwise from [-pi/8, pi/8): patterns
/// 0, 1, 3, 7, 15, 14, 12, 8 are rows 0, 2, 4, 6, 7, 5, 1, 3.
constexpr int kPatternRow[16] = {0, 2, -1, 4, -1, -1, -1, 6, 3, -1, -1, -1, 1, -1, 5, 7};

[[gnu::noinline]] int referenceSector(double vx, double vy, double theta) {
    return sectorOfK3(subcontrollerK2({vx, vy}, theta).w2);
}

/// sat_c(v) of (6) without the libm calls: the same value as
/// fmin(fmax(v, -c), c) for every v (NaN gives -c, signed zeros kept).
inline double clampVbar(double v, double c) {
    const double t = v >= -c ? v : -c;
    return t <= c ? t : c;
}

// (a, b) = R(-theta) v has the angle alpha = atan2(v) - theta. The sector
// boundaries of (8) lie on the four lines at beta = pi/8, 3pi/8, 5pi/8,
// 7pi/8; d_k = b cos(beta_k) - a sin(beta_k) = |v| sin(alpha - beta_k)
// tells the side of each. The computed d_k and the reference angle are
// both within ~1e-14 |v| of exact, so when every |d_k| > 1e-9 (|vx|+|vy|)
// (i.e. alpha is more than ~1e-9 rad from every boundary) both agree;
// otherwise (also for v = 0 and NaN) the reference expression decides.
inline int sectorInline(double vx, double vy, double theta, double c, double s) {
    const double a = vx * c + vy * s, b = vy * c - vx * s;
    const double d1 = b * kC8 - a * kS8, d2 = b * kS8 - a * kC8;
    const double d3 = -b * kS8 - a * kC8, d4 = -b * kC8 - a * kS8;
    const double tol = 1e-9 * (std::fabs(vx) + std::fabs(vy));
    const bool clear = (std::fabs(d1) > tol) & (std::fabs(d2) > tol) & (std::fabs(d3) > tol) & (std::fabs(d4) > tol);
    const int row = kPatternRow[(d1 > 0.0) | (d2 > 0.0) << 1 | (d3 > 0.0) << 2 | (d4 > 0.0) << 3];
    if (!clear || row < 0) [[unlikely]] return referenceSector(vx, vy, theta);
    return row;
}

} // namespace

int sectorFast(double vx, double vy, double theta, double c, double s) { return sectorInline(vx, vy, theta, c, s); }

FastStepper::FastStepper(const Scenario& sc) {
    const FormationController reference(sc);  // validation and the CSR of N_i
    const Topology& topo = reference.topology();
    n_ = topo.n;
    law_ = sc.controller.law;
    kappa_ = sc.controller.kappa;
    k_ = sc.controller.k;
    vbar_ = sc.controller.vbar;
    step_ = sc.controller.step;
    invStep_ = 1.0 / step_;
    for (int k = 0; k < kQ; ++k) {
        const double h = (k + 0.5) * step_;
        qLo_[k] = h * h * (1.0 - 1e-9);
        qHi_[k] = h * h * (1.0 + 1e-9);
    }
    qMax_ = qLo_[kQ - 1];
    useTable_ = 2.0 * vbar_ * vbar_ * (1.0 + 1e-6) < qMax_;  // |v| <= sqrt(2) vbar never reaches the last step
    avoid_ = sc.avoidance.enabled;
    kappaPhi_ = sc.avoidance.kappaPhi;
    radius_ = sc.avoidance.radius;
    offset_ = topo.offset;
    nbr_ = topo.neighbours;
    rx_.resize(nbr_.size());
    rowOf_.resize(nbr_.size());
    ry_.resize(nbr_.size());
    degree_.resize(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i) {
        degree_[i] = static_cast<double>(std::max(1, topo.degree(i)));
        const Vec2 pi = sc.formation[static_cast<std::size_t>(i)];
        for (int e = offset_[i]; e < offset_[i + 1]; ++e) {
            const Vec2 pj = sc.formation[static_cast<std::size_t>(nbr_[e])];
            rowOf_[e] = i;
            rx_[e] = pi.x - pj.x;  // r_ij, the same rounding as the reference
            ry_[e] = pi.y - pj.y;
        }
    }
    // NaN never equals a theta, so every slot is filled on first use.
    slots_.assign(static_cast<std::size_t>(n_) * 8, TrigSlot{std::nan(""), {0.0, 0.0, 0.0, 0.0}});
    slot_.assign(static_cast<std::size_t>(n_), 0);
    close_.reserve(64);
}

const FastStepper::TrigSlot& FastStepper::trigSlow(int i, double theta) {
    TrigSlot* robot = &slots_[static_cast<std::size_t>(i) * 8];
    const int k = slot_[i];
    for (int m = 1; m < 8; ++m) {  // out of step (another state, or a new cycle value)
        const int j = (k + m) & 7;
        if (robot[j].theta == theta) {
            slot_[i] = static_cast<std::uint8_t>(j);
            return robot[j];
        }
    }
    // Exactly the angles displacement() of (1) evaluates: theta + u2, u2 in {0, pi/4}.
    TrigSlot& t = robot[k];
    t = {theta, {std::cos(theta + 0.0), std::sin(theta + 0.0), std::cos(theta + kPi / 4.0), std::sin(theta + kPi / 4.0)}};
    return t;
}

void FastStepper::desiredVelocity(const LoopState& s, Vec2 d1, StepInputs& out) {
    const double* x = s.x.data();
    const double* y = s.y.data();
    const double* yx = s.yx.data();
    const double* yy = s.yy.data();
    double* ux = out.ux.data();
    double* uy = out.uy.data();
    // One flat pass over the edges of the followers (CSR order, so each sum
    // is accumulated in the reference's order, from 0.0) instead of a loop
    // per robot whose varying trip count the branch predictor misses.
    std::fill(ux + 1, ux + n_, 0.0);
    std::fill(uy + 1, uy + n_, 0.0);
    const int* nbr = nbr_.data();
    const int* row = rowOf_.data();
    const double* rx = rx_.data();
    const double* ry = ry_.data();
    const int e1 = offset_[n_];
    if (law_ == Law::Proposed) {
        // (9): (1/|N_i|) sum_j (y_j - kappa (x_i - x_j - r_ij))
        for (int e = offset_[1]; e < e1; ++e) {
            const int i = row[e], j = nbr[e];
            ux[i] += yx[j] - kappa_ * (x[i] - x[j] - rx[e]);
            uy[i] += yy[j] - kappa_ * (y[i] - y[j] - ry[e]);
        }
        for (int i = 1; i < n_; ++i) {  // degree_ is 1 for |N_i| = 0: 0 / 1 = 0 like the reference
            ux[i] /= degree_[i];
            uy[i] /= degree_[i];
        }
    } else {
        // (5): -k sum_j (x_i - x_j - r_ij)
        for (int e = offset_[1]; e < e1; ++e) {
            const int i = row[e], j = nbr[e];
            ux[i] -= k_ * (x[i] - x[j] - rx[e]);
            uy[i] -= k_ * (y[i] - y[j] - ry[e]);
        }
    }
    ux[0] = d1.x;  // leader: u-tilde_1 = d_1(t), in-edges ignored (9)
    uy[0] = d1.y;
}

void FastStepper::addAvoidance(const LoopState& s, StepInputs& out) {
    // (11): + kappa_phi sum_{j in N'_i(x)} (x_i - x_j) / ||x_i - x_j||^3 over
    // all robots j != i within r (distance 0 skipped), in increasing j.
    const double* x = s.x.data();
    const double* y = s.y.data();
    const double r2 = radius_ * radius_;
    // Small teams: the scan over all j (in increasing j, no sort) is cheaper
    // than the grid. Non-finite positions (not reached from simulate()) too.
    bool exhaustive = n_ <= 32;
    if (!exhaustive) {
        grid_.build(x, y, n_, radius_);
        exhaustive = !grid_.outliers().empty();
    }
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
        const double vx = clampVbar(rx, c), vy = clampVbar(ry, c);
        out.vx[i] = vx;
        out.vy[i] = vy;
        out.sat[i] = static_cast<std::uint8_t>((vx != rx) | (vy != ry));
        if (!quantized) {  // the unquantized twin: g = v
            out.u1[i] = std::hypot(vx, vy);
            out.u2[i] = 0.0;
            out.u3[i] = 0;
            out.gx[i] = vx;
            out.gy[i] = vy;
            continue;
        }
        const double theta = th[i];
        const TrigSlot* tr = &slots_[static_cast<std::size_t>(i) * 8 + slot_[i]];
        if (!(tr->theta == theta)) [[unlikely]] tr = &trigSlow(i, theta);
        const int r = sectorInline(vx, vy, theta, tr->cs[0], tr->cs[1]);  // (7), (8)
        const int neg = r >> 2;  // rows 4..7 have the sign -1 (table lookups, no branch)
        const double sign = kSign[neg];
        const int turn = (0x6c >> r) & 1;  // rows 2, 3, 5, 6 have u2 = pi/4
        const int u3 = (0x5a >> r) & 1;    // rows 1, 3, 4, 6 have u3 = 1
        // q(sign * ||v||_2) = s floor(sign ||v|| / s + 1/2) = s * sign * m with
        // m = #{k >= 1 : ||v||^2 > ((k - 1/2) s)^2} (for either sign, away from
        // the half-integers). Counting against thresholds 1e-9 below and above
        // each ((k - 1/2) s)^2 gives m unless ||v||^2 is that close to one;
        // there (and for NaN) the reference expression decides. Without the
        // table (vbar / s large) sqrt is used, with the same kind of fallback.
        double fz;
        const double w2 = vx * vx + vy * vy;
        if (useTable_) {
            int mLo = 0, mHi = 0;
            for (int k = 0; k < kQ; ++k) {
                mLo += w2 >= qHi_[k];
                mHi += w2 >= qLo_[k];
            }
            fz = static_cast<double>((mLo ^ -neg) + neg);  // +-m, and +0 for m = 0 like floor
            if (mLo != mHi || !(w2 <= qMax_)) [[unlikely]]
                fz = std::floor(sign * std::hypot(vx, vy) / step_ + 0.5);
        } else {
            const double z = sign * std::sqrt(w2) * invStep_ + 0.5;
            fz = std::floor(z);
            if (!(z - fz > 1e-9 && z - fz < 1.0 - 1e-9 && std::fabs(z) < 1e6)) [[unlikely]]
                fz = std::floor(sign * std::hypot(vx, vy) / step_ + 0.5);
        }
        const double u1 = step_ * fz;
        out.u1[i] = u1;
        out.u2[i] = kU2[turn];
        out.u3[i] = static_cast<std::int8_t>(u3);
        // g(theta, u) of (1), the same expression as displacement().
        const double cp = tr->cs[2 * turn], sp = tr->cs[2 * turn + 1];
        const double a = 1.0 - u3, b = static_cast<double>(u3);
        out.gx[i] = u1 * (a * cp + b * sp);
        out.gy[i] = u1 * (a * sp - b * cp);
        slot_[i] = static_cast<std::uint8_t>((slot_[i] + turn) & 7);  // where theta(t+1) will be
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
