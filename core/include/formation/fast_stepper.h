#pragma once
// The fast path of the closed loop (1), (5)-(11): same contract and the same
// results as FormationController (the straightforward reference), tuned for
// large n:
//  - in-neighbour offsets r_ij precomputed per edge (CSR, structure of arrays);
//  - theta_i only changes by u_i2 = pi/4 (eq. (8)), so it cycles through (about)
//    8 values: cos/sin of theta_i and theta_i + pi/4 are kept per robot in 8
//    slots keyed by the exact value of theta_i (bit-identical to computing
//    them); the slot expected at a step is the last one plus the last u_i2;
//  - the row of (8) found by the signs of four dot products instead of atan2,
//    q(+-||v||_2) by a floor without libm, in branch-free loops over the
//    robots that vectorise (step_kernels); within 1e-9 of a boundary of (8) or
//    of a step of q the reference expressions decide (so the inputs are always
//    those sectorOfK3(wrap(atan2(v) - theta)) and q(.) give);
//  - the neighbours N'_i(x) of (11) from a uniform grid (O(n) per step),
//    summed in increasing j like the reference;
//  - no allocation inside a step once the buffers have their size.

#include "formation/controller.h"
#include "formation/neighbour_grid.h"

#include <vector>

namespace formation {

class FastStepper {
public:
    /// Validates like FormationController (throws InputError); also throws
    /// InputError for a scenario supports() refuses.
    explicit FastStepper(const Scenario& scenario);

    /// Whether the kernels cover the scenario: its law has one
    /// (ControlLaw::fastKernel) and the rotation step is the paper's pi/4
    /// (m = 4; the trig slots and the sign rows of (8) assume it).
    /// simulate() uses FormationController otherwise.
    static bool supports(const Scenario& scenario);

    int robotCount() const { return n_; }

    /// The same as FormationController::computeInputs (also resizes `out`).
    /// Not const: it updates per-robot caches and the grid. With quantized =
    /// false and twinNorms = false, u1 = ||v||_2 is not computed (NaN).
    void computeInputs(const LoopState& s, Vec2 d1, bool quantized, StepInputs& out, bool twinNorms = true);

    /// x(t+1), theta(t+1) by (1); xi_i1(t+1) = g - v (6); xi_i0(t+1) = g (9).
    /// Returns false when some updated position or xi_i1 is not finite.
    static bool advance(LoopState& s, const StepInputs& in);

private:
    void desiredVelocity(const LoopState& s, Vec2 d1, StepInputs& out);
    void addAvoidance(const LoopState& s, StepInputs& out);
    /// Makes slot slot_[i] of robot i hold theta and its cos/sin.
    void loadTrig(int i, double theta);

    int n_ = 0;
    FastKernel kernel_;  ///< the law's u-tilde_i: (9) or (5)
    double vbar_ = 0.0, step_ = 0.0, invStep_ = 0.0;
    bool avoid_ = false;
    double kappaPhi_ = 0.0, radius_ = 0.0;
    std::vector<int> offset_, nbr_;  ///< CSR of N_i (nbr_ padded by two zeros)
    std::vector<double> rx_, ry_;  ///< r_ij = p_i - p_j per CSR entry (padded)
    std::vector<int> heavy_;  ///< followers with more than two in-neighbours
    std::vector<double> degree_;  ///< max(1, |N_i|) as double
    /// 8 slots per robot for the values theta_i takes, 8 doubles each: theta
    /// (NaN: empty), cos, sin of theta + 0 and of theta + pi/4 (the u2 of (8));
    /// robot i's block starts at trigStart_ + 64 i (64-byte aligned).
    std::vector<double> trig_;
    std::size_t trigStart_ = 0;
    std::vector<std::int64_t> slot_;  ///< the slot where theta_i is expected at the next step
    std::vector<std::int64_t> code_;  ///< scratch: sat, u_i3 and "slow" bits per robot
    std::vector<double> cur_;  ///< scratch: the trig values of theta_i, 4 per robot
    NeighbourGrid grid_;
    std::vector<int> close_;  ///< scratch: N'_i(x) of one robot
};

/// Row of eq. (8) for v and heading theta, given cos/sin of theta: equal to
/// sectorOfK3(wrapAngle(atan2(v.y, v.x) - theta)) for every input (exposed for tests).
int sectorFast(double vx, double vy, double theta, double cosTheta, double sinTheta);

}  // namespace formation
