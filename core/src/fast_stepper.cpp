#include "formation/fast_stepper.h"

#include "formation/error.h"
#include "step_kernels.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace formation {

namespace {

[[gnu::noinline]] int referenceSector(double vx, double vy, double theta) {
    return sectorOfK3(subcontrollerK2({vx, vy}, theta).w2);
}

}  // namespace

using namespace kernels;

int sectorFast(double vx, double vy, double theta, double c, double s) {
    const int row = kernels::sectorRow(vx, vy, c, s);
    return row >= 0 ? row : referenceSector(vx, vy, theta);
}

bool FastStepper::supports(const Scenario& sc) {
    return sc.controller.rotationDivisions == kPaperRotationDivisions &&
           lawOf(sc.controller).fastKernel(sc.controller).has_value();
}

FastStepper::FastStepper(const Scenario& sc) {
    const FormationController reference(sc);  // validation and the CSR of N_i
    if (sc.controller.rotationDivisions != kPaperRotationDivisions)
        throw InputError("controller.rotation_divisions",
                         "the fast stepper needs m = 4, got " + std::to_string(sc.controller.rotationDivisions) +
                             " (simulate() uses the reference controller for other m)");
    const Topology& topo = reference.topology();
    const std::optional<FastKernel> kernel = lawOf(sc.controller).fastKernel(sc.controller);
    if (!kernel)
        throw InputError("controller.law", std::string("the fast stepper has no kernel for law ") +
                                               lawOf(sc.controller).key() +
                                               " (simulate() uses the reference controller)");
    n_ = topo.n;
    kernel_ = *kernel;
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
    // The expected slot (slot_[i]) did not hold theta: a new value (the first
    // steps, or one ulp off after a wrap) or a state this stepper has not
    // stepped. Fill that slot; searching the other seven would read seven more
    // cache lines and rarely find it. Exactly the angles displacement() of (1)
    // evaluates: theta + u2 with u2 in {0, pi/4}.
    double* t =
        &trig_[trigStart_ + static_cast<std::size_t>(i) * kBlock + static_cast<std::size_t>(slot_[i]) * kSlotSize];
    if (t[0] == theta) return;
    t[0] = theta;
    t[1] = std::cos(theta + 0.0);
    t[2] = std::sin(theta + 0.0);
    t[3] = std::cos(theta + kPi / 4.0);
    t[4] = std::sin(theta + kPi / 4.0);
}

void FastStepper::desiredVelocity(const LoopState& s, Vec2 d1, StepInputs& out) {
    const EdgeArrays e{offset_.data(), nbr_.data(), rx_.data(),     ry_.data(),    s.x.data(),   s.y.data(),
                       s.yx.data(),    s.yy.data(), degree_.data(), out.ux.data(), out.uy.data()};
    const bool proposed = kernel_.form == FastKernel::Form::NeighbourMean;  // (9); else (5)
    const double gain = kernel_.gain;
    const bool divideNow = proposed && heavy_.empty();
    firstTwoEdges(n_, proposed, gain, divideNow, e);
    // The third and later in-neighbours, in CSR order (the reference's order).
    for (const int i : heavy_) {
        double ax = out.ux[i], ay = out.uy[i];
        for (int k = offset_[i] + 2; k < offset_[i + 1]; ++k) {
            const int j = nbr_[k];
            const double dx = s.x[i] - s.x[j] - rx_[k], dy = s.y[i] - s.y[j] - ry_[k];
            if (proposed) {
                ax += s.yx[j] - gain * dx;
                ay += s.yy[j] - gain * dy;
            } else {
                ax -= gain * dx;
                ay -= gain * dy;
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
    const double reach = radius_ * (1.0 + 1e-9);  // cell rounding margin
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

void FastStepper::computeInputs(const LoopState& s, Vec2 d1, bool quantized, StepInputs& out, bool twinNorms) {
    out.resize(n_);
    desiredVelocity(s, d1, out);
    if (avoid_) addAvoidance(s, out);
    if (!quantized) {  // the unquantized twin: g = v
        const TwinArrays a{s.ex.data(),   s.ey.data(),   out.ux.data(), out.uy.data(), out.vx.data(),
                           out.vy.data(), out.u2.data(), out.gx.data(), out.gy.data(), code_.data()};
        twinPass(n_, vbar_, a);
        const std::int64_t* code = code_.data();
        std::uint8_t* sat = out.sat.data();
        std::int8_t* u3 = out.u3.data();
        for (int i = 0; i < n_; ++i) {
            sat[i] = static_cast<std::uint8_t>(code[i]);
            u3[i] = 0;
        }
        double* u1 = out.u1.data();
        if (twinNorms)
            for (int i = 0; i < n_; ++i) u1[i] = std::hypot(out.vx[i], out.vy[i]);
        else
            std::fill(u1, u1 + n_, std::numeric_limits<double>::quiet_NaN());
        return;
    }
    const double* th = s.theta.data();
    fetchTrig(n_, th, trig_.data() + trigStart_, slot_.data(), cur_.data(), code_.data());
    const QuantArrays q{s.ex.data(),   s.ey.data(),   out.ux.data(), out.uy.data(), cur_.data(),
                        out.vx.data(), out.vy.data(), out.u1.data(), out.u2.data(), out.gx.data(),
                        out.gy.data(), code_.data(),  slot_.data()};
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
        if (!(code[i] & kSlow)) [[likely]]
            continue;
        // theta_i was not in the expected slot: find or fill its slot, then the
        // same pass for this robot alone.
        loadTrig(i, th[i]);
        std::memcpy(&cur_[4 * static_cast<std::size_t>(i)],
                    &trig_[trigStart_ + static_cast<std::size_t>(i) * kBlock +
                           static_cast<std::size_t>(slot_[i]) * kSlotSize + 1],
                    4 * sizeof(double));
        code_[i] = 0;
        const std::size_t k = static_cast<std::size_t>(i);
        const QuantArrays one{&s.ex[k],   &s.ey[k],   &out.ux[k], &out.uy[k], &cur_[4 * k], &out.vx[k], &out.vy[k],
                              &out.u1[k], &out.u2[k], &out.gx[k], &out.gy[k], &code_[k],    &slot_[k]};
        const bool stillSlow = quantizedPass(1, vbar_, step_, invStep_, one) != 0;
        sat[i] = static_cast<std::uint8_t>(code[i] & 1);
        u3[i] = static_cast<std::int8_t>((code[i] >> 1) & 1);
        if (!stillSlow) continue;
        // Near a boundary of (8) or a step of q (or v = 0, NaN): the reference
        // expressions (the slot then moves with their u_i2).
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
    const AdvanceArrays a{s.x.data(),  s.y.data(),   s.theta.data(), s.ex.data(),  s.ey.data(),  s.yx.data(),
                          s.yy.data(), in.gx.data(), in.gy.data(),   in.u2.data(), in.vx.data(), in.vy.data()};
    const std::int64_t flags = advancePass(n, a);
    if (flags & 1) {  // wrap(theta + u2) of (1); wrapAngle returns in-range angles unchanged
        double* th = s.theta.data();
        for (int i = 0; i < n; ++i)
            if (!(th[i] > -kPi && th[i] <= kPi)) th[i] = wrapAngle(th[i]);
    }
    return !(flags & 2);
}

}  // namespace formation
