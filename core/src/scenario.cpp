#include "formation/scenario.h"

#include "formation/analysis.h"
#include "formation/error.h"
#include "formation/expression.h"
#include "formation/robot_model.h"
#include "formation/rules.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace formation {

namespace {

struct Collector {
    std::vector<Diagnostic> out;
    void error(std::string path, std::string msg) {
        out.push_back({Diagnostic::Severity::Error, std::move(path), std::move(msg)});
    }
    void warning(std::string path, std::string msg) {
        out.push_back({Diagnostic::Severity::Warning, std::move(path), std::move(msg)});
    }
    /// Records `msg` as an error of `path` unless it is empty (a rule that holds).
    bool check(const std::string& path, std::string msg) {
        if (msg.empty()) return true;
        error(path, std::move(msg));
        return false;
    }
};

}  // namespace

namespace rules {

std::string robotCount(std::size_t n) {
    if (n == 0) return "needs at least one robot (robot 1 is the leader)";
    if (n > static_cast<std::size_t>(Limits::kMaxRobots))
        return std::to_string(n) + " robots exceed the limit of " + std::to_string(Limits::kMaxRobots);
    return {};
}

std::string formationCount(std::size_t entries, std::size_t robots) {
    if (entries == robots) return {};
    return "has " + std::to_string(entries) + " entries but there are " + std::to_string(robots) + " robots";
}

std::string edgeCount(std::size_t edges) {
    if (edges <= static_cast<std::size_t>(Limits::kMaxEdges)) return {};
    return std::to_string(edges) + " edges exceed the limit of " + std::to_string(Limits::kMaxEdges);
}

std::string edgeEnds(long long from, long long to, long long robots) {
    for (long long v : {from, to})
        if (v < 1 || v > robots)
            return "robot " + std::to_string(v) + " does not exist (robots are 1.." + std::to_string(robots) + ")";
    if (from == to) return "self-loop on robot " + std::to_string(to) + " is not allowed";
    return {};
}

EdgeKind edgeKind(const std::vector<Edge>& edges, int robots, int from, int to) {
    if (from < 0 || to < 0 || from >= robots || to >= robots) return EdgeKind::NoSuchRobot;
    if (from == to) return EdgeKind::SelfLoop;
    if (to == 0) return EdgeKind::IntoLeader;
    for (const Edge& e : edges)
        if (e.from == from && e.to == to) return EdgeKind::Duplicate;
    return EdgeKind::Ok;
}

std::string steps(long long steps) {
    if (steps >= 1 && steps <= Limits::kMaxSteps) return {};
    return "must be an integer in 1.." + std::to_string(Limits::kMaxSteps) + ", got " + std::to_string(steps);
}

std::string rotationDivisions(long long m) {
    if (m >= 2 && m <= kMaxRotationDivisions && m % 2 == 0) return {};
    return "must be an even integer in 2.." + std::to_string(kMaxRotationDivisions) + ", got " + std::to_string(m);
}

std::string coordinate(double v) {
    if (!std::isfinite(v)) return "must be a finite number, got " + formatValue(v);
    if (std::fabs(v) > Limits::kMaxMagnitude)
        return "magnitude " + formatValue(v) + " exceeds the limit " + formatValue(Limits::kMaxMagnitude);
    return {};
}

std::string positive(double v) {
    if (!std::isfinite(v) || v <= 0.0) return "must be a finite number > 0, got " + formatValue(v);
    if (v > Limits::kMaxMagnitude)
        return "value " + formatValue(v) + " exceeds the limit " + formatValue(Limits::kMaxMagnitude);
    return {};
}

}  // namespace rules

namespace {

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

}  // namespace

void requireHorizonWithinLimits(const Scenario& scenario, int steps) {
    if (steps < 0 || steps > Limits::kMaxSteps)
        throw InputError("steps",
                         "must be in 0.." + std::to_string(Limits::kMaxSteps) + ", got " + std::to_string(steps));
    const Diagnostic d = horizonLimit(scenario, steps);
    if (!d.message.empty()) throw InputError(d.path, d.message);
}

std::vector<Diagnostic> validate(const Scenario& sc, ValidationScope scope) {
    Collector c;
    const std::size_t n = sc.robots.size();
    c.check("robots", rules::robotCount(n));
    for (std::size_t i = 0; i < n && i < 1000000; ++i) {
        c.check(idx("robots", i) + ".x", rules::coordinate(sc.robots[i].x));
        c.check(idx("robots", i) + ".y", rules::coordinate(sc.robots[i].y));
        c.check(idx("robots", i) + ".theta", rules::coordinate(sc.robots[i].theta));
    }
    c.check("formation", rules::formationCount(sc.formation.size(), n));
    for (std::size_t i = 0; i < sc.formation.size() && i < 1000000; ++i) {
        c.check(idx("formation", i) + "[0]", rules::coordinate(sc.formation[i].x));
        c.check(idx("formation", i) + "[1]", rules::coordinate(sc.formation[i].y));
    }
    if (c.check("edges", rules::edgeCount(sc.edges.size()))) {
        std::set<std::pair<int, int>> seen;
        for (std::size_t e = 0; e < sc.edges.size(); ++e) {
            const Edge& ed = sc.edges[e];
            const std::string path = idx("edges", e);
            if (!c.check(path, rules::edgeEnds(ed.from + 1LL, ed.to + 1LL, static_cast<long long>(n)))) continue;
            if (!seen.insert({ed.from, ed.to}).second)
                c.warning(path, "duplicate edge [" + std::to_string(ed.from + 1) + ", " + std::to_string(ed.to + 1) +
                                    "] counts once");
        }
    }
    for (const ParameterSpec* p : allParameters()) c.check(p->path, rules::positive(p->get(sc)));
    c.check("controller.rotation_divisions", rules::rotationDivisions(sc.controller.rotationDivisions));
    if (c.check("simulation.steps", rules::steps(sc.steps)) && scope.run)
        if (const Diagnostic d = horizonLimit(sc, sc.steps); !d.message.empty()) c.out.push_back(d);
    if (scope.run && sc.avoidance.enabled && n > 1 && n <= static_cast<std::size_t>(Limits::kMaxRobots)) {
        // (11) divides by ||x_i - x_j||_2: two robots on one point have no direction to move apart.
        // (Sorting needs finite keys; non-finite coordinates are reported above.)
        const bool finite = std::all_of(sc.robots.begin(), sc.robots.end(),
                                        [](const RobotPose& r) { return std::isfinite(r.x) && std::isfinite(r.y); });
        std::vector<std::size_t> order(finite ? n : 0);
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        auto key = [&](std::size_t i) { return std::pair{sc.robots[i].x, sc.robots[i].y}; };
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return key(a) != key(b) ? key(a) < key(b) : a < b; });
        for (std::size_t k = 1; k < order.size(); ++k)
            if (key(order[k]) == key(order[k - 1])) {
                const std::size_t a = std::min(order[k], order[k - 1]), b = std::max(order[k], order[k - 1]);
                c.error(idx("robots", b), "starts at the same point as robot " + std::to_string(a + 1) + " (" +
                                              formatValue(sc.robots[b].x) + ", " + formatValue(sc.robots[b].y) +
                                              "); collision avoidance (11) is undefined at distance 0");
                break;
            }
    }
    lawOf(sc.controller).diagnose(sc, c.out);
    const int horizon = (sc.steps >= 1 && sc.steps <= Limits::kMaxSteps) ? sc.steps : 1;
    for (auto [name, text] :
         {std::pair{"leader_velocity.x", &sc.leaderVelocity.x}, std::pair{"leader_velocity.y", &sc.leaderVelocity.y}}) {
        if (!scope.expressions) break;
        const std::string err = checkExpression(name, *text, horizon);
        if (!err.empty()) {
            // checkExpression returns "path: message"; keep the path separate.
            const std::string prefix = std::string(name) + ": ";
            c.error(name, err.rfind(prefix, 0) == 0 ? err.substr(prefix.size()) : err);
        }
    }
    if (scope.expressions && sc.leaderVelocity.bound) {
        const std::string bad = checkDeclaredBound(sc.leaderVelocity, horizon);
        if (!bad.empty()) c.error("leader_velocity.bound", bad);
    }
    std::stable_partition(c.out.begin(), c.out.end(),
                          [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::Error; });
    return c.out;
}

std::vector<Diagnostic> validate(const Scenario& scenario, bool expressions) {
    return validate(scenario, ValidationScope{expressions, true});
}

std::vector<Diagnostic> requireValid(const Scenario& scenario, ValidationScope scope) {
    std::vector<Diagnostic> all = validate(scenario, scope);
    std::vector<Diagnostic> warnings;
    for (const Diagnostic& d : all) {
        if (d.severity == Diagnostic::Severity::Error) throw InputError(d.path, d.message);
        warnings.push_back(d);
    }
    return warnings;
}

std::vector<Diagnostic> requireValid(const Scenario& scenario, bool expressions) {
    return requireValid(scenario, ValidationScope{expressions, true});
}

Scenario paperExample() {
    Scenario s;
    s.name = "Paper, Fig. 7 (V formation; Fig. 5/6 are not in the text: graph 1->2, 1->3, 2->4, 3->5, 5->4)";
    s.robots = {{0.0, 0.0, 0.0}, {-0.3, 0.9, 1.2}, {0.4, -0.5, -2.0}, {-1.2, -0.2, 2.8}, {-0.6, -1.1, 0.5}};
    s.formation = {{0.0, 0.0}, {-0.4, 0.3}, {-0.4, -0.3}, {-0.8, 0.6}, {-0.8, -0.6}};
    s.edges = {{0, 1}, {0, 2}, {1, 3}, {4, 3}, {2, 4}};
    s.leaderVelocity = {"0.02", "0.03*sin(0.05*t)"};
    s.controller = ControllerParams{};  // law (9), kappa = k = 0.05, v-bar = 0.15, s = 0.05
    s.avoidance = {false, 0.01, 0.3};
    s.steps = 120;
    return s;
}

}  // namespace formation
