// formation.Simulation: the closed loop one step at a time, for a
// desired-velocity law of the caller's own on the project's K_i1-K_i3 (6)-(8)
// and robot model (1). It uses the reference FormationController, whose runs
// equal simulate()'s bit for bit (tests/fastpath), so stepping with
// desired_velocity() reproduces formation.simulate().

#include "bindings.h"
#include "common.h"

#include "formation/controller.h"
#include "formation/expression.h"
#include "formation/scenario_io.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

namespace formation::python {

namespace {

class Simulation {
public:
    Simulation(const Scenario& sc, bool quantized)
        : quantized_(quantized), scenario_(validated(sc)), controller_(sc), state_(sc.robots), saved_(sc.robots),
          d1_(sampleLeaderVelocity(sc.leaderVelocity, sc.steps)) {
        inputs_.resize(sc.robotCount());
    }

    int n() const { return state_.size(); }
    int t() const { return t_; }
    int steps() const { return scenario_.steps; }
    bool quantized() const { return quantized_; }
    const Scenario& scenario() const { return scenario_; }
    const LoopState& state() const { return state_; }
    std::mutex& mutex() { return mutex_; }

    /// The whole state of the loop for pickling: t, then the seven vectors of
    /// LoopState (robot (1) and the controller memory xi_i0, xi_i1 of (6), (9)).
    std::vector<const std::vector<double>*> vectors() const {
        return {&state_.x, &state_.y, &state_.theta, &state_.yx, &state_.yy, &state_.ex, &state_.ey};
    }
    /// Restores what vectors() gave (each of n values) at time t.
    void restoreState(int t, const std::vector<std::vector<double>>& v) {
        std::vector<double>* to[] = {&state_.x,  &state_.y,  &state_.theta, &state_.yx,
                                     &state_.yy, &state_.ex, &state_.ey};
        for (std::size_t k = 0; k < 7; ++k) *to[k] = v[k];
        saved_ = state_;
        t_ = t;
    }

    /// u-tilde(t) of the scenario's law into ux, uy (n each).
    void desiredVelocity(double* out) {
        if (t_ >= scenario_.steps)
            throw InputError("desired_velocity", "t = " + std::to_string(t_) +
                                                     " is past the horizon: d_1(t) is sampled for t = 0.." +
                                                     std::to_string(scenario_.steps - 1) + " (simulation.steps)");
        controller_.desiredVelocity(state_, d1_[static_cast<std::size_t>(t_)], inputs_);
        for (int i = 0; i < n(); ++i) {
            out[2 * i] = inputs_.ux[i];
            out[2 * i + 1] = inputs_.uy[i];
        }
    }

    /// K_i1-K_i3 and (1) for u-tilde = u (n x 2, row-major, finite); the inputs into out (n x 3).
    void step(const double* u, double* out) {
        for (int i = 0; i < n(); ++i) {
            inputs_.ux[i] = u[2 * i];
            inputs_.uy[i] = u[2 * i + 1];
        }
        controller_.discreteInputs(state_, quantized_, inputs_);
        saved_ = state_;  // same sizes: no allocation, and the views keep their buffers
        FormationController::advance(state_, inputs_);
        for (int i = 0; i < n(); ++i) {
            if (!std::isfinite(state_.x[i]) || !std::isfinite(state_.y[i]) || !std::isfinite(state_.ex[i]) ||
                !std::isfinite(state_.ey[i])) {
                restore();
                throw NumericalError(t_ + 1, "the state of robot " + std::to_string(i + 1) +
                                                 " would not be finite at t = " + std::to_string(t_ + 1) +
                                                 " (the state is unchanged)");
            }
        }
        for (int i = 0; i < n(); ++i) {
            out[3 * i] = inputs_.u1[i];
            out[3 * i + 1] = inputs_.u2[i];
            out[3 * i + 2] = inputs_.u3[i];
        }
        ++t_;
    }

private:
    /// The checks of simulate() before a run (InputError).
    static const Scenario& validated(const Scenario& sc) {
        requireValid(sc, false);
        requireHorizonWithinLimits(sc, sc.steps);
        return sc;
    }

    void restore() {
        std::copy(saved_.x.begin(), saved_.x.end(), state_.x.begin());
        std::copy(saved_.y.begin(), saved_.y.end(), state_.y.begin());
        std::copy(saved_.theta.begin(), saved_.theta.end(), state_.theta.begin());
        std::copy(saved_.yx.begin(), saved_.yx.end(), state_.yx.begin());
        std::copy(saved_.yy.begin(), saved_.yy.end(), state_.yy.begin());
        std::copy(saved_.ex.begin(), saved_.ex.end(), state_.ex.begin());
        std::copy(saved_.ey.begin(), saved_.ey.end(), state_.ey.begin());
    }

    bool quantized_;  ///< false: the unquantized twin of Sect. 4 (g = v)
    Scenario scenario_;
    FormationController controller_;
    LoopState state_, saved_;
    StepInputs inputs_;
    std::vector<Vec2> d1_;
    int t_ = 0;
    std::mutex mutex_;  ///< one step at a time (the GIL is released inside)
};

/// A read-only numpy copy of v: the state at this t, unchanged by later steps.
py::array snapshot(const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()), v.data());
    a.attr("setflags")(py::arg("write") = false);
    return a;
}

/// A read-only (n, 2) copy of the pairs (a_i, b_i).
py::array pairs(const std::vector<double>& a, const std::vector<double>& b) {
    py::array_t<double> out({static_cast<py::ssize_t>(a.size()), py::ssize_t{2}});
    double* o = out.mutable_data();
    for (std::size_t i = 0; i < a.size(); ++i) {
        o[2 * i] = a[i];
        o[2 * i + 1] = b[i];
    }
    out.attr("setflags")(py::arg("write") = false);
    return out;
}

/// The pickled state: (scenario JSON, quantized, t, [7 x bytes of n doubles]); the doubles travel as their bytes.
py::tuple pickleState(Simulation& sim) {
    std::lock_guard<std::mutex> lock(sim.mutex());
    py::list vectors;
    for (const std::vector<double>* v : sim.vectors())
        vectors.append(py::bytes(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(double)));
    return py::make_tuple(toJson(sim.scenario()), sim.quantized(), sim.t(), vectors);
}

Simulation* unpickleState(const py::tuple& state) {
    if (state.size() != 4) raiseValueError("Simulation: not a pickled Simulation state");
    const LoadedScenario loaded = translated("", [&] { return parseScenario(state[0].cast<std::string>()); });
    auto sim = translated("", [&] { return std::make_unique<Simulation>(loaded.scenario, state[1].cast<bool>()); });
    const auto list = state[3].cast<py::list>();
    if (list.size() != 7) raiseValueError("Simulation: not a pickled Simulation state");
    std::vector<std::vector<double>> v(7);
    for (std::size_t k = 0; k < 7; ++k) {
        const std::string bytes = list[k].cast<std::string>();
        if (bytes.size() != static_cast<std::size_t>(sim->n()) * sizeof(double))
            raiseValueError("Simulation: not a pickled Simulation state");
        v[k].resize(static_cast<std::size_t>(sim->n()));
        std::memcpy(v[k].data(), bytes.data(), bytes.size());
    }
    sim->restoreState(state[2].cast<int>(), v);
    return sim.release();
}

std::string shapeText(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

void bindSimulation(py::module_& m) {
    py::class_<Simulation>(m, "Simulation",
                           "The closed loop of a scenario one step at a time (state at t = 0 on construction).")
        .def(py::init([](const py::handle& scenario, bool quantized) {
                 const ScenarioArg arg = scenarioArg(scenario);
                 return translated(arg.file, [&] { return new Simulation(arg.scenario, quantized); });
             }),
             py::arg("scenario"), py::arg("quantized") = true,
             "quantized=False steps the unquantized twin x*(t) (g = v, u1 = ||v||_2, u2 = u3 = 0) instead.")
        .def_property_readonly(
            "x", [](const Simulation& sim) { return snapshot(sim.state().x); },
            "numpy (n,) x_i1(t): a read-only copy (later steps do not change it)")
        .def_property_readonly(
            "y", [](const Simulation& sim) { return snapshot(sim.state().y); }, "numpy (n,) x_i2(t): a read-only copy")
        .def_property_readonly(
            "theta", [](const Simulation& sim) { return snapshot(sim.state().theta); },
            "numpy (n,) theta_i(t): a read-only copy")
        .def_property_readonly(
            "xi0", [](const Simulation& sim) { return pairs(sim.state().yx, sim.state().yy); },
            "numpy (n, 2) the controller memory xi_i0(t) = y_i(t) of (9): a read-only copy")
        .def_property_readonly(
            "xi1", [](const Simulation& sim) { return pairs(sim.state().ex, sim.state().ey); },
            "numpy (n, 2) the controller memory xi_i1(t) of (6): a read-only copy")
        .def_property_readonly("quantized", &Simulation::quantized)
        .def(py::pickle(&pickleState, &unpickleState))
        .def_property_readonly("t", &Simulation::t)
        .def_property_readonly("steps", &Simulation::steps, "The scenario's horizon N (desired_velocity for t < N).")
        .def(
            "desired_velocity",
            [](Simulation& sim) {
                py::array_t<double> u({static_cast<py::ssize_t>(sim.n()), py::ssize_t{2}});
                double* out = u.mutable_data();
                translated("", [&] {
                    py::gil_scoped_release release;
                    std::lock_guard<std::mutex> lock(sim.mutex());
                    sim.desiredVelocity(out);
                });
                return u;
            },
            "numpy (n, 2): u-tilde(t) of the scenario's law, (9) or (5), with the avoidance term (11) when on.")
        .def(
            "step",
            [](Simulation& sim, const py::handle& value) {
                py::array_t<double, py::array::c_style> u;
                try {
                    u = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
                } catch (const py::error_already_set&) {}
                if (!u) raiseValueError("step: u must be an array of numbers of shape (n, 2)");
                if (u.ndim() != 2 || u.shape(0) != sim.n() || u.shape(1) != 2)
                    raiseValueError("step: u must have shape (" + std::to_string(sim.n()) + ", 2), got " +
                                    shapeText(u));
                const double* p = u.data();
                for (py::ssize_t k = 0; k < u.size(); ++k)
                    if (!std::isfinite(p[k]))
                        raiseValueError("step: u[" + std::to_string(k / 2) + ", " + std::to_string(k % 2) +
                                        "] (robot " + std::to_string(k / 2 + 1) + ") is not finite");
                py::array_t<double> out({static_cast<py::ssize_t>(sim.n()), py::ssize_t{3}});
                double* o = out.mutable_data();
                translated("", [&] {
                    py::gil_scoped_release release;
                    std::lock_guard<std::mutex> lock(sim.mutex());
                    sim.step(p, o);
                });
                return out;
            },
            py::arg("u"),
            "Applies K_i1-K_i3 (6)-(8) and model (1) to u-tilde = u (n, 2); returns the inputs (n, 3): u1, u2, u3.");
}

}  // namespace formation::python
