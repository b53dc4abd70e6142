#pragma once
// Simulation + analysis of one scenario snapshot, as one plain function the
// worker runs off the UI thread (and tests call directly).

#include "sim/simresult.h"

#include <atomic>
#include <functional>

namespace fd {

/// Progress: (percent 0..100, what is being done).
using SimProgress = std::function<void(int, const QString&)>;

/// Runs the analysis (C1, C2, Lemma 1/2, Theorem 1) and the simulation with
/// the unquantized twin, and derives the plotted series. Never throws for bad
/// input or numerical faults: they end up in error / simError. Throws
/// formation::Cancelled when *cancel is raised.
/// `early`, when given, receives a first result (complete = false) as soon
/// as the simulation, (C1) and (C2) are done, before the bounds of Lemma 1 and
/// Theorem 1 are computed.
SimResultPtr computeSimulation(const formation::Scenario& scenario, std::uint64_t generation,
                               const std::atomic<bool>* cancel = nullptr, const SimProgress& progress = {},
                               const std::function<void(SimResultPtr)>& early = {});

}  // namespace fd
