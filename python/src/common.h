#pragma once
// What every binding of the module shares: a scenario given as a Scenario or a
// file path, errors as ValueError with the one-line message of formation-cli,
// warnings as Python warnings, and JSON text handed to json.loads.

#include "formation/error.h"
#include "formation/scenario.h"

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <optional>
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
/// Adds ScenarioFileNotFoundError (a FileNotFoundError that is also a
/// ValueError, as a missing file was before) to the module.
void registerExceptions(py::module_& m);
/// Raises ScenarioFileNotFoundError(message) with errno ENOENT.
[[noreturn]] void raiseFileNotFound(const std::string& message);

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

/// How often interruptible() looks for Ctrl-C and calls the progress callback.
inline constexpr std::chrono::milliseconds kPollInterval{20};

/// Runs f() (which must not touch Python) on a helper thread while the
/// calling thread, which holds the GIL only between waits of kPollInterval,
/// checks for a signal (PyErr_CheckSignals: Ctrl-C raises KeyboardInterrupt
/// there, in the main thread) and calls poll() (the progress callback; its
/// exception stops the run the same way). Either sets `cancel`, which the
/// core's loops read, waits for f to stop (it throws Cancelled) and raises
/// the Python exception. f's own exceptions (InputError, ...) propagate.
/// Call it with the GIL held; poll() runs with the GIL held, in this thread.
template <class F>
auto interruptible(std::atomic<bool>& cancel, const std::function<void()>& poll, F&& f) -> decltype(f()) {
    auto done = std::async(std::launch::async, std::forward<F>(f));
    std::optional<py::error_already_set> error;
    for (;;) {
        std::future_status status;
        {
            py::gil_scoped_release release;
            status = done.wait_for(kPollInterval);
        }
        if (status == std::future_status::ready) break;
        if (error) continue;
        if (PyErr_CheckSignals() != 0) {
            error.emplace();
        } else if (poll) {
            try {
                poll();
            } catch (py::error_already_set& e) {
                error.emplace(std::move(e));
            }
        }
        if (error) cancel = true;
    }
    if (error) {
        try {
            done.get();  // Cancelled, or the result of a run that ended just then
        } catch (...) {}
        throw *error;
    }
    if (poll) poll();
    return done.get();
}

/// A progress callback `progress(done, total)` (None: none) polled from `done`.
std::function<void()> progressPoll(const py::object& progress, std::function<std::pair<long long, long long>()> done);

/// warnings.warn(text) (made one printable line).
void warn(const std::string& text);
void warnAll(const std::vector<std::string>& warnings);

/// json.loads(text).
py::object jsonLoads(const std::string& text);

/// The path a str or os.PathLike names; throws TypeError for anything else.
std::string pathOf(const py::handle& value);

}  // namespace formation::python
