// The premises of Lemma 1 and Theorem 1 (Sect. 4): a bound whose premises
// fail is not reported as a bound (docs/analysis.md, "When the theory does not
// apply").

#include "formation/analysis.h"

#include "formation/controller.h"
#include "formation/error.h"
#include "formation/expression.h"

#include <algorithm>
#include <cmath>

namespace formation {

namespace {

std::string robotList(const std::vector<int>& robots) {
    std::string s;
    for (std::size_t k = 0; k < robots.size() && k < 10; ++k) s += (k ? ", " : "") + std::to_string(robots[k] + 1);
    if (robots.size() > 10) s += ", … (" + std::to_string(robots.size()) + " in all)";
    return s;
}

/// Followers without in-neighbours (0-based).
std::vector<int> withoutInNeighbours(const Scenario& sc) {
    const Topology topo = Topology::fromEdges(sc.robotCount(), sc.edges);
    std::vector<int> out;
    for (int i = 1; i < sc.robotCount(); ++i)
        if (topo.degree(i) == 0) out.push_back(i);
    return out;
}

/// The first failing premise shared by Lemma 1 and Theorem 1, or "".
std::string graphAndGain(const Scenario& sc, const Report& r) {
    if (const auto none = withoutInNeighbours(sc); !none.empty())
        return std::string(none.size() == 1 ? "follower " : "followers ") + robotList(none) +
               (none.size() == 1 ? " has" : " have") + " no in-neighbours, (C1) fails";
    if (!r.c2.closedGroups.empty())
        return "(C1) and (C2) fail: followers " + robotList(r.c2.closedGroups.front()) +
               " form a closed group (D_f A_f has the eigenvalue 1, kappa_max = 0)";
    if (!r.c1.holds) return "(C1) fails: robot 1 cannot reach " + robotList(r.c1.unreachable);
    if (!r.c2.computed) return "(C2) not computed: " + r.c2.note;
    if (!r.c2.holds) {
        if (r.c2.kappaMax)
            return "(C2) fails: kappa = " + formatValue(sc.controller.kappa) +
                   " >= kappa_max = " + formatValue(*r.c2.kappaMax);
        return "(C2) fails: " + r.c2.note;
    }
    return {};
}

std::string runPremises(const Scenario& sc, const Report& r) {
    if (sc.avoidance.enabled) return "collision avoidance (10)-(11) is on; Sect. 4 assumes it off";
    if (!r.simulated) return "saturation not checked (no simulation); Sect. 4 assumes sat never acts";
    if (r.run.saturated)
        return "sat acted from t = " + std::to_string(r.run.firstSaturationTime) + "; Sect. 4 assumes it never acts";
    return {};
}

}  // namespace

int leaderVelocityHorizon(const LeaderVelocity& v, int steps) {
    const long long chars = static_cast<long long>(std::max(v.x.size(), v.y.size()));
    const long long byWork = Limits::kMaxExpressionWork / std::max(chars, 1LL);
    const long long want = std::max(10LL * steps, static_cast<long long>(kMinLeaderVelocityHorizon));
    const long long h = std::min({want, static_cast<long long>(kMaxLeaderVelocityHorizon), byWork});
    return static_cast<int>(std::max<long long>(h, steps));
}

std::string checkDeclaredBound(const LeaderVelocity& v, int steps) {
    if (!v.bound) return {};
    const int horizon = leaderVelocityHorizon(v, steps);
    const Expression ex("leader_velocity.x", v.x);
    const Expression ey("leader_velocity.y", v.y);
    for (int t = 0; t < horizon; ++t) {
        const double m = std::max(std::fabs(ex(t)), std::fabs(ey(t)));
        if (!(m <= *v.bound))
            return "||d_1(" + std::to_string(t) + ")||_inf = " + formatValue(m) + " exceeds the declared bound " +
                   formatValue(*v.bound);
    }
    return {};
}

LeaderVelocityBound leaderVelocityBoundOver(const LeaderVelocity& v, int steps) {
    LeaderVelocityBound b;
    b.horizon = leaderVelocityHorizon(v, steps);
    if (v.bound) {
        const std::string bad = checkDeclaredBound(v, steps);
        if (!bad.empty()) throw InputError("leader_velocity.bound", bad);
        b.bar = *v.bound;
        b.declared = true;
        return b;
    }
    const Expression ex("leader_velocity.x", v.x);
    const Expression ey("leader_velocity.y", v.y);
    const int half = b.horizon / 2;
    double before = 0.0, after = 0.0;
    for (int t = 0; t < b.horizon; ++t) {
        const double x = ex(t), y = ey(t);
        if (!std::isfinite(x) || !std::isfinite(y)) {
            b.bounded = false;
            b.note = "d_1(t) is not finite at t = " + std::to_string(t);
            b.bar = std::max(before, after);
            return b;
        }
        const double m = std::max(std::fabs(x), std::fabs(y));
        (t < half ? before : after) = std::max(t < half ? before : after, m);
    }
    b.bar = std::max(before, after);
    const std::string range = "t = " + std::to_string(half) + ".." + std::to_string(b.horizon - 1);
    if (b.horizon > 1 && after > before * (1.0 + 1e-3) && after > 0.0) {
        // Growth by more than 0.1 % from one half of the horizon to the next (0.01 t: 2x).
        b.bounded = false;
        b.note = "||d_1(t)|| still grows (max " + formatValue(after) + " over " + range + " against " +
                 formatValue(before) + " over t = 0.." + std::to_string(half - 1) +
                 "): no d-bar_1 bounds it for all t; declare leader_velocity.bound if it is bounded";
    } else if (b.horizon > 1 && after > before * (1.0 + 1e-6)) {
        // Bounded on the samples, but the largest values come late: the sup may lie beyond.
        b.warning = "d-bar_1 = " + formatValue(b.bar) + " is the max of " + std::to_string(b.horizon) +
                    " samples and its largest values come late (" + range +
                    "): it could be understated; declare leader_velocity.bound";
    }
    return b;
}

void applyLemma1(const Scenario& sc, Report& r, const Theorem1Options& options) {
    r.lemma1Bound.reset();
    r.lemma1Paper.reset();
    r.lemma1Sum = 0.0;
    r.lemma1Note.clear();
    if (const Applicability a = lawOf(sc.controller).lemma1(); !a.applies) {
        r.lemma1Note = std::string("not applicable: ") + a.reason;
        return;
    }
    std::string why = graphAndGain(sc, r);
    if (why.empty() && !r.d1Note.empty()) why = r.d1Note;
    if (why.empty()) why = runPremises(sc, r);
    if (!why.empty()) {
        r.lemma1Note = "not applicable: " + why;
        return;
    }
    r.lemma1Paper = lemma1Bound(sc, r.d1Bar);  // (13)
    const Theorem1Result s = lemma1Series(sc, options);  // docs/analysis.md, "Lemma 1, certified"
    if (!s.finite) {
        r.lemma1Note = "not finite: " + s.reason;
        return;
    }
    r.lemma1Sum = s.sum;
    r.lemma1Bound = r.d1Bar * s.sum;
}

void applyTheorem1Premises(const Scenario& sc, Report& r) {
    std::string why = graphAndGain(sc, r);
    if (why.empty()) why = runPremises(sc, r);
    r.theorem1Guaranteed = why.empty() && r.theorem1.finite;
    r.theorem1Note = why.empty() ? std::string() : "not guaranteed: " + why;
}

}  // namespace formation
