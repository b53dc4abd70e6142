#include "common.h"

#include "formation/printable.h"
#include "formation/scenario_io.h"

#include <cerrno>
#include <memory>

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
        try {
            py::gil_scoped_release release;
            return loadScenarioFile(arg.file);
        } catch (const InputError& e) {
            if (e.message() == "cannot open the file: it does not exist")
                raiseFileNotFound(cliMessage(e.what(), arg.file));
            throw;
        }
    });
    warnAll(loaded.warnings);
    arg.scenario = std::move(loaded.scenario);
    return arg;
}

std::string cliMessage(const std::string& what, const std::string& file) {
    if (file.empty() || what.rfind(file, 0) == 0) return what;
    return file + ": " + what;
}

namespace {
PyObject* fileNotFound = nullptr;  // the module's ScenarioFileNotFoundError (lives as long as the module)
}

void registerExceptions(py::module_& m) {
    const py::tuple bases = py::make_tuple(py::handle(PyExc_FileNotFoundError), py::handle(PyExc_ValueError));
    fileNotFound = PyErr_NewExceptionWithDoc(
        "formation._formation.ScenarioFileNotFoundError",
        "A scenario file that does not exist: a FileNotFoundError (errno ENOENT) and, as before, a ValueError.",
        bases.ptr(), nullptr);
    if (!fileNotFound) throw py::error_already_set();
    m.add_object("ScenarioFileNotFoundError", py::handle(fileNotFound));
}

void raiseFileNotFound(const std::string& message) {
    const py::object error = py::reinterpret_borrow<py::object>(fileNotFound)(printableLine(message));
    error.attr("errno") = ENOENT;
    PyErr_SetObject(fileNotFound, error.ptr());
    throw py::error_already_set();
}

void raiseValueError(const std::string& message) { throw py::value_error(printableLine(message)); }

void warn(const std::string& text) {
    py::module_::import("warnings")
        .attr("warn")(printableLine(text), py::module_::import("builtins").attr("UserWarning"), 2);
}

void warnAll(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) warn(w);
}

std::function<void()> progressPoll(const py::object& progress, std::function<std::pair<long long, long long>()> done) {
    if (progress.is_none()) return {};
    auto last = std::make_shared<std::pair<long long, long long>>(-1, -1);
    return [progress, done = std::move(done), last] {
        const auto now = done();
        if (now == *last) return;
        *last = now;
        progress(now.first, now.second);
    };
}

py::object jsonLoads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace formation::python
