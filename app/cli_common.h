#pragma once
// What the formation-cli verbs share besides the verb table (cli_verbs.h):
// one-line messages, reading inputs and writing outputs atomically.

#include "cli_verbs.h"

#include "formation/provenance.h"
#include "formation/scenario_io.h"

#include <functional>
#include <string>
#include <vector>

namespace cli {

/// `s` on one line: control characters and bytes that are not UTF-8 escaped as \xNN.
std::string oneLine(const std::string& s);

/// loadScenarioFile() with its warnings printed on stderr.
formation::LoadedScenario loadWithWarnings(const std::string& file);

/// Runs `body`; an InputError or NumericalError becomes one line "error: WHERE:
/// what" on stderr (without WHERE when the message already starts with it or
/// with an option, or when `named`) and exit status 2. `where` is read when the
/// error is caught, so the body may move it along (e.g. from file to file).
int guarded(const std::string& where, const std::function<int()>& body, bool named = false);

/// The whole file (a regular file within Limits::kMaxFileBytes); InputError naming it.
std::string readFile(const std::string& name);

/// Writes `text` to `name` through an AtomicFile (formation/atomic_file.h):
/// false (and the previous file untouched) when that fails.
bool writeAtomically(const std::string& name, const std::string& text);

/// The provenance of this run of `scenario` (docs/cli.md, "Provenance"): the
/// command line of `in`, `threads` (0: the cores of the machine), `seed`.
formation::Provenance provenance(const Args& in, const formation::Scenario& scenario, int threads,
                                 std::optional<std::uint64_t> seed = std::nullopt);

/// The provenance of a merge of the shards `named` (file name, text): each must
/// have one, written by this version and commit, and all of one scenario;
/// InputError naming the first shard that does not. The result carries the
/// first shard's provenance.
formation::Provenance mergedProvenance(const Args& in, const std::vector<std::pair<std::string, std::string>>& named,
                                       int threads, std::optional<std::uint64_t> seed);

}  // namespace cli
