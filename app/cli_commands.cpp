// formation-cli commands: the inputs of (8) a robot is given each step, with a
// plain reading of each under model (1) (docs/cli.md, `commands`).
//   formation-cli commands FILE (--csv OUT | --json OUT)... [--steps N]
// OUT may be - for standard output (one of them). Each file is written to a
// AtomicFile (formation/atomic_file.h), made OUT once complete. Exit 2 with one line for bad
// arguments or input, 1 when an output cannot be written.

#include "cli_common.h"

#include "formation/atomic_file.h"
#include "formation/commands.h"
#include "formation/error.h"
#include "formation/scenario_io.h"

#include <fstream>
#include <iostream>
#include <optional>
#include <string>

namespace {

using namespace formation;
using cli::BadArgument;
using cli::oneLine;

struct Args {
    std::string file;
    std::optional<std::string> csv, json;
    int steps = -1;
};

Args parse(const cli::Args& in) {
    Args a;
    a.file = in.file();
    a.csv = in.text("--csv");
    a.json = in.text("--json");
    if (const auto steps = in.integer("--steps")) a.steps = static_cast<int>(*steps);
    if (a.file.empty()) throw BadArgument("missing scenario FILE");
    if (!a.csv && !a.json) throw BadArgument("needs --csv OUT or --json OUT (- for standard output)");
    if (a.csv && a.json && *a.csv == *a.json)
        throw BadArgument("--csv and --json name the same output '" + *a.csv + "'");
    if ((a.csv && a.csv->empty()) || (a.json && a.json->empty())) throw BadArgument("an output name is empty");
    return a;
}

/// An output: standard output, or an AtomicFile made OUT once complete.
struct Output {
    std::string name;
    std::optional<AtomicFile> tmp;
    std::ofstream file;
    std::ostream* stream = nullptr;

    explicit Output(const std::string& n) : name(n) {
        if (name == "-") {
            stream = &std::cout;
            return;
        }
        tmp.emplace(name);
        if (tmp->ok()) file.open(tmp->writePath(), std::ios::binary | std::ios::trunc);
        stream = &file;
    }
    bool opened() const { return name == "-" || file.is_open(); }
    /// Closes and commits; false (and the previous OUT untouched) when writing failed.
    bool commit() {
        if (name == "-") return static_cast<bool>(std::cout.flush());
        file.close();
        return file && tmp->commit().empty();
    }
};

int runCommands(const cli::Args& in) {
    const Args a = parse(in);
    try {
        const LoadedScenario loaded = loadScenarioFile(a.file);
        for (const std::string& w : loaded.warnings) std::cerr << "warning: " << oneLine(w) << "\n";
        if (a.steps > 0) {
            try {
                requireHorizonWithinLimits(loaded.scenario, a.steps);
            } catch (const InputError& e) {
                throw InputError("--steps " + std::to_string(a.steps), e.message());
            }
        }
        if (in.check) return cli::checked();
        std::optional<Output> csv, json;
        for (auto [name, out] : {std::pair{&a.csv, &csv}, std::pair{&a.json, &json}}) {
            if (!*name) continue;
            out->emplace(**name);
            if (!(*out)->opened()) {
                std::cerr << "error: " << oneLine(**name) << ": cannot open for writing\n";
                return 1;
            }
        }
        writeCommands(loaded.scenario, a.steps, csv ? csv->stream : nullptr, json ? json->stream : nullptr);
        for (std::optional<Output>* out : {&csv, &json}) {
            if (*out && !(*out)->commit()) {
                std::cerr << "error: " << oneLine((*out)->name)
                          << ": writing failed (disk full?); the previous file is unchanged\n";
                return 1;
            }
        }
        return 0;
    } catch (const InputError& e) {
        const std::string what = e.what();
        std::cerr << "error: "
                  << oneLine(what.rfind(a.file, 0) == 0 || what.rfind("--", 0) == 0 ? what : a.file + ": " + what)
                  << "\n";
    } catch (const NumericalError& e) {
        std::cerr << "error: " << oneLine(a.file + ": " + e.what()) << "\n";
    }
    return 2;
}

}  // namespace

const cli::Verb& commandsVerb() {
    static const cli::Verb verb{
        "commands",
        {"commands FILE (--csv OUT | --json OUT)... [--steps N]"},
        "The inputs of (8) each robot is given each step, with a plain reading of each under model (1) "
        "(docs/cli.md). OUT may be - for standard output.",
        {
            cli::text("--csv", "OUT", "write the commands as CSV"),
            cli::text("--json", "OUT", "write the commands as JSON"),
            cli::integer("--steps", "N", 1, Limits::kMaxSteps,
                         "the horizon (default: the scenario's simulation.steps)"),
        },
        1,
        false,
        runCommands,
    };
    return verb;
}
