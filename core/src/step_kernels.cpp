#include "step_kernels.h"

#include "formation/robot_model.h"

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>

namespace formation::kernels {

namespace {

constexpr double kC8 = 0.92387953251128673848;  // cos(pi/8)
constexpr double kS8 = 0.38268343236508978178;  // sin(pi/8)

/// What K_i2 (7) and K_i3 (8) decide for v and a heading with cosine c and
/// sine s, when it can be decided without atan2 (clear = true).
/// Each 0 or 1, as wide as a double so that vector lanes need no repacking.
struct Decision {
    std::int64_t clear;  ///< 0: within ~1e-9 rad of a sector boundary, v = 0 or NaN
    std::int64_t neg;  ///< the sign of u_i1 is -1 (rows 4..7 of (8))
    std::int64_t turn;  ///< u_i2 = pi/4 (rows 2, 3, 5, 6)
    std::int64_t u3;  ///< u_i3 = 1 (rows 1, 3, 4, 6)
};

inline double smaller(double a, double b) { return a < b ? a : b; }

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
    // tol is NaN when v is; the trig values are finite.
    const double nearest = smaller(smaller(std::fabs(d1), std::fabs(d2)), smaller(std::fabs(d3), std::fabs(d4)));
    const std::int64_t far = nearest > tol;
    const std::int64_t b1 = d1 > 0.0, b2 = d2 > 0.0, b3 = d3 > 0.0, b4 = d4 > 0.0;
    const std::int64_t changes = (b1 ^ b2) + (b2 ^ b3) + (b3 ^ b4) + (b4 ^ b1 ^ 1);
    return {far & static_cast<std::int64_t>(changes == 1), b2, b1 ^ b2 ^ b3 ^ b4, b2 ^ b4};
}

/// q(+-||v||_2) / s of (8) as floor(z), z = +-sqrt(w2) / s + 1/2, without
/// libm or conversions: ok = false when z is within 1e-9 of an integer, |z| >= 1e6 or NaN
/// (there the reference expression decides). Elsewhere this floor(z) equals
/// floor(+-hypot(v) / s + 1/2) of the reference: the two z differ by a few
/// ulps (< 1e-9 for |z| < 1e6).
inline double stepsOfQ(double w2, std::int64_t neg, double invStep, std::int64_t& ok) {
    // Conditions only select constants: a floating-point operation under a
    // condition (it "may trap") would keep the loop from being vectorised.
    const double z = (neg ? -1.0 : 1.0) * (std::sqrt(w2) * invStep) + 0.5;
    constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: z + kRound has no fraction bits
    const double t = (z + kRound) - kRound;  // an integer next to z for |z| < 2^51 (+0 near 0)
    const double fz = t - (t > z ? 1.0 : 0.0);  // floor(z) there; garbage (caught by ok) elsewhere
    const double fr = z - fz;
    ok = static_cast<std::int64_t>(fr > 1e-9) & static_cast<std::int64_t>(fr < 1.0 - 1e-9) &
         static_cast<std::int64_t>(std::fabs(z) < 1e6);
    return fz;
}

/// mask ? a : b for mask all ones or all zeros, bit by bit.
inline double pick(std::uint64_t mask, double a, double b) {
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & mask) | (std::bit_cast<std::uint64_t>(b) & ~mask));
}

/// Rows of (8) by (neg, turn, u3).
constexpr int kRowOf[8] = {0, 1, 2, 3, 7, 4, 5, 6};

}  // namespace

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define FD_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#define FD_IVDEP _Pragma("GCC ivdep")
// FD_SCALAR: not vectorised (it would need gathers), but an AVX2 copy for its 32-byte moves.
#define FD_SCALAR __attribute__((target_clones("avx2", "default"), optimize("no-tree-vectorize")))
#else
#define FD_VECTOR_CLONES
#define FD_IVDEP
#define FD_SCALAR
#endif

/// Copies the cos/sin of theta_i (4 doubles) from robot i's trig block to
/// cur[4i..4i+3], from slot slots[i] (the slot of theta_i(t-1), plus one
/// after a turn). Sets code[i] = kSlow when that slot does not hold theta_i
/// (FastStepper::loadTrig() then fills it). Scalar and branch-free (as a
/// vector loop it would need gathers).
FD_SCALAR void fetchTrig(int n, const double* __restrict theta, const double* __restrict trig,
                         const std::int64_t* __restrict slots, double* __restrict cur, std::int64_t* __restrict code) {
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
/// operation). Robots it cannot decide exactly (or whose trig values were not
/// found) keep or get kSlow in code[i].
FD_VECTOR_CLONES std::int64_t quantizedPass(int n, double vbar, double step, double invStep, const QuantArrays& q) {
    // Local restrict copies: the compiler may keep the pointers in registers
    // and needs no run-time overlap checks (the arrays are distinct vectors).
    const double* __restrict ex = q.ex, * __restrict ey = q.ey, * __restrict ux = q.ux, * __restrict uy = q.uy;
    const double* __restrict cur = q.cur;
    double* __restrict vxs = q.vx, * __restrict vys = q.vy, * __restrict u1s = q.u1, * __restrict u2s = q.u2;
    double* __restrict gxs = q.gx, * __restrict gys = q.gy;
    std::int64_t* __restrict code = q.code, * __restrict slots = q.slot;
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
        std::int64_t qok;
        const double u1 = step * stepsOfQ(vx * vx + vy * vy, d.neg, invStep, qok);
        const std::int64_t slow = !(d.clear & qok) ? kSlow : code[i];
        anySlow |= slow;
        code[i] = static_cast<std::int64_t>((vx != rx) | (vy != ry)) | d.u3 << 1 | slow;
        u1s[i] = u1;
        u2s[i] = d.turn ? kPi / 4.0 : 0.0;
        // wrap(theta + pi/4) is in the next slot (slow robots: set by the reference path)
        slots[i] = (slots[i] + (slow ? 0 : d.turn)) & 7;
        // g(theta, u) of (1), the same expression as displacement().
        // cos/sin of theta + u2 picked by bits: a select of loaded values would
        // be turned into masked loads, which keep the loop from vectorising.
        const std::uint64_t m = 0 - static_cast<std::uint64_t>(d.turn);  // all ones for a turn
        const double cp = pick(m, cq, c), sp = pick(m, sq, s);
        const double a = d.u3 ? 0.0 : 1.0, bb = d.u3 ? 1.0 : 0.0;
        gxs[i] = u1 * (a * cp + bb * sp);
        gys[i] = u1 * (a * sp - bb * cp);
    }
    return anySlow;
}

FD_VECTOR_CLONES void twinPass(int n, double vbar, const TwinArrays& a) {
    const double* __restrict ex = a.ex, * __restrict ey = a.ey, * __restrict ux = a.ux, * __restrict uy = a.uy;
    double* __restrict vxs = a.vx, * __restrict vys = a.vy, * __restrict u2 = a.u2, * __restrict gx = a.gx;
    double* __restrict gy = a.gy;
    std::int64_t* __restrict sat = a.sat;
    FD_IVDEP
    for (int i = 0; i < n; ++i) {
        const double rx = -ex[i] + ux[i], ry = -ey[i] + uy[i];
        const double vx = clampVbar(rx, vbar), vy = clampVbar(ry, vbar);
        vxs[i] = vx;
        vys[i] = vy;
        gx[i] = vx;
        gy[i] = vy;
        u2[i] = 0.0;
        sat[i] = static_cast<std::int64_t>((vx != rx) | (vy != ry));
    }
}

/// x(t+1) = x + g, wrap(theta + u2) of (1) for theta + u2 < 3 pi (the others
/// are left for wrapAngle); xi_i1(t+1) = g - v (6); xi_i0(t+1) = g (9).
/// Returns bit 0: some theta is left outside (-pi, pi]; bit 1: some
/// position or xi_i1 is not finite. (Reductions as wide as a double lane.)
FD_VECTOR_CLONES std::int64_t advancePass(int n, const AdvanceArrays& a) {
    double* __restrict x = a.x, * __restrict y = a.y, * __restrict th = a.theta;
    double* __restrict ex = a.ex, * __restrict ey = a.ey, * __restrict yx = a.yx, * __restrict yy = a.yy;
    const double* __restrict gxs = a.gx, * __restrict gys = a.gy, * __restrict u2 = a.u2;
    const double* __restrict vx = a.vx, * __restrict vy = a.vy;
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
        yx[i] = gx;  // xi_i0(t+1) = g (9)
        yy[i] = gy;
        bad |= static_cast<std::int64_t>(!((std::fabs(xi) <= DBL_MAX) & (std::fabs(yi) <= DBL_MAX) &
                                           (std::fabs(e) <= DBL_MAX) & (std::fabs(f) <= DBL_MAX)));
    }
    return outside | (bad << 1);
}

/// The sums of (9), sum_j (y_j - kappa (x_i - x_j - r_ij)), or of (5),
/// -k sum_j (x_i - x_j - r_ij), over the first two in-neighbours of every
/// follower, accumulated from 0.0 in CSR order like the reference. A missing
/// neighbour adds (subtracts) +0.0, which changes no sum (0.0 + t and 0.0 - t
/// are never -0), so there is no branch, and no scatter (one robot per iteration).
template <bool Proposed, bool Divide>
[[gnu::always_inline]] inline void firstTwoEdgesOf(int n, double gain, const EdgeArrays& a) {
    const int* __restrict offset = a.offset, * __restrict nbr = a.nbr;
    const double* __restrict rx = a.rx, * __restrict ry = a.ry, * __restrict x = a.x, * __restrict y = a.y;
    const double* __restrict yx = a.yx, * __restrict yy = a.yy;
    double* __restrict ux = a.ux, * __restrict uy = a.uy;
    const double* __restrict degree = a.degree;
    FD_IVDEP
    for (int i = 1; i < n; ++i) {
        const int o = offset[i], deg = offset[i + 1] - o;
        const double q = Divide ? degree[i] : 1.0;  // x / 1.0 == x
        const int ja = nbr[o], jb = nbr[o + 1];
        const std::uint64_t ma = 0 - static_cast<std::uint64_t>(deg >= 1),
                            mb = 0 - static_cast<std::uint64_t>(deg >= 2);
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
    if (proposed && divide)
        firstTwoEdgesOf<true, true>(n, gain, a);
    else if (proposed)
        firstTwoEdgesOf<true, false>(n, gain, a);
    else
        firstTwoEdgesOf<false, false>(n, gain, a);
}

int sectorRow(double vx, double vy, double c, double s) {
    const Decision d = decide(vx, vy, c, s);
    return d.clear ? kRowOf[d.neg * 4 + d.turn * 2 + d.u3] : -1;
}

}  // namespace formation::kernels
