// simulate() with its streams running concurrently (SimulationOptions::
// concurrent, docs/architecture.md "Threads") against the same run on one
// thread: every frame equal bit for bit, an observer's exception raised after
// the same frames, and a cancel raised by an observer honoured at the same t.

#include "formation/error.h"
#include "formation/generate.h"
#include "formation/simulator.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace formation;

namespace {

/// Every value of every frame, in order, as a flat list.
class Recorder : public SimulationObserver {
public:
    std::vector<double> values;
    std::vector<int> times;
    int cancelAt = -1;  ///< raise `cancel` while seeing this t
    int throwAt = -1;  ///< throw (as a writer whose disk is full) while seeing this t
    std::atomic<bool> cancel{false};

    void onFrame(const Frame& f) override {
        times.push_back(f.t);
        add(*f.state);
        if (f.twin) add(*f.twin);
        if (f.inputs) add(*f.inputs);
        if (f.twinInputs) add(*f.twinInputs);
        if (f.t == cancelAt) cancel.store(true);
        if (f.t == throwAt) throw std::runtime_error("observer failed at t = " + std::to_string(f.t));
    }

private:
    void add(const LoopState& s) {
        for (const auto* v : {&s.x, &s.y, &s.theta, &s.yx, &s.yy, &s.ex, &s.ey})
            values.insert(values.end(), v->begin(), v->end());
    }
    void add(const StepInputs& in) {
        for (const auto* v : {&in.ux, &in.uy, &in.vx, &in.vy, &in.u1, &in.u2, &in.gx, &in.gy})
            values.insert(values.end(), v->begin(), v->end());
        for (std::size_t i = 0; i < in.u3.size(); ++i) values.push_back(in.u3[i] + 16.0 * in.sat[i]);
    }
};

struct Outcome {
    std::vector<double> values;
    std::vector<int> times;
    std::string error;  ///< the exception's what(), or "cancelled"
};

Outcome runOnce(const Scenario& sc, bool concurrent, bool twin, int steps, int cancelAt = -1, int throwAt = -1) {
    Recorder rec;
    rec.cancelAt = cancelAt;
    rec.throwAt = throwAt;
    SimulationOptions so;
    so.steps = steps;
    so.twin = twin;
    so.concurrent = concurrent;
    so.cancel = &rec.cancel;
    Outcome r;
    tbb::task_arena arena(2);  // two threads even on a one-core machine
    arena.execute([&] {
        try {
            simulate(sc, so, {&rec});
        } catch (const Cancelled&) {
            r.error = "cancelled";
        } catch (const NumericalError& e) {
            r.error = e.what();
        } catch (const std::runtime_error& e) {
            r.error = e.what();
        }
    });
    r.values = std::move(rec.values);
    r.times = std::move(rec.times);
    return r;
}

Scenario generated(int robots, unsigned long long seed) {
    GenerateOptions g;
    g.robots = robots;
    g.seed = seed;
    return generateScenario(g);
}

void expectSame(const Scenario& sc, bool twin, int steps, int cancelAt = -1, int throwAt = -1) {
    const Outcome serial = runOnce(sc, false, twin, steps, cancelAt, throwAt);
    const Outcome concurrent = runOnce(sc, true, twin, steps, cancelAt, throwAt);
    ASSERT_EQ(serial.times, concurrent.times);
    ASSERT_EQ(serial.error, concurrent.error);
    ASSERT_EQ(serial.values.size(), concurrent.values.size());
    // Bit for bit (NaN-aware: the twin's u1 is NaN when no observer reads it).
    for (std::size_t i = 0; i < serial.values.size(); ++i) {
        const double a = serial.values[i], b = concurrent.values[i];
        ASSERT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << "value " << i << ": " << a << " vs " << b;
    }
}

}  // namespace

TEST(ConcurrentSimulate, SameFramesAsOneThreadBothLaws) {
    for (const Law law : {Law::Proposed, Law::Existing}) {
        Scenario sc = generated(kConcurrentRobots + 88, 3);
        sc.controller.law = law;
        expectSame(sc, true, 150);
    }
}

TEST(ConcurrentSimulate, SameFramesWithAvoidanceAndWithoutTwin) {
    Scenario sc = generated(kConcurrentRobots, 5);
    sc.avoidance.enabled = true;
    sc.avoidance.radius = 0.45;
    sc.avoidance.kappaPhi = 0.02;
    expectSame(sc, true, 120);
    expectSame(sc, false, 120);
}

TEST(ConcurrentSimulate, AnObserversExceptionStopsTheRunAfterTheSameFrames) {
    // As a CSV or HDF5 writer whose disk fills up: the exception reaches the
    // caller after the frames before it, and no frame after it is delivered.
    const Scenario sc = generated(kConcurrentRobots, 7);
    const Outcome serial = runOnce(sc, false, true, 200, -1, 53);
    ASSERT_EQ(serial.error, "observer failed at t = 53");
    ASSERT_EQ(serial.times.back(), 53);
    expectSame(sc, true, 200, -1, 53);
}

TEST(ConcurrentSimulate, ACancelFromAnObserverStopsAtTheSameStep) {
    const Scenario sc = generated(kConcurrentRobots, 9);
    const Outcome serial = runOnce(sc, false, true, 200, 37);
    ASSERT_EQ(serial.error, "cancelled");
    ASSERT_EQ(serial.times.back(), 37);
    expectSame(sc, true, 200, 37);
}

TEST(ConcurrentSimulate, SmallRunsAndOneThreadTakeTheSerialLoop) {
    // Below the size the two paths are one path; the equality still holds.
    expectSame(generated(40, 11), true, 60);
}
