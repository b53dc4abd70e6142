#pragma once
// Small scenarios shared by the core tests.

#include "formation/scenario.h"

namespace formation::testing {

/// Five robots, kappa = 0.05, s = 0.05, vbar = 0.15 (docs/paper-notes.md reproduction
/// setting) with the given 1-based edges.
inline Scenario fiveRobots(std::vector<std::pair<int, int>> edges) {
    Scenario s = paperExample();
    s.edges.clear();
    for (auto [j, i] : edges) s.edges.push_back({j - 1, i - 1});
    return s;
}

}  // namespace formation::testing
