#pragma once
// The loops of FastStepper's step (internal to formation_core): each is one
// pass over the robots without branches or calls, so that the compiler
// vectorises it (an AVX2 copy is chosen at run time where the CPU has one).
// No FMA and no reassociation: every value is computed by the reference's
// operations in the reference's order (see the equality tests).

#include <cstdint>

namespace formation::kernels {

/// The trig cache of a robot: 8 slots of 8 doubles, one cache line each when
/// aligned: theta (NaN: empty), cos, sin of theta + 0 and of theta + pi/4
/// (the angles displacement() of (1) evaluates), 3 unused (one line is read
/// per robot and step).
constexpr std::int64_t kBlock = 64, kSlotSize = 8;

constexpr std::int64_t kSlow = 4;  // the reference expressions must decide this robot

/// sat_c(v) of (6) without the libm calls: the same value as
/// fmin(fmax(v, -c), c) for every v (NaN gives -c, signed zeros kept).
inline double clampVbar(double v, double c) {
    const double t = v >= -c ? v : -c;
    return t <= c ? t : c;
}

/// Per-robot arrays of the quantized pass (all of size n).
struct QuantArrays {
    const double *ex, *ey, *ux, *uy;  // xi_i1(t), u-tilde_i(t)
    const double* cur;  // 4 per robot: cos, sin of theta_i and of theta_i + pi/4
    double *vx, *vy, *u1, *u2, *gx, *gy;  // outputs
    std::int64_t* code;  // in: kSlow or 0; out: + bit 0: sat, bit 1: u_i3
    std::int64_t* slot;  // in: slot of theta_i(t); out: of theta_i(t+1)
};

/// Copies the cos/sin of theta_i (4 doubles) from robot i's trig block to
/// cur[4i..4i+3], from slot slots[i]; code[i] = kSlow when that slot does not
/// hold theta_i, else 0.
void fetchTrig(int n, const double* theta, const double* trig, const std::int64_t* slots, double* cur,
               std::int64_t* code);

/// K_i1 (6), K_i2 (7), K_i3 (8) and g of (1) for every robot; returns
/// nonzero when some robot needs the reference expressions (code & kSlow).
std::int64_t quantizedPass(int n, double vbar, double step, double invStep, const QuantArrays& q);

/// Per-robot arrays of the unquantized twin's inputs (all of size n).
struct TwinArrays {
    const double *ex, *ey, *ux, *uy;  // xi_i1(t), u-tilde_i(t)
    double *vx, *vy, *u2, *gx, *gy;  // outputs: v, u2 = 0, g = v
    std::int64_t* sat;  // out: 1 when sat_vbar clipped v
};

/// K_i1 (6) of the twin, v_i = sat_vbar(-xi_i1 + u-tilde_i), and g = v
/// (Sect. 4), for every robot (u1 = ||v||_2 is left to the caller).
void twinPass(int n, double vbar, const TwinArrays& a);

struct AdvanceArrays {
    double *x, *y, *theta, *ex, *ey, *yx, *yy;  // the state, updated in place
    const double *gx, *gy, *u2, *vx, *vy;  // the inputs of the step
};

/// x(t+1), theta(t+1) (wrapped below 3 pi), xi_i1(t+1), xi_i0(t+1); bit 0 of
/// the result: some theta still outside (-pi, pi]; bit 1: something not finite.
std::int64_t advancePass(int n, const AdvanceArrays& a);

struct EdgeArrays {
    const int *offset, *nbr;  // CSR of N_i (nbr padded by 2 entries)
    const double *rx, *ry;  // r_ij per CSR entry (padded)
    const double *x, *y, *yx, *yy;  // x_j(t), xi_j0(t)
    const double* degree;
    double *ux, *uy;  // out: the sums over the first two in-neighbours
};

/// The sums of (9) or (5) over the first two in-neighbours of each follower
/// (divided by |N_i| when `divide`).
void firstTwoEdges(int n, bool proposed, double gain, bool divide, const EdgeArrays& a);

/// The row of (8) for v and a heading with cosine c, sine s, or -1 when it is
/// within ~1e-9 rad of a boundary (or v = 0, NaN).
int sectorRow(double vx, double vy, double c, double s);

}  // namespace formation::kernels
