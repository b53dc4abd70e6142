// formation.Simulation: the closed loop one step at a time, for a
// desired-velocity law of the caller's own on the project's K_i1-K_i3 (6)-(8)
// and robot model (1). It uses the reference FormationController, whose runs
// equal simulate()'s bit for bit (tests/fastpath), so stepping with
// desired_velocity() reproduces formation.simulate().

#include "bindings.h"
#include "common.h"

#include "formation/controller.h"
#include "formation/expression.h"

#include <pybind11/numpy.h>

#include <cmath>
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
    const LoopState& state() const { return state_; }
    std::mutex& mutex() { return mutex_; }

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

/// A read-only numpy view of v, kept alive by `owner`.
py::array view(const std::vector<double>& v, const py::handle& owner) {
    py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size())}, {sizeof(double)}, v.data(), owner);
    a.attr("setflags")(py::arg("write") = false);
    return a;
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
            "x", [](py::object self) { return view(self.cast<Simulation&>().state().x, self); },
            "numpy (n,) read-only view of x_i1(t)")
        .def_property_readonly(
            "y", [](py::object self) { return view(self.cast<Simulation&>().state().y, self); },
            "numpy (n,) read-only view of x_i2(t)")
        .def_property_readonly(
            "theta", [](py::object self) { return view(self.cast<Simulation&>().state().theta, self); },
            "numpy (n,) read-only view of theta_i(t)")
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
