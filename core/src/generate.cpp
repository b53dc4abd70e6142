#include "formation/generate.h"

#include "formation/error.h"
#include "formation/robot_model.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace formation {

namespace {
/// Uniform in [0, 1) from the top 53 bits (platform-independent, unlike std distributions).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
}  // namespace

Scenario generateScenario(const GenerateOptions& o) {
    if (o.robots < 1 || o.robots > Limits::kMaxRobots)
        throw InputError("robots", "must be in 1.." + std::to_string(Limits::kMaxRobots));
    if (o.degree < 1) throw InputError("degree", "must be at least 1");
    if (static_cast<long long>(o.robots - 1) * o.degree > Limits::kMaxEdges)
        throw InputError("degree", "robots x degree may exceed the limit of " + std::to_string(Limits::kMaxEdges) +
                                       " edges; use a smaller degree");
    if (!(o.spacing > kRobotWidth))
        throw InputError("spacing", "must exceed the robot width " + std::to_string(kRobotWidth) + " m");
    std::mt19937_64 rng(o.seed);
    Scenario s;
    s.name = "Generated: " + std::to_string(o.robots) + " robots, seed " + std::to_string(o.seed) + ", degree " +
             std::to_string(o.degree);
    const int n = o.robots;
    const int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
    s.robots.resize(n);
    s.formation.resize(n);
    // Each start lies within +-jitter of its grid point on both axes; grid points of neighbouring cells
    // differ by `spacing` on one axis, so two starts are at least spacing - 2 jitter >= kRobotWidth apart
    // (no collision at t = 0, whatever n).
    const double jitter = std::min(0.4 * o.spacing, 0.5 * (o.spacing - kRobotWidth) * (1.0 - 1e-9));
    for (int i = 0; i < n; ++i) {
        const int row = i / cols, col = i % cols;
        // Robot 1 (the leader) holds cell (0, 0) at the origin; the grid extends behind it (negative x)
        // and to its left (positive y).
        const Vec2 p{-o.spacing * row, o.spacing * col};
        s.formation[i] = p;
        s.robots[i] = {p.x + (unit(rng) * 2.0 - 1.0) * jitter, p.y + (unit(rng) * 2.0 - 1.0) * jitter,
                       (unit(rng) * 2.0 - 1.0) * kPi};
    }
    s.robots[0] = {0.0, 0.0, 0.0};
    const int window = std::max(o.degree, 2 * cols);
    std::vector<int> pickedBy(static_cast<std::size_t>(n), -1);  // pickedBy[j] == i: j already in N_i
    for (int i = 1; i < n; ++i) {
        const int lo = std::max(0, i - window);
        const int want = 1 + static_cast<int>(rng() % static_cast<std::uint64_t>(o.degree));
        std::vector<int> picks;
        for (int tries = 0; static_cast<int>(picks.size()) < std::min(want, i - lo) && tries < 8 * want; ++tries) {
            const int j = lo + static_cast<int>(rng() % static_cast<std::uint64_t>(i - lo));
            if (pickedBy[j] != i) {
                pickedBy[j] = i;
                picks.push_back(j);
            }
        }
        if (picks.empty()) picks.push_back(i - 1);
        std::sort(picks.begin(), picks.end());
        for (int j : picks) s.edges.push_back({j, i});
    }
    s.leaderVelocity = {"0.02", "0.01*sin(0.02*t)"};
    s.controller = ControllerParams{};  // law (9), kappa = k = 0.05, v-bar = 0.15, s = 0.05
    s.avoidance = {false, 0.01, 0.3};
    s.steps = o.steps;
    return s;
}

}  // namespace formation
