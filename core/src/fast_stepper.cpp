#include "formation/fast_stepper.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>

namespace formation {

namespace {

constexpr double kC8 = 0.92387953251128673848;  // cos(pi/8)
constexpr double kS8 = 0.38268343236508978178;  // sin(pi/8)
/// The trig cache of a robot: 8 slots of 8 doubles, one cache line each when
/// aligned: theta (NaN: empty), cos, sin of theta + 0 and of theta + pi/4
/// (the angles displacement() of (1) evaluates), 3 unused (one line is read
/// per robot and step).
constexpr std::int64_t kBlock = 64, kSlotSize = 8;
[[gnu::noinline]] int referenceSector(double vx, double vy, double theta) {
    return sectorOfK3(subcontrollerK2({vx, vy}, theta).w2);
}

/// sat_c(v) of (6) without the libm calls: the same value as
/// fmin(fmax(v, -c), c) for every v (NaN gives -c, signed zeros kept).
inline double clampVbar(double v, double c) {
    const double t = v >= -c ? v : -c;
    return t <= c ? t : c;
}

/// What K_i2 (7) and K_i3 (8) decide for v and a heading with cosine c and
/// sine s, when it can be decided without atan2 (clear = true).
struct Decision {
    bool clear;  ///< false: within ~1e-9 rad of a sector boundary, v = 0 or NaN
    bool neg;    ///< the sign of u_i1 is -1 (rows 4..7 of (8))
    bool turn;   ///< u_i2 = pi/4 (rows 2, 3, 5, 6)
    bool u3;     ///< u_i3 = 1 (rows 1, 3, 4, 6)
};

// (a, b) = R(-theta) v has the angle alpha = atan2(v) - theta. The sector
// boundaries of (8) lie on the four lines at beta = pi/8, 3pi/8, 5pi/8,
// 7pi/8; d_k = b cos(beta_k) - a sin(beta_k) = |v| sin(alpha - beta_k)
// tells the side of each. The computed d_k and the reference angle are
// both within ~1e-14 |v| of exact, so when every |d_k| > 1e-9 (|vx|+|vy|)
// (i.e. alpha is more than ~1e-9 rad from every boundary) both agree;
// otherwise (also for v = 0 and NaN) the reference expression decides.
// With b_k = (d_k > 0), the octants counter-clockwise from [-pi/8, pi/8) give
// the patterns b4 b3 b2 b1 = 0000, 0001, 0011, 0111, 1111, 1110, 1100, 1000
// for the rows 0, 2, 4, 6, 7, 5, 1, 3; so sign -1 <=> b2, u2 = pi/4 <=> an odd
// number of b_k, u3 = 1 <=> b2 xor b4, and a pattern is one of these eight
// exactly when b1 b2 b3 b4 (not b1) changes value once. No branch, no table:
// the loops that use it vectorise.
inline Decision decide(double vx, double vy, double c, double s) {
    const double a = vx * c + vy * s, b = vy * c - vx * s;
    const double d1 = b * kC8 - a * kS8, d2 = b * kS8 - a * kC8;
    const double d3 = -b * kS8 - a * kC8, d4 = -b * kC8 - a * kS8;
    const double tol = 1e-9 * (std::fabs(vx) + std::fabs(vy));
    const bool far = (std::fabs(d1) > tol) & (std::fabs(d2) > tol) & (std::fabs(d3) > tol) & (std::fabs(d4) > tol);
    const bool b1 = d1 > 0.0, b2 = d2 > 0.0, b3 = d3 > 0.0, b4 = d4 > 0.0;
    const int changes = (b1 != b2) + (b2 != b3) + (b3 != b4) + (b4 == b1);
    return {far && changes == 1, b2, static_cast<bool>(b1 ^ b2 ^ b3 ^ b4), b2 != b4};
}

/// q(+-||v||_2) / s of (8) as floor(z), z = +-sqrt(w2) / s + 1/2, without
/// libm or conversions: ok = false when z is within 1e-9 of an integer, |z| >= 1e6 or NaN
/// (there the reference expression decides). Elsewhere this floor(z) equals
/// floor(+-hypot(v) / s + 1/2) of the reference: the two z differ by a few
/// ulps (< 1e-9 for |z| < 1e6).
inline double stepsOfQ(double w2, bool neg, double invStep, bool& ok) {
    // Conditions only select constants: a floating-point operation under a
    // condition (it "may trap") would keep the loop from being vectorised.
    const double z = (neg ? -1.0 : 1.0) * (std::sqrt(w2) * invStep) + 0.5;
    constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: z + kRound has no fraction bits
    const double t = (z + kRound) - kRound;        // an integer next to z for |z| < 2^51 (+0 near 0)
    const double fz = t - (t > z ? 1.0 : 0.0);  // floor(z) there; garbage (caught by ok) elsewhere
    const double fr = z - fz;
    ok = (fr > 1e-9) & (fr < 1.0 - 1e-9) & (std::fabs(z) < 1e6);
    return fz;
}

/// mask ? a : b for mask all ones or all zeros, bit by bit.
inline double pick(std::uint64_t mask, double a, double b) {
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & mask) | (std::bit_cast<std::uint64_t>(b) & ~mask));
}

/// Rows of (8) by (neg, turn, u3).
constexpr int kRowOf[8] = {0, 1, 2, 3, 7, 4, 5, 6};

/// Per-robot arrays of the quantized pass (all of size n).
struct QuantArrays {
    const double *ex, *ey, *ux, *uy;          // xi_i1(t), u-tilde_i(t)
    const double* cur;                        // 4 per robot: cos, sin of theta_i and of theta_i + pi/4
    double *vx, *vy, *u1, *u2, *gx, *gy;      // outputs
    std::int64_t* code;                       // in: kSlow or 0; out: + bit 0: sat, bit 1: u_i3
    std::int64_t* slot;                       // in: slot of theta_i(t); out: of theta_i(t+1)
};

constexpr std::int64_t kSlow = 4;  // the reference expressions must decide this robot

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define FD_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#define FD_IVDEP _Pragma("GCC ivdep")
#define FD_SCALAR __attribute__((optimize("no-tree-vectorize")))
#else
#define FD_VECTOR_CLONES
#define FD_IVDEP
#define FD_SCALAR
#endif

/// Copies the cos/sin of theta_i (4 doubles) from robot i's trig block to
/// cur[4i..4i+3], from slot slots[i] (the slot of theta_i(t-1), plus one
/// after a turn). Sets code[i] = kSlow when that slot does not hold theta_i
/// (loadTrig() will find or fill it). Scalar and branch-free (as a vector
/// loop it would need gathers).
FD_SCALAR void fetchTrig(int n, const double* __restrict theta,
                                                      const double* __restrict trig, std::int64_t* __restrict slots,
                                                      double* __restrict cur, std::int64_t* __restrict code) {
    constexpr int kAhead = 16;  // the blocks are not in cache at large n: ask for them early
    for (int i = 0; i < n; ++i) {
        if (i + kAhead < n) {
            const double* ahead = trig + static_cast<std::ptrdiff_t>(i + kAhead) * kBlock;
            __builtin_prefetch(ahead + kSlotSize * slots[i + kAhead]);
        }
        const double th = theta[i];
        const double* blk = trig + static_cast<std::ptrdiff_t>(i) * kBlock;
        const std::int64_t k = slots[i];
        std::memcpy(cur + 4 * static_cast<std::ptrdiff_t>(i), blk + kSlotSize * k + 1, 4 * sizeof(double));
        code[i] = blk[kSlotSize * k] == th ? 0 : kSlow;
    }
}


/// K_i1 (6), K_i2 (7), K_i3 (8) and g(theta_i, u_i) of (1) for every robot,
/// branch-free so that it vectorises (an AVX2 copy is picked at run time where
/// the CPU has it; no FMA, so the arithmetic is the reference's, operation by
/// operation). Robots it cannot decide exactly get slow[i] = 1.
FD_VECTOR_CLONES std::int64_t quantizedPass(int n, double vbar, double step, double invStep, const QuantArrays& q) {
    // Local restrict copies: the compiler may keep the pointers in registers
    // and needs no run-time overlap checks (the arrays are distinct vectors).
    const double *__restrict ex = q.ex, *__restrict ey = q.ey, *__restrict ux = q.ux, *__restrict uy = q.uy;
    const double* __restrict cur = q.cur;
    double *__restrict vxs = q.vx, *__restrict vys = q.vy, *__restrict u1s = q.u1, *__restrict u2s = q.u2;
    double *__restrict gxs = q.gx, *__restrict gys = q.gy;
    std::int64_t *__restrict code = q.code, *__restrict slots = q.slot;
    std::int64_t anySlow = 0;
    // Every array is of doubles or 64-bit integers, so that a vector holds the
    // same number of robots for all of them.
    FD_IVDEP
    for (int i = 0; i < n; ++i) {
        // K_i1 (6): v_i = sat_vbar(-xi_i1 + u-tilde_i)
        const double rx = -ex[i] + ux[i], ry = -ey[i] + uy[i];
        const double vx = clampVbar(rx, vbar), vy = clampVbar(ry, vbar);
        vxs[i] = vx;
        vys[i] = vy;
        const double c = cur[4 * i], s = cur[4 * i + 1], cq = cur[4 * i + 2], sq = cur[4 * i + 3];
        const Decision d = decide(vx, vy, c, s);  // (7), (8)
        bool qok;
        const double u1 = step * stepsOfQ(vx * vx + vy * vy, d.neg, invStep, qok);
        const std::int64_t slow = !(d.clear & qok) ? kSlow : code[i];
        anySlow |= slow;
        code[i] = static_cast<std::int64_t>((vx != rx) | (vy != ry)) | static_cast<std::int64_t>(d.u3) << 1 | slow;
        u1s[i] = u1;
        u2s[i] = d.turn ? kPi / 4.0 : 0.0;
        // wrap(theta + pi/4) is in the next slot (slow robots: set by the reference path)
        slots[i] = (slots[i] + static_cast<std::int64_t>(d.turn & !slow)) & 7;
        // g(theta, u) of (1), the same expression as displacement().
        // cos/sin of theta + u2 picked by bits: a select of loaded values would
        // be turned into masked loads, which keep the loop from vectorising.
        const std::uint64_t m = 0 - static_cast<std::uint64_t>(d.turn);
        const double cp = pick(m, cq, c), sp = pick(m, sq, s);
        const double a = d.u3 ? 0.0 : 1.0, bb = d.u3 ? 1.0 : 0.0;
        gxs[i] = u1 * (a * cp + bb * sp);
        gys[i] = u1 * (a * sp - bb * cp);
    }
    return anySlow;
}

struct AdvanceArrays {
    double *x, *y, *theta, *ex, *ey, *yx, *yy;       // the state, updated in place
    const double *gx, *gy, *u2, *vx, *vy;            // the inputs of the step
};

/// x(t+1) = x + g, wrap(theta + u2) of (1) for theta + u2 < 3 pi (the others
/// are left for wrapAngle); xi_i1(t+1) = g - v (6); xi_i0(t+1) = g (9).
/// Returns bit 0: some theta is left outside (-pi, pi]; bit 1: some
/// position or xi_i1 is not finite. (Reductions as wide as a double lane.)
FD_VECTOR_CLONES std::int64_t advancePass(int n, const AdvanceArrays& a) {
    double *__restrict x = a.x, *__restrict y = a.y, *__restrict th = a.theta;
    double *__restrict ex = a.ex, *__restrict ey = a.ey, *__restrict yx = a.yx, *__restrict yy = a.yy;
    const double *__restrict gxs = a.gx, *__restrict gys = a.gy, *__restrict u2 = a.u2;
    const double *__restrict vx = a.vx, *__restrict vy = a.vy;
    std::int64_t outside = 0, bad = 0;
    FD_IVDEP
    for (int i = 0; i < n; ++i) {
        const double gx = gxs[i], gy = gys[i];
        const double xi = x[i] + gx, yi = y[i] + gy, t = th[i] + u2[i];
        x[i] = xi;
        y[i] = yi;
        // wrap(t) for t in (pi, 3 pi): wrapAngle's fmod(t + pi, 2 pi) is then
        // exactly (t + pi) - 2 pi (Sterbenz), so these are its operations.
        const double w = (t + kPi) - 2.0 * kPi, wr = (w <= 0.0 ? w + 2.0 * kPi : w) - kPi;
        const bool in = (t > -kPi) & (t <= kPi), once = (t > kPi) & (t + kPi < 4.0 * kPi);
        th[i] = once ? wr : t;
        outside |= static_cast<std::int64_t>(!(in | once));
        const double e = gx - vx[i], f = gy - vy[i];
        ex[i] = e;  // xi_i1(t+1) = g - v (6)
        ey[i] = f;
        yx[i] = gx; // xi_i0(t+1) = g (9)
        yy[i] = gy;
        bad |= static_cast<std::int64_t>(!((std::fabs(xi) <= DBL_MAX) & (std::fabs(yi) <= DBL_MAX) &
                                           (std::fabs(e) <= DBL_MAX) & (std::fabs(f) <= DBL_MAX)));
    }
    return outside | (bad << 1);
}

struct EdgeArrays {
    const int *offset, *nbr;                // CSR of N_i (nbr padded by 2 entries)
    const double *rx, *ry;                  // r_ij per CSR entry (padded)
    const double *x, *y, *yx, *yy;          // x_j(t), xi_j0(t)
    const double* degree;
    double *ux, *uy;                        // out: the sums over the first two in-neighbours
};

/// The sums of (9), sum_j (y_j - kappa (x_i - x_j - r_ij)), or of (5),
/// -k sum_j (x_i - x_j - r_ij), over the first two in-neighbours of every
/// follower, accumulated from 0.0 in CSR order like the reference. A missing
/// neighbour adds (subtracts) +0.0, which changes no sum (0.0 + t and 0.0 - t
/// are never -0), so there is no branch, and no scatter (one robot per iteration).
template <bool Proposed, bool Divide>
[[gnu::always_inline]] inline void firstTwoEdgesOf(int n, double gain, const EdgeArrays& a) {
    const int *__restrict offset = a.offset, *__restrict nbr = a.nbr;
    const double *__restrict rx = a.rx, *__restrict ry = a.ry, *__restrict x = a.x, *__restrict y = a.y;
    const double *__restrict yx = a.yx, *__restrict yy = a.yy;
    double *__restrict ux = a.ux, *__restrict uy = a.uy;
    const double* __restrict degree = a.degree;
    FD_IVDEP
    for (int i = 1; i < n; ++i) {
        const int o = offset[i], deg = offset[i + 1] - o;
        const double q = Divide ? degree[i] : 1.0;  // x / 1.0 == x
        const int ja = nbr[o], jb = nbr[o + 1];
        const std::uint64_t ma = 0 - static_cast<std::uint64_t>(deg >= 1), mb = 0 - static_cast<std::uint64_t>(deg >= 2);
        const double dxa = x[i] - x[ja] - rx[o], dya = y[i] - y[ja] - ry[o];
        const double dxb = x[i] - x[jb] - rx[o + 1], dyb = y[i] - y[jb] - ry[o + 1];
        if constexpr (Proposed) {  // (9): + (y_j - kappa d)
            const double txa = yx[ja] - gain * dxa, tya = yy[ja] - gain * dya;
            const double txb = yx[jb] - gain * dxb, tyb = yy[jb] - gain * dyb;
            ux[i] = ((0.0 + pick(ma, txa, 0.0)) + pick(mb, txb, 0.0)) / q;  // (9): / |N_i| (1 when empty)
            uy[i] = ((0.0 + pick(ma, tya, 0.0)) + pick(mb, tyb, 0.0)) / q;
        } else {  // (5): - k d
            ux[i] = (0.0 - pick(ma, gain * dxa, 0.0)) - pick(mb, gain * dxb, 0.0);
            uy[i] = (0.0 - pick(ma, gain * dya, 0.0)) - pick(mb, gain * dyb, 0.0);
        }
    }
}

/// divide: also / |N_i| of (9) (when no follower has more than two in-neighbours).
FD_VECTOR_CLONES void firstTwoEdges(int n, bool proposed, double gain, bool divide, const EdgeArrays& a) {
    if (proposed && divide) firstTwoEdgesOf<true, true>(n, gain, a);
    else if (proposed) firstTwoEdgesOf<true, false>(n, gain, a);
    else firstTwoEdgesOf<false, false>(n, gain, a);
}

} // namespace

int sectorFast(double vx, double vy, double theta, double c, double s) {
    const Decision d = decide(vx, vy, c, s);
    if (!d.clear) return referenceSector(vx, vy, theta);
    return kRowOf[d.neg * 4 + d.turn * 2 + d.u3];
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
    invStep_ = 1.0 / step_;
    avoid_ = sc.avoidance.enabled;
    kappaPhi_ = sc.avoidance.kappaPhi;
    radius_ = sc.avoidance.radius;
    offset_ = topo.offset;
    nbr_ = topo.neighbours;
    nbr_.resize(nbr_.size() + 2, 0);  // firstTwoEdges() reads two entries per robot
    rx_.assign(nbr_.size(), 0.0);
    ry_.assign(nbr_.size(), 0.0);
    degree_.resize(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i) {
        degree_[i] = static_cast<double>(std::max(1, topo.degree(i)));
        if (i > 0 && topo.degree(i) > 2) heavy_.push_back(i);
        const Vec2 pi = sc.formation[static_cast<std::size_t>(i)];
        for (int e = offset_[i]; e < offset_[i + 1]; ++e) {
            const Vec2 pj = sc.formation[static_cast<std::size_t>(nbr_[e])];
            rx_[e] = pi.x - pj.x;  // r_ij, the same rounding as the reference
            ry_[e] = pi.y - pj.y;
        }
    }
    // NaN never equals a theta, so every slot (and the current trig) is filled on first use.
    const auto m = static_cast<std::size_t>(n_);
    trig_.assign(m * kBlock + 8, 0.0);  // + 8: room to start the blocks on a 64-byte boundary
    const auto addr = reinterpret_cast<std::uintptr_t>(trig_.data());
    trigStart_ = static_cast<std::size_t>(((64 - addr % 64) % 64) / sizeof(double));
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t k = 0; k < 8; ++k) trig_[trigStart_ + i * kBlock + k * kSlotSize] = std::nan("");
    slot_.assign(m, 0);
    code_.assign(m, 0);
    cur_.assign(4 * m, 0.0);
    close_.reserve(64);
}

void FastStepper::loadTrig(int i, double theta) {
    double* robot = &trig_[trigStart_ + static_cast<std::size_t>(i) * kBlock];
    const auto k = static_cast<int>(slot_[i]);  // where theta was expected
    int j = k;
    for (int m = 0; m < 8 && !(robot[j * kSlotSize] == theta); ++m) j = (j + 1) & 7;
    if (!(robot[j * kSlotSize] == theta)) {
        // A new value: exactly the angles displacement() of (1) evaluates,
        // theta + u2 with u2 in {0, pi/4}.
        j = k;
        double* t = robot + j * kSlotSize;
        t[0] = theta;
        t[1] = std::cos(theta + 0.0);
        t[2] = std::sin(theta + 0.0);
        t[3] = std::cos(theta + kPi / 4.0);
        t[4] = std::sin(theta + kPi / 4.0);
    }
    slot_[i] = j;
}

void FastStepper::desiredVelocity(const LoopState& s, Vec2 d1, StepInputs& out) {
    const EdgeArrays e{offset_.data(), nbr_.data(), rx_.data(), ry_.data(), s.x.data(),   s.y.data(),
                       s.yx.data(),    s.yy.data(), degree_.data(), out.ux.data(), out.uy.data()};
    const bool proposed = law_ == Law::Proposed;
    const bool divideNow = proposed && heavy_.empty();
    firstTwoEdges(n_, proposed, proposed ? kappa_ : k_, divideNow, e);
    // The third and later in-neighbours, in CSR order (the reference's order).
    for (const int i : heavy_) {
        double ax = out.ux[i], ay = out.uy[i];
        for (int k = offset_[i] + 2; k < offset_[i + 1]; ++k) {
            const int j = nbr_[k];
            const double dx = s.x[i] - s.x[j] - rx_[k], dy = s.y[i] - s.y[j] - ry_[k];
            if (proposed) {
                ax += s.yx[j] - kappa_ * dx;
                ay += s.yy[j] - kappa_ * dy;
            } else {
                ax -= k_ * dx;
                ay -= k_ * dy;
            }
        }
        out.ux[i] = ax;
        out.uy[i] = ay;
    }
    if (proposed && !divideNow)
        for (int i = 1; i < n_; ++i) {  // degree_ is 1 for |N_i| = 0: 0 / 1 = 0 like the reference
            out.ux[i] /= degree_[i];
            out.uy[i] /= degree_[i];
        }
    out.ux[0] = d1.x;  // leader: u-tilde_1 = d_1(t), in-edges ignored (9)
    out.uy[0] = d1.y;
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
    if (!quantized) {  // the unquantized twin: g = v
        for (int i = 0; i < n_; ++i) {
            // K_i1 (6): v_i = sat_vbar(-xi_i1 + u-tilde_i)
            const double rx = -s.ex[i] + out.ux[i], ry = -s.ey[i] + out.uy[i];
            const double vx = clampVbar(rx, vbar_), vy = clampVbar(ry, vbar_);
            out.vx[i] = vx;
            out.vy[i] = vy;
            out.sat[i] = static_cast<std::uint8_t>((vx != rx) | (vy != ry));
            out.u1[i] = std::hypot(vx, vy);
            out.u2[i] = 0.0;
            out.u3[i] = 0;
            out.gx[i] = vx;
            out.gy[i] = vy;
        }
        return;
    }
    const double* th = s.theta.data();
    fetchTrig(n_, th, trig_.data() + trigStart_, slot_.data(), cur_.data(), code_.data());
    const QuantArrays q{s.ex.data(),   s.ey.data(),   out.ux.data(), out.uy.data(), cur_.data(),   out.vx.data(),
                        out.vy.data(), out.u1.data(), out.u2.data(), out.gx.data(), out.gy.data(), code_.data(),
                        slot_.data()};
    const bool anySlow = quantizedPass(n_, vbar_, step_, invStep_, q) != 0;
    const std::int64_t* code = code_.data();
    std::uint8_t* sat = out.sat.data();
    std::int8_t* u3 = out.u3.data();
    for (int i = 0; i < n_; ++i) {
        sat[i] = static_cast<std::uint8_t>(code[i] & 1);
        u3[i] = static_cast<std::int8_t>((code[i] >> 1) & 1);
    }
    if (!anySlow) return;
    for (int i = 0; i < n_; ++i) {
        if (!(code[i] & kSlow)) [[likely]] continue;
        // Near a boundary of (8) or a step of q (or v = 0, NaN), or theta_i not
        // in the slots looked at: the reference expressions, and the slot for next time.
        loadTrig(i, th[i]);
        const Vec2 v{out.vx[i], out.vy[i]};
        const Input u = subcontrollerK3(subcontrollerK2(v, th[i]), step_);
        const Vec2 g = displacement(th[i], u);
        out.u1[i] = u.u1;
        out.u2[i] = u.u2;
        out.u3[i] = static_cast<std::int8_t>(u.u3);
        out.gx[i] = g.x;
        out.gy[i] = g.y;
        slot_[i] = (slot_[i] + (u.u2 != 0.0)) & 7;
    }
}

bool FastStepper::advance(LoopState& s, const StepInputs& in) {
    const int n = s.size();
    const AdvanceArrays a{s.x.data(), s.y.data(), s.theta.data(), s.ex.data(), s.ey.data(), s.yx.data(),
                          s.yy.data(), in.gx.data(), in.gy.data(), in.u2.data(), in.vx.data(), in.vy.data()};
    const std::int64_t flags = advancePass(n, a);
    if (flags & 1) {  // wrap(theta + u2) of (1); wrapAngle returns in-range angles unchanged
        double* th = s.theta.data();
        for (int i = 0; i < n; ++i)
            if (!(th[i] > -kPi && th[i] <= kPi)) th[i] = wrapAngle(th[i]);
    }
    return !(flags & 2);
}

} // namespace formation
