#pragma once
// The scenario's rules, written once (core/src/scenario.cpp). validate()
// collects them for a whole Scenario; the file reader applies the same rules
// while it reads (before it converts 1-based robots or allocates), and
// FormationController / FastStepper call requireValid(). Each returns an
// empty string when the value is allowed, else the message for its field
// (with the offending value).

#include <cstddef>
#include <string>
#include <vector>

namespace formation {
struct Edge;
}

namespace formation::rules {

/// robots: 1..Limits::kMaxRobots of them.
std::string robotCount(std::size_t robots);
/// formation: one p_i per robot.
std::string formationCount(std::size_t entries, std::size_t robots);
/// edges: at most Limits::kMaxEdges.
std::string edgeCount(std::size_t edges);
/// edges[e]: both ends 1..robots (1-based, as in files) and no self-loop.
std::string edgeEnds(long long from, long long to, long long robots);
/// What an edge j -> i (0-based `from`, `to`) would be among `edges` of a
/// design of `robots` robots, checked in this order. The designer adds only
/// Ok edges (its canvas, its edge lists and its context menu); the file reader
/// refuses NoSuchRobot and SelfLoop (edgeEnds) and keeps the last two with a
/// warning: an edge into the leader has no effect (the laws (5) and (9) give
/// the leader no neighbours; it follows d_1(t)), a duplicate counts once.
enum class EdgeKind { Ok, NoSuchRobot, SelfLoop, IntoLeader, Duplicate };
EdgeKind edgeKind(const std::vector<Edge>& edges, int robots, int from, int to);
/// simulation.steps: 1..Limits::kMaxSteps.
std::string steps(long long steps);
/// controller.rotation_divisions: m even, 2..kMaxRotationDivisions (the rotation step pi/m).
std::string rotationDivisions(long long m);
/// A coordinate: finite, |v| <= Limits::kMaxMagnitude.
std::string coordinate(double v);
/// A gain or length: finite, > 0, <= Limits::kMaxMagnitude.
std::string positive(double v);

}  // namespace formation::rules
