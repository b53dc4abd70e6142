// formation-cli commands: the inputs of (8) a robot is given each step, with a
// plain reading of each under model (1) (docs/cli.md, `commands`).
//   formation-cli commands FILE (--csv OUT | --json OUT)... [--steps N]
// OUT may be - for standard output (one of them). Each file is written to a
// temporary file and renamed once complete. Exit 2 with one line for bad
// arguments or input, 1 when an output cannot be written.

#include "cli_common.h"
#include "cli_design.h"

#include "formation/commands.h"
#include "formation/error.h"
#include "formation/scenario_io.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include <unistd.h>

namespace {

using namespace formation;
using cli::BadArgument;
using cli::oneLine;
using cli::parseNumber;

struct Args {
    std::string file;
    std::optional<std::string> csv, json;
    int steps = -1;
};

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw BadArgument(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--csv")
            a.csv = value();
        else if (arg == "--json")
            a.json = value();
        else if (arg == "--steps")
            a.steps = parseNumber<int>(arg, value(), 1, Limits::kMaxSteps);
        else if (!arg.empty() && arg[0] == '-' && arg != "-")
            throw BadArgument("unknown option '" + arg + "'");
        else if (a.file.empty())
            a.file = arg;
        else
            throw BadArgument("unexpected argument '" + arg + "'");
    }
    if (a.file.empty()) throw BadArgument("missing scenario FILE");
    if (!a.csv && !a.json) throw BadArgument("needs --csv OUT or --json OUT (- for standard output)");
    if (a.csv && a.json && *a.csv == *a.json)
        throw BadArgument("--csv and --json name the same output '" + *a.csv + "'");
    if ((a.csv && a.csv->empty()) || (a.json && a.json->empty())) throw BadArgument("an output name is empty");
    return a;
}

/// An output: standard output, or a temporary file next to OUT renamed over it once complete.
struct Output {
    std::string name, tmp;
    std::ofstream file;
    std::ostream* stream = nullptr;

    explicit Output(const std::string& n) : name(n) {
        if (name == "-") {
            stream = &std::cout;
            return;
        }
        tmp = name + ".tmp" + std::to_string(::getpid());
        file.open(tmp, std::ios::binary | std::ios::trunc);
        stream = &file;
    }
    ~Output() {
        if (!tmp.empty() && file.is_open()) {  // not committed: drop the temporary file
            file.close();
            std::remove(tmp.c_str());
        }
    }
    bool opened() const { return name == "-" || file.is_open(); }
    /// Closes and renames; false (and the previous OUT untouched) when writing failed.
    bool commit() {
        if (name == "-") return static_cast<bool>(std::cout.flush());
        file.close();
        std::error_code ec;
        if (file) std::filesystem::rename(tmp, name, ec);
        if (!file || ec) {
            std::remove(tmp.c_str());
            return false;
        }
        return true;
    }
};

}  // namespace

int runCommands(int argc, char** argv) {
    Args a;
    if (!cli::parseArguments("commands", [&] { a = parse(argc, argv); })) return 2;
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
