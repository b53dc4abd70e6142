#pragma once
// Runs the quantized system (1)+(6)-(9) and, from the same start, the
// unquantized twin x*(t) side by side, and streams each t to observers.
// It keeps no history of its own.

#include "formation/controller.h"
#include "formation/fast_stepper.h"

#include <atomic>
#include <vector>

namespace formation {

/// What observers see at time t. `inputs` / `twinInputs` are null at t = N
/// (the last state has no inputs).
struct Frame {
    int t = 0;
    int steps = 0;
    const LoopState* state = nullptr;
    const StepInputs* inputs = nullptr;
    const LoopState* twin = nullptr;  ///< null when the twin is off
    const StepInputs* twinInputs = nullptr;
};

class SimulationObserver {
public:
    virtual ~SimulationObserver() = default;
    /// Called for t = 0..N in order. The pointers are valid during the call only.
    virtual void onFrame(const Frame& frame) = 0;
    /// Whether this observer reads the twin's u_i1 = ||v_i||_2 (twinInputs->u1).
    /// When no observer does, simulate() may leave it NaN (the one input of the
    /// twin that nothing else depends on).
    virtual bool needsTwinNorms() const { return true; }
};

struct SimulationOptions {
    int steps = -1;  ///< N; -1 means scenario.steps
    bool twin = true;  ///< also run the unquantized twin
    const std::atomic<bool>* cancel = nullptr;  ///< raise to stop (throws Cancelled)
    /// Use the straightforward FormationController instead of FastStepper
    /// (same results; for tests and benchmarks). simulate() also uses it for
    /// a law FastStepper has no kernel for (FastStepper::supports).
    bool reference = false;
    /// d_1(t) for t = 0..N-1 when the caller has sampled it already with
    /// sampleLeaderVelocity(scenario.leaderVelocity, N) (it must be exactly that;
    /// many runs of one scenario then skip evaluating the expressions); null:
    /// sampled here.
    const std::vector<Vec2>* leaderVelocity = nullptr;
    /// Let a large run (n >= kConcurrentRobots, more than one thread in the
    /// caller's oneTBB arena, the fast stepper) overlap its three streams: the
    /// quantized system, its twin and the observers run as the stages of a
    /// pipeline on a ring of frames (docs/architecture.md, "Threads"). The same
    /// results bit for bit and the same frames in the same order; observers are
    /// still called one at a time, in order of t, but not always on the
    /// caller's thread. Off for a caller that runs many simulations in
    /// parallel itself (the estimate of E).
    bool concurrent = true;
};

/// The size from which simulate() runs the streams concurrently.
inline constexpr int kConcurrentRobots = 512;

/// Runs the scenario for t = 0..N. Throws InputError for an invalid scenario
/// or expression (before any frame), NumericalError at the first t whose
/// state is not finite, Cancelled when cancelled.
void simulate(const Scenario& scenario, const SimulationOptions& options, std::vector<SimulationObserver*> observers);

}  // namespace formation
