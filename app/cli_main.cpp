// formation-cli: run and analyse scenario files headless.
//   formation-cli simulate FILE [--steps N] [--unquantized] [--csv OUT] [--h5 OUT]
//   formation-cli analyze  FILE [--steps N]
//   formation-cli generate --robots N [--seed S] [--degree D]
//   formation-cli estimate ... (cli_estimate.cpp)
//   formation-cli sweep ... / suggest ... / commands ... (cli_sweep.cpp, cli_suggest.cpp, cli_commands.cpp)
// Exit 0 on success, 2 with one line on stderr for any invalid input or
// numerical fault, 1 when an output cannot be written.

#include "cli_design.h"
#include "cli_estimate.h"

#include "formation/analysis.h"
#include "formation/error.h"
#include "formation/generate.h"
#include "formation/h5_writer.h"
#include "formation/history.h"
#include "formation/printable.h"
#include "formation/scenario_io.h"
#include "formation/simulator.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using namespace formation;

constexpr const char* kUsage =
    "usage: formation-cli simulate FILE [--steps N] [--unquantized] [--csv OUT] [--h5 OUT]\n"
    "       formation-cli analyze FILE [--steps N]\n"
    "       formation-cli generate --robots N [--seed S] [--degree D]\n"
    "       formation-cli estimate FILE --samples N [--seed S] [--spread R] [--threads K] [--shard I/K]\n"
    "                              [--bound B] [--write-start OUT.json]\n"
    "       formation-cli estimate --merge A.json B.json ... [--threads K] [--write-start OUT.json]\n"
    "       formation-cli sweep FILE --param NAME (--values a,b,c | --from A --to B --count N [--log])\n"
    "                           [--param NAME2 ...] [--no-run] [--steps N] [--threads K] [--max-settling T]\n"
    "                           [--shard I/K] [--csv OUT]\n"
    "       formation-cli sweep --merge A.json B.json ...\n"
    "       formation-cli suggest FILE [--top K] [--max-settling T | --max-bound X] [--threads K]\n"
    "       formation-cli commands FILE (--csv OUT | --json OUT)... [--steps N]\n";

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Args {
    std::string command;
    std::string file;
    std::optional<long long> steps;
    bool unquantized = false;
    std::optional<std::string> csv;
    std::optional<std::string> h5;
    std::optional<long long> robots, seed, degree;
};

long long parseInt(const std::string& flag, const std::string& text, long long lo, long long hi) {
    long long v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size())
        throw UsageError(flag + ": expected an integer, got '" + text + "'");
    if (v < lo || v > hi)
        throw UsageError(flag + ": must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + text);
    return v;
}

Args parseArgs(int argc, char** argv) {
    Args a;
    if (argc < 2) throw UsageError("missing command");
    a.command = argv[1];
    if (a.command == "-h" || a.command == "--help") return a;
    if (a.command != "simulate" && a.command != "analyze" && a.command != "generate")
        throw UsageError("unknown command '" + a.command + "'");
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--steps" && a.command != "generate")
            a.steps = parseInt(arg, value(), 1, Limits::kMaxSteps);
        else if (arg == "--unquantized" && a.command == "simulate")
            a.unquantized = true;
        else if (arg == "--csv" && a.command == "simulate")
            a.csv = value();
        else if (arg == "--h5" && a.command == "simulate")
            a.h5 = value();
        else if (arg == "--robots" && a.command == "generate")
            a.robots = parseInt(arg, value(), 1, Limits::kMaxRobots);
        else if (arg == "--seed" && a.command == "generate")
            a.seed = parseInt(arg, value(), 0, 1LL << 62);
        else if (arg == "--degree" && a.command == "generate")
            a.degree = parseInt(arg, value(), 1, 1000);
        else if (!arg.empty() && arg[0] == '-' && arg != "-")
            throw UsageError("unknown option '" + arg + "'");
        else if (a.file.empty() && a.command != "generate")
            a.file = arg;
        else
            throw UsageError("unexpected argument '" + arg + "'");
    }
    if (a.command != "generate" && a.file.empty()) throw UsageError("missing scenario FILE");
    if (a.command == "generate" && !a.robots) throw UsageError("generate needs --robots N");
    return a;
}

std::string printable(const std::string& s) { return printableLine(s); }

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

int runSimulate(const Args& a, const Scenario& sc) {
    const int steps = a.steps ? static_cast<int>(*a.steps) : sc.steps;
    FiguresObserver figures(sc.formation);
    std::vector<SimulationObserver*> observers{&figures};
    std::ofstream file;
    std::optional<CsvWriter> csv;
    const bool csvToStdout = a.csv && *a.csv == "-";
    // The CSV goes to a temporary file next to OUT, renamed over OUT once complete: a failed run (a full
    // disk, a numerical fault) leaves the previous OUT as it was and no partial file.
    std::string tmp;
    if (a.csv) {
        if (!csvToStdout) {
            tmp = *a.csv + ".tmp" + std::to_string(::getpid());
            file.open(tmp, std::ios::binary | std::ios::trunc);
            if (!file) {
                std::cerr << "error: " << printable(*a.csv) << ": cannot open for writing\n";
                return 1;
            }
        }
        csv.emplace(csvToStdout ? std::cout : file, a.unquantized);
        observers.push_back(&*csv);
    }
    std::optional<H5Writer> h5;
    if (a.h5) {
        try {
            h5.emplace(*a.h5, toJson(sc));
        } catch (const OutputError& e) {
            std::cerr << "error: " << printable(e.what()) << "\n";
            return 1;
        }
        observers.push_back(&*h5);
    }
    SimulationOptions so;
    so.steps = steps;
    try {
        simulate(sc, so, observers);
        if (h5) h5->commit(runFiguresToJson(figures.figures()));
    } catch (const OutputError& e) {
        if (file.is_open()) {  // the previous OUT is untouched: drop the temporary file only
            file.close();
            std::remove(tmp.c_str());
        }
        std::cerr << "error: " << printable(e.what()) << "\n";
        return 1;
    } catch (...) {
        if (file.is_open()) {  // never leave a truncated CSV behind
            file.close();
            std::remove(tmp.c_str());
        }
        throw;
    }
    if (file.is_open()) {
        file.close();
        if (!file) {
            std::remove(tmp.c_str());
            std::cerr << "error: " << printable(*a.csv) << ": writing failed (disk full?); the previous file is "
                      << "unchanged\n";
            return 1;
        }
        std::error_code ec;
        std::filesystem::rename(tmp, *a.csv, ec);
        if (ec) {
            std::remove(tmp.c_str());
            std::cerr << "error: " << printable(*a.csv) << ": cannot replace the file: " << ec.message() << "\n";
            return 1;
        }
    }
    const RunFigures& f = figures.figures();
    std::ostream& out = csvToStdout ? std::cerr : std::cout;
    out << (sc.name.empty() ? a.file : sc.name) << "\n"
        << "  robots " << sc.robotCount() << ", steps " << steps << ", law " << lawOf(sc.controller).key() << " "
        << lawOf(sc.controller).equation() << (sc.avoidance.enabled ? ", collision avoidance (11) on" : "") << "\n"
        << "  performance index max ||x - x*|| = " << fmt(f.performanceIndex) << " at t = " << f.performanceIndexTime
        << "\n"
        << "  min distance " << fmt(f.minDistance) << " (robots " << f.minDistancePair[0] + 1 << " and "
        << f.minDistancePair[1] + 1 << " at t = " << f.minDistanceTime << ")\n"
        << "  final formation error " << fmt(f.finalFormationError) << "\n"
        << "  saturation "
        << (f.saturated ? "active from t = " + std::to_string(f.firstSaturationTime) : "never active") << "\n";
    if (a.csv && !csvToStdout) out << "  wrote " << *a.csv << (a.unquantized ? " (unquantized twin)" : "") << "\n";
    if (a.h5) out << "  wrote " << *a.h5 << " (HDF5, with the twin)\n";
    return 0;
}

int runAnalyze(const Args& a, const Scenario& sc) {
    AnalysisOptions opt;
    if (a.steps) opt.steps = static_cast<int>(*a.steps);
    const Report report = analyze(sc, opt);
    if (!report.d1Note.empty()) std::cerr << "warning: Lemma 1 does not apply: " << printable(report.d1Note) << "\n";
    std::cout << reportToJson(report);
    return 0;
}

int run(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "estimate") return runEstimate(argc, argv);
    if (argc >= 2 && std::string(argv[1]) == "sweep") return runSweep(argc, argv);
    if (argc >= 2 && std::string(argv[1]) == "suggest") return runSuggest(argc, argv);
    if (argc >= 2 && std::string(argv[1]) == "commands") return runCommands(argc, argv);
    Args a;
    try {
        a = parseArgs(argc, argv);
    } catch (const UsageError& e) {
        std::cerr << "error: " << printable(e.what()) << "\n" << kUsage;
        return 2;
    }
    if (a.command == "-h" || a.command == "--help") {
        std::cout << kUsage;
        return 0;
    }
    if (a.command == "generate") {
        GenerateOptions g;
        g.robots = static_cast<int>(*a.robots);
        if (a.seed) g.seed = static_cast<unsigned long long>(*a.seed);
        if (a.degree) g.degree = static_cast<int>(*a.degree);
        try {
            std::cout << toJson(generateScenario(g));
        } catch (const InputError& e) {
            std::cerr << "error: generate: " << printable(e.what()) << "\n";
            return 2;
        }
        return std::cout ? 0 : 1;
    }
    try {
        const LoadedScenario loaded = loadScenarioFile(a.file);
        for (const std::string& w : loaded.warnings) std::cerr << "warning: " << printable(w) << "\n";
        if (a.steps) {  // the override is held to the limits of simulation.steps before any work
            try {
                requireHorizonWithinLimits(loaded.scenario, static_cast<int>(*a.steps));
            } catch (const InputError& e) {
                throw InputError("--steps " + std::to_string(*a.steps), e.message());
            }
        }
        return a.command == "simulate" ? runSimulate(a, loaded.scenario) : runAnalyze(a, loaded.scenario);
    } catch (const InputError& e) {
        const std::string what = e.what();
        std::cerr << "error: " << printable(what.rfind(a.file, 0) == 0 ? what : a.file + ": " + what) << "\n";
    } catch (const NumericalError& e) {
        std::cerr << "error: " << printable(a.file + ": " + e.what()) << "\n";
    }
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << "error: internal: " << printable(e.what()) << "\n";
    }
    return 1;
}
