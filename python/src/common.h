#pragma once
// What every binding of the module shares: a scenario given as a Scenario or a
// file path, errors as ValueError with the one-line message of formation-cli,
// warnings as Python warnings, and JSON text handed to json.loads.

#include "formation/error.h"
#include "formation/scenario.h"

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace formation::python {

namespace py = pybind11;

/// A scenario argument: a formation.Scenario or a path (str or os.PathLike)
/// of a scenario file, read like `formation-cli` reads it (its warnings become
/// Python warnings). `file` is the path, empty for a Scenario object.
struct ScenarioArg {
    Scenario scenario;
    std::string file;
};
ScenarioArg scenarioArg(const py::handle& value);

/// The message formation-cli prints after "error: " for `what`: prefixed with
/// `file` unless it starts with it already (a file's own errors do), made one
/// printable line.
std::string cliMessage(const std::string& what, const std::string& file);

/// Runs f() and turns InputError / NumericalError into ValueError with
/// cliMessage(e.what(), file). Call it with the GIL held.
/// Throws ValueError with `message` as it is (made one printable line).
[[noreturn]] void raiseValueError(const std::string& message);

template <class F>
auto translated(const std::string& file, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError& e) {
        raiseValueError(cliMessage(e.what(), file));
    } catch (const NumericalError& e) {
        raiseValueError(cliMessage(e.what(), file));
    }
}

/// warnings.warn(text) (made one printable line).
void warn(const std::string& text);
void warnAll(const std::vector<std::string>& warnings);

/// json.loads(text).
py::object jsonLoads(const std::string& text);

/// The path a str or os.PathLike names; throws TypeError for anything else.
std::string pathOf(const py::handle& value);

}  // namespace formation::python
