#pragma once
// The plain data of a design: robots, desired formation, communication graph,
// leader velocity d_1(t), controller and avoidance parameters, horizon.
// Indices are 0-based here; every user-facing number (files, CLI, GUI) is 1-based.

#include "formation/laws.h"
#include "formation/types.h"

#include <optional>
#include <string>
#include <vector>

namespace formation {

/// Documented limits that keep any input bounded in time and memory
/// (docs/scenario-format.md, "Limits and errors").
struct Limits {
    static constexpr int kMaxRobots = 100000;
    static constexpr int kMaxSteps = 1000000;
    static constexpr long long kMaxEdges = 2000000;
    static constexpr long long kMaxRobotSteps = 200000000LL;  ///< n * steps
    /// n^2 * steps when collision avoidance (11) is on (it looks at all pairs).
    static constexpr long long kMaxAvoidancePairSteps = 100000000000LL;
    static constexpr double kMaxMagnitude = 1e9;  ///< |coordinates|, gains
    static constexpr long long kMaxFileBytes = 64LL << 20;  ///< scenario file size
    static constexpr int kMaxJsonDepth = 64;  ///< nesting of arrays/objects
    static constexpr long long kMaxJsonValues = 10000000;  ///< values in one file
    static constexpr int kMaxExpressionLength = 1000;  ///< characters
    /// characters * evaluations of one leader-velocity expression over the horizon
    static constexpr long long kMaxExpressionWork = 100000000LL;
};

struct RobotPose {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;  ///< heading in radians
    friend bool operator==(const RobotPose&, const RobotPose&) = default;
};

/// Directed edge (j, i): robot `to` (= i) observes robot `from` (= j), i.e. j is in N_i.
struct Edge {
    int from = 0;
    int to = 0;
    friend bool operator==(const Edge&, const Edge&) = default;
};

struct ControllerParams {
    Law law = Law::Proposed;  ///< the followers' law (formation/laws.h)
    double kappa = 0.05;  ///< kappa of (9)
    double k = 0.05;  ///< k of (5)
    double vbar = 0.15;  ///< v-bar of sat in (6)
    double step = 0.05;  ///< s, the step of q in (8)
    /// m: the rotation step is pi/m (u_i2 in {j pi/m}); 4 is the paper's (8).
    int rotationDivisions = 4;
    friend bool operator==(const ControllerParams&, const ControllerParams&) = default;
};

struct AvoidanceParams {
    bool enabled = false;
    double kappaPhi = 0.01;  ///< kappa_phi of (10)
    double radius = 0.3;  ///< r of N'_i(x) in (10)
    friend bool operator==(const AvoidanceParams&, const AvoidanceParams&) = default;
};

struct LeaderVelocity {
    std::string x = "0";  ///< expression in t for d_11(t)
    std::string y = "0";  ///< expression in t for d_12(t)
    /// Declared d-bar_1 >= max_t ||d_1(t)||_inf (optional, docs/scenario-format.md):
    /// Lemma 1 uses it; every sample of d_1 must respect it (validate()).
    std::optional<double> bound{};
    friend bool operator==(const LeaderVelocity&, const LeaderVelocity&) = default;
};

struct Scenario {
    std::string name;
    std::vector<RobotPose> robots;  ///< robots[0] is robot 1, the leader
    std::vector<Vec2> formation;  ///< desired positions p_i; r_ij = p_i - p_j
    std::vector<Edge> edges;  ///< 0-based (from = j, to = i)
    LeaderVelocity leaderVelocity;
    ControllerParams controller;
    AvoidanceParams avoidance;
    int steps = 120;  ///< horizon N: t = 0..N

    int robotCount() const { return static_cast<int>(robots.size()); }
    friend bool operator==(const Scenario&, const Scenario&) = default;
};

/// A problem found by validate(): `path` is the JSON path of the field.
struct Diagnostic {
    enum class Severity { Warning, Error };
    Severity severity = Severity::Error;
    std::string path;
    std::string message;
    std::string text() const { return path.empty() ? message : path + ": " + message; }
};

/// What validate() looks at besides the structure and the parameters.
struct ValidationScope {
    /// Evaluate the d_1(t) expressions over the horizon (false for a caller
    /// that samples them next, with the same errors: sampleLeaderVelocity).
    bool expressions = true;
    /// The rules of a run from the file's start: the horizon and its size
    /// limits, no two robots starting at one point with avoidance (11) on.
    /// FormationController, which steps any state, leaves them out.
    bool run = true;
};

/// The scenario's rules (formation/rules.h) for everything the simulation and
/// analysis rely on (sizes, ranges, finiteness, edges, expressions over the
/// horizon). Duplicate edges are warnings; everything else is an error.
/// Returns all problems, errors first; each names its field and the value.
std::vector<Diagnostic> validate(const Scenario& scenario, ValidationScope scope = {});
std::vector<Diagnostic> validate(const Scenario& scenario, bool expressions);

/// Throws InputError for the first error of validate(); returns the warnings.
std::vector<Diagnostic> requireValid(const Scenario& scenario, ValidationScope scope = {});
std::vector<Diagnostic> requireValid(const Scenario& scenario, bool expressions);

/// Throws InputError when a run of `steps` steps (e.g. a --steps override of
/// scenario.steps) is outside 0..Limits::kMaxSteps or exceeds the robots x
/// steps limits of Limits.
void requireHorizonWithinLimits(const Scenario& scenario, int steps);

/// The example the paper's Fig. 7 uses (5-robot V, graph 1->2, 1->3, 2->4,
/// 3->5, 5->4, kappa = 0.05, s = 0.05, v-bar = 0.15, 120 steps).
Scenario paperExample();

}  // namespace formation
