// formation.Scenario, load, save: the scenario file (docs/scenario-format.md)
// as a Python object whose setters apply the file's rules (formation/rules.h,
// the ParameterSpecs of formation/laws.h) with the file's one-line messages.

#include "bindings.h"
#include "common.h"

#include "formation/analysis.h"
#include "formation/expression.h"
#include "formation/laws.h"
#include "formation/rules.h"
#include "formation/scenario_io.h"

#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace formation::python {

namespace {

void require(const std::string& path, const std::string& message) {
    if (!message.empty()) raiseValueError(path + ": " + message);
}

std::string item(const char* key, py::ssize_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }

/// `value` as a C-contiguous float64 array of shape (rows, cols) with rows
/// in 1..; ValueError naming `key` otherwise.
py::array_t<double, py::array::c_style> matrix(const py::handle& value, const char* key, py::ssize_t cols) {
    py::array_t<double, py::array::c_style> a;
    try {
        a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    } catch (const py::error_already_set&) {}
    if (!a)
        raiseValueError(std::string(key) + ": expected an array of numbers of shape (n, " + std::to_string(cols) + ")");
    if (a.ndim() != 2 || a.shape(1) != cols)
        raiseValueError(std::string(key) + ": expected shape (n, " + std::to_string(cols) + "), got " +
                        py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))
                            .cast<std::string>());
    return a;
}

py::array_t<double> robotsArray(const Scenario& sc) {
    py::array_t<double> a({static_cast<py::ssize_t>(sc.robots.size()), py::ssize_t{3}});
    auto m = a.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < m.shape(0); ++i) {
        const RobotPose& p = sc.robots[static_cast<std::size_t>(i)];
        m(i, 0) = p.x;
        m(i, 1) = p.y;
        m(i, 2) = p.theta;
    }
    a.attr("setflags")(py::arg("write") = false);  // a copy: writing into it would be lost, so it raises
    return a;
}

void setRobots(Scenario& sc, const py::handle& value) {
    const auto a = matrix(value, "robots", 3);
    require("robots", rules::robotCount(static_cast<std::size_t>(a.shape(0))));
    const auto m = a.unchecked<2>();
    static const char* names[3] = {"x", "y", "theta"};
    std::vector<RobotPose> robots(static_cast<std::size_t>(m.shape(0)));
    for (py::ssize_t i = 0; i < m.shape(0); ++i) {
        for (int c = 0; c < 3; ++c) require(item("robots", i) + "." + names[c], rules::coordinate(m(i, c)));
        robots[static_cast<std::size_t>(i)] = {m(i, 0), m(i, 1), m(i, 2)};
    }
    sc.robots = std::move(robots);
}

py::array_t<double> formationArray(const Scenario& sc) {
    py::array_t<double> a({static_cast<py::ssize_t>(sc.formation.size()), py::ssize_t{2}});
    auto m = a.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < m.shape(0); ++i) {
        m(i, 0) = sc.formation[static_cast<std::size_t>(i)].x;
        m(i, 1) = sc.formation[static_cast<std::size_t>(i)].y;
    }
    a.attr("setflags")(py::arg("write") = false);
    return a;
}

void setFormation(Scenario& sc, const py::handle& value) {
    const auto a = matrix(value, "formation", 2);
    require("formation", rules::formationCount(static_cast<std::size_t>(a.shape(0)), sc.robots.size()));
    const auto m = a.unchecked<2>();
    std::vector<Vec2> formation(static_cast<std::size_t>(m.shape(0)));
    for (py::ssize_t i = 0; i < m.shape(0); ++i) {
        for (int c = 0; c < 2; ++c)
            require(item("formation", i) + "[" + std::to_string(c) + "]", rules::coordinate(m(i, c)));
        formation[static_cast<std::size_t>(i)] = {m(i, 0), m(i, 1)};
    }
    sc.formation = std::move(formation);
}

py::list edgesList(const Scenario& sc) {
    py::list out;
    for (const Edge& e : sc.edges) out.append(py::make_tuple(e.from + 1, e.to + 1));
    return out;
}

std::string typeName(const py::handle& v) { return py::str(py::type::of(v).attr("__name__")).cast<std::string>(); }

/// An integer as the file reader takes it: anything operator.index() takes
/// (int, numpy integers) but bool.
long long integer(const py::handle& v, const std::string& path) {
    py::object index;
    if (!py::isinstance<py::bool_>(v)) {
        try {
            index = py::module_::import("operator").attr("index")(v);
        } catch (const py::error_already_set&) {}
    }
    if (!index) raiseValueError(path + ": expected an integer, got " + typeName(v));
    const long long r = PyLong_AsLongLong(index.ptr());
    if (r == -1 && PyErr_Occurred()) {
        PyErr_Clear();
        raiseValueError(path + ": integer out of range");
    }
    return r;
}

/// A number: int, float or anything float() takes but bool and str.
double number(const py::handle& v, const std::string& path) {
    if (!py::isinstance<py::bool_>(v) && !py::isinstance<py::str>(v) && !py::isinstance<py::bytes>(v)) {
        try {
            return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
        } catch (const py::error_already_set&) {}
    }
    raiseValueError(path + ": expected a number, got " + typeName(v));
}

void setEdges(Scenario& sc, const py::handle& value) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value))
        raiseValueError("edges: expected a list of (j, i) pairs (robot i observes robot j, 1-based)");
    require("edges", rules::edgeCount(static_cast<std::size_t>(py::len(seq))));
    std::vector<Edge> edges;
    edges.reserve(py::len(seq));
    const long long n = sc.robotCount();
    for (std::size_t e = 0; e < py::len(seq); ++e) {
        const std::string path = item("edges", static_cast<py::ssize_t>(e));
        const py::handle pair = seq[e];
        if (!py::isinstance<py::sequence>(pair) || py::isinstance<py::str>(pair) || py::len(pair) != 2)
            raiseValueError(path + ": expected (j, i) (robot i observes robot j)");
        const py::sequence p = py::reinterpret_borrow<py::sequence>(pair);
        const long long j = integer(p[0], item(path.c_str(), 0));
        const long long i = integer(p[1], item(path.c_str(), 1));
        require(path, rules::edgeEnds(j, i, n));
        edges.push_back({static_cast<int>(j - 1), static_cast<int>(i - 1)});
    }
    sc.edges = std::move(edges);
}

/// d_1(t) as the pair of expressions (x, y); the file's checks (length, compiles, finite for t = 0..N-1).
void setLeaderVelocity(Scenario& sc, const py::handle& value) {
    if (py::isinstance<py::str>(value) || !py::isinstance<py::sequence>(value) || py::len(value) != 2)
        raiseValueError("leader_velocity: expected a pair of expressions in t, e.g. (\"0.02\", \"0.03*sin(0.05*t)\")");
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    std::string text[2];
    static const char* names[2] = {"leader_velocity.x", "leader_velocity.y"};
    for (int c = 0; c < 2; ++c) {
        if (!py::isinstance<py::str>(seq[c]))
            raiseValueError(std::string(names[c]) + ": expected a string, got " + typeName(seq[c]));
        text[c] = seq[c].cast<std::string>();
        if (text[c].size() > static_cast<std::size_t>(Limits::kMaxExpressionLength))
            raiseValueError(std::string(names[c]) + ": longer than " + std::to_string(Limits::kMaxExpressionLength) +
                            " characters (" + std::to_string(text[c].size()) + ")");
        const std::string bad = checkExpression(names[c], text[c], sc.steps);
        if (!bad.empty()) raiseValueError(bad);
    }
    sc.leaderVelocity.x = text[0];  // a declared bound stays (checked when the scenario is used)
    sc.leaderVelocity.y = text[1];
}

/// leader_velocity.bound: None (not declared) or a number every sample of d_1 respects.
void setLeaderVelocityBound(Scenario& sc, const py::handle& value) {
    if (value.is_none()) {
        sc.leaderVelocity.bound.reset();
        return;
    }
    if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)))
        raiseValueError("leader_velocity.bound: expected a number or None, got " + typeName(value));
    const double b = value.cast<double>();
    if (!(std::isfinite(b) && b >= 0.0 && b <= Limits::kMaxMagnitude))
        raiseValueError("leader_velocity.bound: must be a finite number in [0, 1e9], got " + formatValue(b));
    LeaderVelocity v = sc.leaderVelocity;
    v.bound = b;
    const std::string bad = checkDeclaredBound(v, sc.steps);
    if (!bad.empty()) raiseValueError("leader_velocity.bound: " + bad);
    sc.leaderVelocity.bound = b;
}

std::string lawKeys() {
    std::string out;
    const auto laws = allLaws();
    for (std::size_t i = 0; i < laws.size(); ++i)
        out += std::string(i == 0 ? "" : i + 1 == laws.size() ? " or " : ", ") + "\"" + laws[i]->key() + "\"";
    return out;
}

void save(const Scenario& sc, const py::handle& path) {
    const std::string file = pathOf(path);
    const std::string text = toJson(sc);
    // Through a temporary file and a rename, like the CLI's outputs: a failed write leaves the old file.
    const std::string tmp = file + ".tmp" + std::to_string(::getpid());
    bool ok = false;
    {
        py::gil_scoped_release release;
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (out) {
            out << text;
            out.close();
            std::error_code ec;
            if (out) std::filesystem::rename(tmp, file, ec);
            ok = out && !ec;
        }
        if (!ok) std::remove(tmp.c_str());
    }
    if (!ok) {
        PyErr_SetString(PyExc_OSError, (cliMessage("cannot write", file)).c_str());
        throw py::error_already_set();
    }
}

}  // namespace

void bindScenario(py::module_& m) {
    py::class_<Scenario> cls(m, "Scenario", "A scenario (docs/scenario-format.md). Setters apply the file's rules.");
    cls.def(py::init([] { return paperExample(); }), "The paper's Fig. 7 example.")
        .def(py::init([](const py::handle& path) {
                 if (py::isinstance<Scenario>(path)) return path.cast<Scenario>();
                 return scenarioArg(path).scenario;
             }),
             py::arg("path"), "Reads the scenario file at path (or copies a Scenario).")
        .def_static(
            "from_json",
            [](const std::string& text) {
                LoadedScenario loaded = translated("", [&] { return parseScenario(text); });
                warnAll(loaded.warnings);
                return loaded.scenario;
            },
            py::arg("text"), "Parses scenario JSON text (the file format); ValueError names the field.")
        .def(
            "to_json", [](const Scenario& sc) { return toJson(sc); }, "The scenario file's JSON text.")
        .def_readwrite("name", &Scenario::name)
        .def_property(
            "law", [](const Scenario& sc) { return std::string(lawOf(sc.controller).key()); },
            [](Scenario& sc, const std::string& key) {
                const ControlLaw* law = findLaw(key);
                if (!law) raiseValueError("controller.law: unknown law \"" + key + "\" (expected " + lawKeys() + ")");
                sc.controller.law = law->id();
            },
            "The followers' law: \"proposed\" (9) or \"existing\" (5).")
        .def_property(
            "steps", [](const Scenario& sc) { return sc.steps; },
            [](Scenario& sc, const py::handle& v) {
                const long long steps = integer(v, "simulation.steps");
                require("simulation.steps", rules::steps(steps));
                sc.steps = static_cast<int>(steps);
            },
            "The horizon N (t = 0..N).")
        .def_property(
            "rotation_divisions", [](const Scenario& sc) { return sc.controller.rotationDivisions; },
            [](Scenario& sc, const py::handle& v) {
                const long long m = integer(v, "controller.rotation_divisions");
                require("controller.rotation_divisions", rules::rotationDivisions(m));
                sc.controller.rotationDivisions = static_cast<int>(m);
            },
            "m: the rotation step is pi/m (even, 2..1024; the paper's (8) is m = 4).")
        .def_property("robots", &robotsArray, &setRobots, "numpy (n, 3): x, y, theta of each robot (a copy).")
        .def_property("formation", &formationArray, &setFormation, "numpy (n, 2): the desired positions p_i (a copy).")
        .def_property("edges", &edgesList, &setEdges, "List of (j, i), 1-based: robot i observes robot j.")
        .def_property(
            "leader_velocity",
            [](const Scenario& sc) { return py::make_tuple(sc.leaderVelocity.x, sc.leaderVelocity.y); },
            &setLeaderVelocity, "d_1(t) of (9): the pair of expressions in t (x, y), muparser syntax.")
        .def_property(
            "leader_velocity_bound",
            [](const Scenario& sc) -> py::object {
                return sc.leaderVelocity.bound ? py::object(py::float_(*sc.leaderVelocity.bound)) : py::none();
            },
            &setLeaderVelocityBound,
            "leader_velocity.bound: a declared d-bar_1 (Lemma 1) every sample of d_1 respects, or None.")
        .def_property(
            "avoidance", [](const Scenario& sc) { return sc.avoidance.enabled; },
            [](Scenario& sc, const py::handle& v) {
                if (!py::isinstance<py::bool_>(v))
                    raiseValueError("collision_avoidance.enabled: expected true or false, got " + typeName(v));
                sc.avoidance.enabled = v.cast<bool>();
            },
            "Collision avoidance (10)-(11) on or off (collision_avoidance.enabled).")
        .def(py::self == py::self)
        .def("__repr__",
             [](const Scenario& sc) {
                 return "<formation.Scenario '" + sc.name + "': " + std::to_string(sc.robotCount()) + " robots, " +
                        std::to_string(sc.edges.size()) + " edges, law " + lawOf(sc.controller).key() + ", " +
                        std::to_string(sc.steps) + " steps>";
             })
        .def(py::pickle([](const Scenario& sc) { return toJson(sc); },
                        [](const std::string& text) { return parseScenario(text).scenario; }));
    // kappa, k, vbar, step, kappa_phi, radius: one property per ParameterSpec.
    for (const ParameterSpec* p : allParameters()) {
        cls.def_property(
            p->key, [p](const Scenario& sc) { return p->get(sc); },
            [p](Scenario& sc, const py::handle& v) {
                const double value = number(v, p->path);
                require(p->path, rules::positive(value));
                p->set(sc, value);
            },
            p->tooltip);
    }

    m.def(
        "load",
        [](const py::handle& path) {
            if (py::isinstance<Scenario>(path)) throw py::type_error("load: expected a file path, got a Scenario");
            return scenarioArg(path).scenario;
        },
        py::arg("path"), "Reads a scenario file; ValueError with formation-cli's message.");
    m.def("save", &save, py::arg("scenario"), py::arg("path"), "Writes the scenario file (atomically).");
}

}  // namespace formation::python
