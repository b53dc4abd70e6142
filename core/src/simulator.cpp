#include "formation/simulator.h"

#include "formation/error.h"
#include "formation/expression.h"

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <array>
#include <atomic>
#include <cmath>
#include <type_traits>

namespace formation {

namespace {

/// First robot whose state is not finite, or -1.
int firstNonFinite(const LoopState& s) {
    const int n = s.size();
    double acc = 0.0;
    for (int i = 0; i < n; ++i) acc += s.x[i] + s.y[i] + s.ex[i] + s.ey[i];
    if (std::isfinite(acc)) return -1;
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.ex[i]) || !std::isfinite(s.ey[i]))
            return i;
    return 0;  // the sum overflowed although every term is finite
}

void checkFinite(const LoopState& s, int t, const char* which) {
    const int bad = firstNonFinite(s);
    if (bad >= 0)
        throw NumericalError(t, std::string("the ") + which + " state of robot " + std::to_string(bad + 1) +
                                    " is not finite at t = " + std::to_string(t) +
                                    " (the gains or velocities are too large for this scenario)");
}

}  // namespace

namespace {

/// The loop of simulate() for either stepper (FormationController or FastStepper).
template <class Stepper>
void run(Stepper& stepper, const Scenario& scenario, const SimulationOptions& options, int steps,
         const std::vector<Vec2>& d1, const std::vector<SimulationObserver*>& observers) {
    LoopState state(scenario.robots);
    LoopState twin(options.twin ? scenario.robots : std::vector<RobotPose>{});
    StepInputs inputs, twinInputs;
    inputs.resize(scenario.robotCount());
    twinInputs.resize(options.twin ? scenario.robotCount() : 0);

    // The twin's u_i1 = ||v_i||_2 (a hypot per robot and step) only when an observer reads it.
    bool twinNorms = false;
    for (const SimulationObserver* o : observers) twinNorms = twinNorms || o->needsTwinNorms();

    Frame frame;
    frame.steps = steps;
    frame.state = &state;
    frame.twin = options.twin ? &twin : nullptr;
    for (int t = 0; t <= steps; ++t) {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw Cancelled();
        frame.t = t;
        const bool last = t == steps;
        if (!last) {
            stepper.computeInputs(state, d1[t], true, inputs);
            if (options.twin) {
                if constexpr (std::is_same_v<Stepper, FastStepper>)
                    stepper.computeInputs(twin, d1[t], false, twinInputs, twinNorms);
                else
                    stepper.computeInputs(twin, d1[t], false, twinInputs);
            }
        }
        frame.inputs = last ? nullptr : &inputs;
        frame.twinInputs = (last || !options.twin) ? nullptr : &twinInputs;
        for (SimulationObserver* o : observers) o->onFrame(frame);
        if (last) break;
        if constexpr (std::is_same_v<Stepper, FastStepper>) {
            if (!FastStepper::advance(state, inputs)) checkFinite(state, t + 1, "quantized");
            if (options.twin && !FastStepper::advance(twin, twinInputs)) checkFinite(twin, t + 1, "unquantized twin");
        } else {
            FormationController::advance(state, inputs);
            checkFinite(state, t + 1, "quantized");
            if (options.twin) {
                FormationController::advance(twin, twinInputs);
                checkFinite(twin, t + 1, "unquantized twin");
            }
        }
    }
}

/// One time step of the pipelined run: the states at t and their inputs.
struct Slot {
    int t = 0;
    LoopState state, twin;
    StepInputs inputs, twinInputs;
    bool quantizedFailed = false;  ///< state is not finite (found advancing t - 1)
    bool twinFailed = false;
};

/// The loop of run() as a pipeline of three serial stages over a ring of
/// slots: stage 1 advances the quantized system to t and computes its inputs
/// at t, stage 2 the same for the twin, stage 3 gives frame t to the
/// observers. Each stage sees t in order, so each stream does exactly the
/// operations of run() (the same results bit for bit, docs/architecture.md "Threads");
/// a non-finite state or a cancel is raised by stage 3 at the t where run()
/// raises it, after the same frames. The twin has its own stepper, whose
/// caches are its own (they never change a result).
void runConcurrently(FastStepper& stepper, FastStepper& twinStepper, const Scenario& scenario,
                     const SimulationOptions& options, int steps, const std::vector<Vec2>& d1,
                     const std::vector<SimulationObserver*>& observers) {
    constexpr int kSlots = 4;  // frames in flight: one per stage, and one to spare
    std::array<Slot, kSlots> ring;
    ring[0].state = LoopState(scenario.robots);
    if (options.twin) ring[0].twin = LoopState(scenario.robots);
    bool twinNorms = false;
    for (const SimulationObserver* o : observers) twinNorms = twinNorms || o->needsTwinNorms();

    int next = 0;
    bool stopped = false;  // stage 1 only
    std::atomic<bool> twinStopped{false};
    const auto advanceStage = [&](bool quantized) {
        return [&, quantized](Slot* s) -> Slot* {
            if (!quantized && (!options.twin || s->quantizedFailed)) return s;
            LoopState& state = quantized ? s->state : s->twin;
            StepInputs& inputs = quantized ? s->inputs : s->twinInputs;
            if (s->t > 0) {
                const Slot& prev = ring[(s->t - 1) % kSlots];
                state = quantized ? prev.state : prev.twin;
                if (!FastStepper::advance(state, quantized ? prev.inputs : prev.twinInputs)) {
                    (quantized ? s->quantizedFailed : s->twinFailed) = true;
                    return s;
                }
            }
            if (s->t < steps) {
                if (quantized)
                    stepper.computeInputs(state, d1[s->t], true, inputs);
                else
                    twinStepper.computeInputs(state, d1[s->t], false, inputs, twinNorms);
            }
            return s;
        };
    };
    const auto first = advanceStage(true);
    const auto second = advanceStage(false);
    tbb::parallel_pipeline(
        kSlots, tbb::make_filter<void, Slot*>(tbb::filter_mode::serial_in_order, [&](tbb::flow_control& fc) -> Slot* {
                    if (stopped || next > steps || twinStopped.load()) {
                        fc.stop();
                        return nullptr;
                    }
                    Slot* s = &ring[next % kSlots];
                    s->t = next++;
                    s->quantizedFailed = s->twinFailed = false;
                    first(s);
                    stopped = s->quantizedFailed;
                    return s;
                }) & tbb::make_filter<Slot*, Slot*>(tbb::filter_mode::serial_in_order, [&](Slot* s) {
                    second(s);
                    if (s->twinFailed) twinStopped.store(true);
                    return s;
                }) & tbb::make_filter<Slot*, void>(tbb::filter_mode::serial_in_order, [&](Slot* s) {
                    if (s->quantizedFailed) checkFinite(s->state, s->t, "quantized");
                    if (s->twinFailed) checkFinite(s->twin, s->t, "unquantized twin");
                    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw Cancelled();
                    const bool last = s->t == steps;
                    Frame frame;
                    frame.t = s->t;
                    frame.steps = steps;
                    frame.state = &s->state;
                    frame.twin = options.twin ? &s->twin : nullptr;
                    frame.inputs = last ? nullptr : &s->inputs;
                    frame.twinInputs = (last || !options.twin) ? nullptr : &s->twinInputs;
                    for (SimulationObserver* o : observers) o->onFrame(frame);
                }));
}

}  // namespace

void simulate(const Scenario& scenario, const SimulationOptions& options, std::vector<SimulationObserver*> observers) {
    // d_1(t) is evaluated once, by sampleLeaderVelocity below (the same errors
    // as validate() would give, for the horizon actually simulated).
    requireValid(scenario, false);
    const int steps = options.steps < 0 ? scenario.steps : options.steps;
    requireHorizonWithinLimits(scenario, steps);  // also for an override of scenario.steps
    std::vector<Vec2> sampled;
    if (options.leaderVelocity && options.leaderVelocity->size() != static_cast<std::size_t>(steps))
        throw InputError("leader_velocity", "the given samples of d_1(t) do not cover the horizon");
    if (!options.leaderVelocity) sampled = sampleLeaderVelocity(scenario.leaderVelocity, steps);
    const std::vector<Vec2>& d1 = options.leaderVelocity ? *options.leaderVelocity : sampled;
    // The fast stepper has kernels for the paper's rotation step pi/4 and the
    // laws with a ControlLaw::fastKernel only; anything else runs on the
    // reference controller (the same results by definition).
    if (options.reference || !FastStepper::supports(scenario)) {
        const FormationController controller(scenario);
        run(controller, scenario, options, steps, d1, observers);
    } else if (options.concurrent && scenario.robotCount() >= kConcurrentRobots &&
               tbb::this_task_arena::max_concurrency() > 1) {
        FastStepper stepper(scenario);
        FastStepper twinStepper(scenario);
        runConcurrently(stepper, twinStepper, scenario, options, steps, d1, observers);
    } else {
        FastStepper stepper(scenario);
        run(stepper, scenario, options, steps, d1, observers);
    }
}

}  // namespace formation
