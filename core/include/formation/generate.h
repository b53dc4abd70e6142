#pragma once
// Reproducible random scenarios for benchmarks and users (formation-cli generate).

#include "formation/scenario.h"

#include <cstdint>

namespace formation {

struct GenerateOptions {
    int robots = 10;
    std::uint64_t seed = 1;
    int degree = 2;  ///< each follower observes up to this many earlier robots
    int steps = 1000;
    double spacing = 0.5;  ///< grid spacing of the desired formation
};

/// A grid formation behind the leader (robot 1 at the origin, every desired
/// position a distinct grid point), starts scattered around it but at least
/// kRobotWidth apart (spacing must exceed kRobotWidth), each follower
/// observing 1..degree robots with smaller index (so (C1) holds and D_f A_f
/// is nilpotent), and a start scattered around the formation. The same
/// options give the same scenario on every platform (own RNG arithmetic).
Scenario generateScenario(const GenerateOptions& options);

}  // namespace formation
