#pragma once
// What the formation-cli verbs share: argument parsing, one-line messages,
// reading inputs and writing outputs atomically.

#include "formation/scenario_io.h"

#include <charconv>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cli {

/// A bad command line: printed as "error: VERB: message", exit 2.
struct BadArgument : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// `s` on one line: control characters escaped as \xNN.
std::string oneLine(const std::string& s);

/// `text` as a number of type T in [lo, hi]; BadArgument naming `flag` otherwise.
template <class T>
T parseNumber(const std::string& flag, const std::string& text, T lo, T hi) {
    T v{};
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty())
        throw BadArgument(flag + ": expected a number, got '" + text + "'");
    if (!(v >= lo && v <= hi)) {
        std::ostringstream range;
        range << lo << ".." << hi;
        throw BadArgument(flag + ": must be in " + range.str() + ", got " + text);
    }
    return v;
}

/// "I/K" with 1 <= I <= K: sets index (0-based) and count.
void parseShard(const std::string& text, int& index, int& count);

/// An argument that is not an option: the scenario FILE (once) or, after
/// --merge, a shard file; BadArgument for an unknown option or a second FILE.
void takePositional(const std::string& arg, bool merging, std::vector<std::string>& merge, std::string& file);

/// Runs `parse`; a BadArgument becomes one line "error: VERB: message" on
/// stderr and false (the caller exits with 2).
bool parseArguments(const char* verb, const std::function<void()>& parse);

/// loadScenarioFile() with its warnings printed on stderr.
formation::LoadedScenario loadWithWarnings(const std::string& file);

/// Runs `body`; an InputError or NumericalError becomes one line "error: WHERE:
/// what" on stderr (without WHERE when the message already starts with it or
/// with an option, or when `named`) and exit status 2. `where` is read when the
/// error is caught, so the body may move it along (e.g. from file to file).
int guarded(const std::string& where, const std::function<int()>& body, bool named = false);

/// The whole file (a regular file within Limits::kMaxFileBytes); InputError naming it.
std::string readFile(const std::string& name);

/// Writes `text` to `name` through a temporary file in the same directory and
/// a rename: false (and the previous file untouched) when that fails.
bool writeAtomically(const std::string& name, const std::string& text);

}  // namespace cli
