#pragma once
// Simulation + analysis of one scenario snapshot, as one plain function the
// worker runs off the UI thread (and tests call directly).

#include "sim/simresult.h"

#include <atomic>
#include <functional>

namespace fd {

/// Progress: (percent 0..100, or kIndeterminate where no fraction is known; what is being done).
using SimProgress = std::function<void(int, const QString&)>;
inline constexpr int kIndeterminate = -1;

/// Runs the analysis (C1, C2, Lemma 1/2, Theorem 1) and the simulation with
/// the unquantized twin, and derives the plotted series. Never throws for bad
/// input or numerical faults: they end up in error / simError. Throws
/// formation::Cancelled when *cancel is raised.
/// `early`, when given, receives a first result (complete = false) as soon
/// as the simulation, (C1) and (C2) are done, before the bounds of Lemma 1 and
/// Theorem 1 are computed. `quick`, when given, receives before it the quick
/// result (simulating = true: (C1), (C2), settling, d-bar_1, e-bar) of a run of at
/// least kQuickResultWork robot-steps, whose simulation takes long enough to show them first.
SimResultPtr computeSimulation(const formation::Scenario& scenario, std::uint64_t generation,
                               const std::atomic<bool>* cancel = nullptr, const SimProgress& progress = {},
                               const std::function<void(SimResultPtr)>& early = {},
                               const std::function<void(SimResultPtr)>& quick = {});

/// Robots x steps from which computeSimulation() sends the quick result (200 robots x 1000
/// steps: a run of some 20 ms; smaller runs show everything at once, without a flicker).
inline constexpr double kQuickResultWork = 2e5;

}  // namespace fd
