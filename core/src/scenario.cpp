#include "formation/scenario.h"

#include "formation/error.h"
#include "formation/expression.h"
#include "formation/robot_model.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace formation {

namespace {

std::string num(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

struct Collector {
    std::vector<Diagnostic> out;
    void error(std::string path, std::string msg) {
        out.push_back({Diagnostic::Severity::Error, std::move(path), std::move(msg)});
    }
    void warning(std::string path, std::string msg) {
        out.push_back({Diagnostic::Severity::Warning, std::move(path), std::move(msg)});
    }
    void finite(const std::string& path, double v) {
        if (!std::isfinite(v)) error(path, "must be a finite number, got " + num(v));
        else if (std::fabs(v) > Limits::kMaxMagnitude)
            error(path, "magnitude " + num(v) + " exceeds the limit " + num(Limits::kMaxMagnitude));
    }
    void positive(const std::string& path, double v) {
        if (!std::isfinite(v) || v <= 0.0) error(path, "must be a finite number > 0, got " + num(v));
        else if (v > Limits::kMaxMagnitude)
            error(path, "value " + num(v) + " exceeds the limit " + num(Limits::kMaxMagnitude));
    }
};

std::string idx(const char* key, std::size_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }

/// The size limits of a run of `steps` steps (1..kMaxSteps); empty message when within them.
Diagnostic horizonLimit(const Scenario& sc, int steps) {
    const auto n = static_cast<long long>(sc.robots.size());
    if (steps < 1 || steps > Limits::kMaxSteps || n > Limits::kMaxRobots) return {};
    if (n * steps > Limits::kMaxRobotSteps)
        return {Diagnostic::Severity::Error, "simulation.steps",
                "robots x steps = " + std::to_string(n * steps) + " exceeds the limit of " +
                    std::to_string(Limits::kMaxRobotSteps)};
    if (sc.avoidance.enabled && n * n * steps > Limits::kMaxAvoidancePairSteps)
        return {Diagnostic::Severity::Error, "collision_avoidance.enabled",
                "robots^2 x steps = " + std::to_string(n * n * steps) + " exceeds the limit of " +
                    std::to_string(Limits::kMaxAvoidancePairSteps) + " for collision avoidance (11)"};
    return {};
}

} // namespace

void requireHorizonWithinLimits(const Scenario& scenario, int steps) {
    if (steps < 0 || steps > Limits::kMaxSteps)
        throw InputError("steps", "must be in 0.." + std::to_string(Limits::kMaxSteps) + ", got " +
                                      std::to_string(steps));
    const Diagnostic d = horizonLimit(scenario, steps);
    if (!d.message.empty()) throw InputError(d.path, d.message);
}

std::vector<Diagnostic> validate(const Scenario& sc, bool expressions) {
    Collector c;
    const std::size_t n = sc.robots.size();
    if (n == 0) c.error("robots", "needs at least one robot (robot 1 is the leader)");
    if (n > static_cast<std::size_t>(Limits::kMaxRobots))
        c.error("robots", std::to_string(n) + " robots exceed the limit of " + std::to_string(Limits::kMaxRobots));
    for (std::size_t i = 0; i < n && i < 1000000; ++i) {
        c.finite(idx("robots", i) + ".x", sc.robots[i].x);
        c.finite(idx("robots", i) + ".y", sc.robots[i].y);
        c.finite(idx("robots", i) + ".theta", sc.robots[i].theta);
    }
    if (sc.formation.size() != n)
        c.error("formation", "has " + std::to_string(sc.formation.size()) + " entries but there are " +
                                 std::to_string(n) + " robots");
    for (std::size_t i = 0; i < sc.formation.size() && i < 1000000; ++i) {
        c.finite(idx("formation", i) + "[0]", sc.formation[i].x);
        c.finite(idx("formation", i) + "[1]", sc.formation[i].y);
    }
    if (sc.edges.size() > static_cast<std::size_t>(Limits::kMaxEdges))
        c.error("edges", std::to_string(sc.edges.size()) + " edges exceed the limit of " +
                             std::to_string(Limits::kMaxEdges));
    else {
        std::set<std::pair<int, int>> seen;
        for (std::size_t e = 0; e < sc.edges.size(); ++e) {
            const Edge& ed = sc.edges[e];
            const std::string path = idx("edges", e);
            bool ok = true;
            for (int v : {ed.from, ed.to})
                if (v < 0 || static_cast<std::size_t>(v) >= n) {
                    c.error(path, "robot " + std::to_string(v + 1) + " does not exist (robots are 1.." +
                                      std::to_string(n) + ")");
                    ok = false;
                    break;
                }
            if (!ok) continue;
            if (ed.from == ed.to) {
                c.error(path, "self-loop on robot " + std::to_string(ed.from + 1) + " is not allowed");
                continue;
            }
            if (!seen.insert({ed.from, ed.to}).second)
                c.warning(path, "duplicate edge [" + std::to_string(ed.from + 1) + ", " +
                                    std::to_string(ed.to + 1) + "] counts once");
        }
    }
    c.positive("controller.kappa", sc.controller.kappa);
    c.positive("controller.k", sc.controller.k);
    c.positive("controller.vbar", sc.controller.vbar);
    c.positive("controller.step", sc.controller.step);
    if (const int m = sc.controller.rotationDivisions; m < 2 || m > kMaxRotationDivisions || m % 2 != 0)
        c.error("controller.rotation_divisions", "must be an even integer in 2.." +
                                                     std::to_string(kMaxRotationDivisions) + ", got " +
                                                     std::to_string(m));
    c.positive("collision_avoidance.kappa_phi", sc.avoidance.kappaPhi);
    c.positive("collision_avoidance.radius", sc.avoidance.radius);
    if (sc.steps < 1 || sc.steps > Limits::kMaxSteps)
        c.error("simulation.steps", "must be an integer in 1.." + std::to_string(Limits::kMaxSteps) + ", got " +
                                        std::to_string(sc.steps));
    else if (const Diagnostic d = horizonLimit(sc, sc.steps); !d.message.empty())
        c.out.push_back(d);
    if (sc.avoidance.enabled && n > 1 && n <= static_cast<std::size_t>(Limits::kMaxRobots)) {
        // (11) divides by ||x_i - x_j||_2: two robots on one point have no direction to move apart.
        // (Sorting needs finite keys; non-finite coordinates are reported above.)
        const bool finite = std::all_of(sc.robots.begin(), sc.robots.end(), [](const RobotPose& r) {
            return std::isfinite(r.x) && std::isfinite(r.y);
        });
        std::vector<std::size_t> order(finite ? n : 0);
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        auto key = [&](std::size_t i) { return std::pair{sc.robots[i].x, sc.robots[i].y}; };
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return key(a) != key(b) ? key(a) < key(b) : a < b;
        });
        for (std::size_t k = 1; k < order.size(); ++k)
            if (key(order[k]) == key(order[k - 1])) {
                const std::size_t a = std::min(order[k], order[k - 1]), b = std::max(order[k], order[k - 1]);
                c.error(idx("robots", b), "starts at the same point as robot " + std::to_string(a + 1) + " (" +
                                              num(sc.robots[b].x) + ", " + num(sc.robots[b].y) +
                                              "); collision avoidance (11) is undefined at distance 0");
                break;
            }
    }
    if (sc.controller.law == Law::Proposed && std::isfinite(sc.controller.kappa) && sc.controller.kappa >= 1.0 &&
        n > 1)
        c.warning("controller.kappa", num(sc.controller.kappa) +
                                          " >= 1: (C2) cannot hold (kappa_max = min{1, eps_i} <= 1, eq. (15))");
    const int horizon = (sc.steps >= 1 && sc.steps <= Limits::kMaxSteps) ? sc.steps : 1;
    for (auto [name, text] : {std::pair{"leader_velocity.x", &sc.leaderVelocity.x},
                              std::pair{"leader_velocity.y", &sc.leaderVelocity.y}}) {
        if (!expressions) break;
        const std::string err = checkExpression(name, *text, horizon);
        if (!err.empty()) {
            // checkExpression returns "path: message"; keep the path separate.
            const std::string prefix = std::string(name) + ": ";
            c.error(name, err.rfind(prefix, 0) == 0 ? err.substr(prefix.size()) : err);
        }
    }
    std::stable_partition(c.out.begin(), c.out.end(),
                          [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::Error; });
    return c.out;
}

std::vector<Diagnostic> requireValid(const Scenario& scenario, bool expressions) {
    std::vector<Diagnostic> all = validate(scenario, expressions);
    std::vector<Diagnostic> warnings;
    for (const Diagnostic& d : all) {
        if (d.severity == Diagnostic::Severity::Error) throw InputError(d.path, d.message);
        warnings.push_back(d);
    }
    return warnings;
}

Scenario paperExample() {
    Scenario s;
    s.name = "Paper, Fig. 7 (V formation; Fig. 5/6 are not in the text: graph 1->2, 1->3, 2->4, 3->5, 5->4)";
    s.robots = {{0.0, 0.0, 0.0}, {-0.3, 0.9, 1.2}, {0.4, -0.5, -2.0}, {-1.2, -0.2, 2.8}, {-0.6, -1.1, 0.5}};
    s.formation = {{0.0, 0.0}, {-0.4, 0.3}, {-0.4, -0.3}, {-0.8, 0.6}, {-0.8, -0.6}};
    s.edges = {{0, 1}, {0, 2}, {1, 3}, {4, 3}, {2, 4}};
    s.leaderVelocity = {"0.02", "0.03*sin(0.05*t)"};
    s.controller = {Law::Proposed, 0.05, 0.05, 0.15, 0.05};
    s.avoidance = {false, 0.01, 0.3};
    s.steps = 120;
    return s;
}

} // namespace formation
