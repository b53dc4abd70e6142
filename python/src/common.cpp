#include "common.h"

#include "formation/printable.h"
#include "formation/scenario_io.h"

namespace formation::python {

std::string pathOf(const py::handle& value) {
    const py::object os = py::module_::import("os");
    if (!py::isinstance<py::str>(value) && !py::isinstance<py::bytes>(value) &&
        !py::isinstance(value, os.attr("PathLike")))
        throw py::type_error("expected a formation.Scenario or a file path (str, bytes or os.PathLike), got " +
                             py::str(py::type::of(value).attr("__name__")).cast<std::string>());
    return os.attr("fsencode")(value).cast<std::string>();  // the bytes, as the CLI gets them
}

ScenarioArg scenarioArg(const py::handle& value) {
    if (py::isinstance<Scenario>(value)) return {value.cast<const Scenario&>(), {}};
    ScenarioArg arg;
    arg.file = pathOf(value);
    LoadedScenario loaded = translated(arg.file, [&] {
        py::gil_scoped_release release;
        return loadScenarioFile(arg.file);
    });
    warnAll(loaded.warnings);
    arg.scenario = std::move(loaded.scenario);
    return arg;
}

std::string cliMessage(const std::string& what, const std::string& file) {
    if (file.empty() || what.rfind(file, 0) == 0) return what;
    return file + ": " + what;
}

void raiseValueError(const std::string& message) { throw py::value_error(printableLine(message)); }

void warn(const std::string& text) {
    py::module_::import("warnings")
        .attr("warn")(printableLine(text), py::module_::import("builtins").attr("UserWarning"), 2);
}

void warnAll(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) warn(w);
}

py::object jsonLoads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace formation::python
