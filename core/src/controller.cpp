#include "formation/controller.h"

#include "formation/error.h"
#include "formation/rules.h"

#include <algorithm>

namespace formation {

Topology Topology::fromEdges(int n, const std::vector<Edge>& edges) {
    Topology t;
    t.n = n;
    std::vector<std::vector<int>> in(static_cast<std::size_t>(n));
    for (const Edge& e : edges) {
        if (const std::string bad = rules::edgeEnds(e.from + 1LL, e.to + 1LL, n); !bad.empty())
            throw InputError("edges", "[" + std::to_string(e.from + 1) + ", " + std::to_string(e.to + 1) + "]: " + bad);
        in[static_cast<std::size_t>(e.to)].push_back(e.from);
    }
    t.offset.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i) {
        auto& v = in[static_cast<std::size_t>(i)];
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());  // duplicate edges count once
        t.offset[static_cast<std::size_t>(i) + 1] = t.offset[static_cast<std::size_t>(i)] + static_cast<int>(v.size());
    }
    t.neighbours.reserve(static_cast<std::size_t>(t.offset.back()));
    for (const auto& v : in) t.neighbours.insert(t.neighbours.end(), v.begin(), v.end());
    return t;
}

LoopState::LoopState(const std::vector<RobotPose>& start) {
    const std::size_t n = start.size();
    x.resize(n);
    y.resize(n);
    theta.resize(n);
    yx.assign(n, 0.0);
    yy.assign(n, 0.0);
    ex.assign(n, 0.0);
    ey.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = start[i].x;
        y[i] = start[i].y;
        theta[i] = wrapAngle(start[i].theta);
    }
}

void StepInputs::resize(int n) {
    const auto m = static_cast<std::size_t>(n);
    ux.resize(m);
    uy.resize(m);
    vx.resize(m);
    vy.resize(m);
    u1.resize(m);
    u2.resize(m);
    u3.resize(m);
    sat.resize(m);
    gx.resize(m);
    gy.resize(m);
}

namespace {
/// The scenario's rules (formation/rules.h) before anything is built from it.
const Scenario& validated(const Scenario& sc) {
    requireValid(sc, ValidationScope{false, false});
    return sc;
}
}  // namespace

FormationController::FormationController(const Scenario& sc)
    : topology_(Topology::fromEdges(validated(sc).robotCount(), sc.edges)), formation_(sc.formation),
      params_(sc.controller), avoidance_(sc.avoidance), law_(&lawOf(sc.controller)) {}

void FormationController::desiredVelocity(const LoopState& s, Vec2 d1, StepInputs& out) const {
    const int n = topology_.n;
    out.resize(n);
    // Leader: u-tilde_1(t) = d_1(t) (9); it ignores its in-edges. Followers: their law's rule.
    out.ux[0] = d1.x;
    out.uy[0] = d1.y;
    for (int i = 1; i < n; ++i) {
        const auto nb = topology_.in(i);
        double ax = 0.0, ay = 0.0;
        if (!nb.empty()) {
            const Vec2 a = law_->followerVelocity(i, nb, s, formation_, params_);  // (9), (5), ...
            ax = a.x;
            ay = a.y;
        }
        if (avoidance_.enabled) {
            // (11): + kappa_phi sum_{j in N'_i(x)} (x_i - x_j) / ||x_i - x_j||_2^3,
            // N'_i(x) = all robots j != i with ||x_j - x_i||_2 <= r; distance 0 skipped.
            const double r2 = avoidance_.radius * avoidance_.radius;
            for (int j = 0; j < n; ++j) {
                if (j == i) continue;
                const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
                const double d2 = dx * dx + dy * dy;
                if (d2 > r2 || d2 == 0.0) continue;
                const double d = std::sqrt(d2);
                const double c = avoidance_.kappaPhi / (d2 * d);
                ax += c * dx;
                ay += c * dy;
            }
        }
        out.ux[static_cast<std::size_t>(i)] = ax;
        out.uy[static_cast<std::size_t>(i)] = ay;
    }
}

void FormationController::discreteInputs(const LoopState& s, bool quantized, StepInputs& out) const {
    const int n = topology_.n;
    const double c = params_.vbar;
    for (int i = 0; i < n; ++i) {
        // K_i1 (6): v_i = sat_vbar(-xi_i1 + u-tilde_i)
        const Vec2 raw{-s.ex[i] + out.ux[i], -s.ey[i] + out.uy[i]};
        const Vec2 v = saturate(raw, c);
        out.vx[i] = v.x;
        out.vy[i] = v.y;
        out.sat[i] = (v.x != raw.x || v.y != raw.y) ? 1 : 0;
        if (quantized) {
            const Input u = subcontrollerK3(subcontrollerK2(v, s.theta[i]), params_.step,
                                            params_.rotationDivisions);  // (7), (8)
            out.u1[i] = u.u1;
            out.u2[i] = u.u2;
            out.u3[i] = static_cast<std::int8_t>(u.u3);
            const Vec2 g = displacement(s.theta[i], u);  // (1)
            out.gx[i] = g.x;
            out.gy[i] = g.y;
        } else {
            out.u1[i] = norm2(v);
            out.u2[i] = 0.0;
            out.u3[i] = 0;
            out.gx[i] = v.x;
            out.gy[i] = v.y;
        }
    }
}

void FormationController::advance(LoopState& s, const StepInputs& in) {
    const int n = s.size();
    for (int i = 0; i < n; ++i) {
        s.x[i] += in.gx[i];
        s.y[i] += in.gy[i];
        s.theta[i] = wrapAngle(s.theta[i] + in.u2[i]);
        s.ex[i] = in.gx[i] - in.vx[i];  // xi_i1(t+1) = g - v (6)
        s.ey[i] = in.gy[i] - in.vy[i];
        s.yx[i] = in.gx[i];  // xi_i0(t+1) = g (9)
        s.yy[i] = in.gy[i];
    }
}

}  // namespace formation
