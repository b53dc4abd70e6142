#pragma once
// The controllers of the paper as one const object built (and validated) from
// a scenario, acting on an explicit structure-of-arrays state:
//   K'_i0 (9) or K_i0 (5), with collision avoidance (10)-(11) for followers,
//   K_i1 (6), K_i2 (7), K_i3 (8), and the robot model (1).

#include "formation/robot_model.h"
#include "formation/scenario.h"

#include <cstdint>
#include <span>
#include <vector>

namespace formation {

/// In-neighbour sets N_i (deduplicated, sorted) in compressed rows.
struct Topology {
    int n = 0;
    std::vector<int> offset;  ///< size n + 1
    std::vector<int> neighbours;  ///< N_i = neighbours[offset[i] .. offset[i+1])

    static Topology fromEdges(int n, const std::vector<Edge>& edges);
    std::span<const int> in(int i) const { return {neighbours.data() + offset[i], neighbours.data() + offset[i + 1]}; }
    int degree(int i) const { return offset[i + 1] - offset[i]; }
};

/// State of the closed loop at time t. Controller states start at zero.
struct LoopState {
    std::vector<double> x, y, theta;  ///< robot (1): x_i(t), theta_i(t)
    std::vector<double> yx, yy;  ///< xi_i0(t) = y_i(t) of (9)
    std::vector<double> ex, ey;  ///< xi_i1(t) of (6)

    explicit LoopState(const std::vector<RobotPose>& start = {});
    int size() const { return static_cast<int>(x.size()); }
};

/// Everything the controllers compute at one t, per robot.
struct StepInputs {
    std::vector<double> ux, uy;  ///< u-tilde_i(t): output of K_i0 / K'_i0 (+ (11))
    std::vector<double> vx, vy;  ///< v_i(t) of (6)
    std::vector<double> u1, u2;  ///< u_i1(t), u_i2(t) of (8)
    std::vector<std::int8_t> u3;  ///< u_i3(t) of (8)
    std::vector<std::uint8_t> sat;  ///< 1 when sat_vbar clipped v_i(t)
    std::vector<double> gx, gy;  ///< g(theta_i(t), u_i(t)): the displacement applied

    void resize(int n);
};

class FormationController {
public:
    /// Validates the scenario with requireValid() without the expressions and
    /// the rules of a run from the file's start (throws InputError).
    explicit FormationController(const Scenario& scenario);

    int robotCount() const { return topology_.n; }
    const Topology& topology() const { return topology_; }

    /// u-tilde_i(t) for every robot: d_1(t) for the leader; the law's rule
    /// (ControlLaw::followerVelocity: (9) or (5)) for the followers, plus the avoidance term of (11) when enabled.
    void desiredVelocity(const LoopState& s, Vec2 d1, StepInputs& out) const;

    /// K_i1 (6), K_i2 (7), K_i3 (8) given out.ux/uy. With quantized = false
    /// (the unquantized twin of Sect. 4) g = v, u1 = ||v||_2, u2 = u3 = 0.
    void discreteInputs(const LoopState& s, bool quantized, StepInputs& out) const;

    /// All of the above for one t.
    void computeInputs(const LoopState& s, Vec2 d1, bool quantized, StepInputs& out) const {
        desiredVelocity(s, d1, out);
        discreteInputs(s, quantized, out);
    }

    /// x(t+1), theta(t+1) by (1); xi_i1(t+1) = g - v (6); xi_i0(t+1) = g (9).
    static void advance(LoopState& s, const StepInputs& in);

private:
    Topology topology_;
    std::vector<Vec2> formation_;
    ControllerParams params_;
    AvoidanceParams avoidance_;
    const ControlLaw* law_;
};

}  // namespace formation
