// formation-cli: run and analyse scenario files headless. main() finds the
// verb in the table (cli_verbs.h, cli_table.cpp) and runs it; this file holds
// the verbs simulate, analyze and generate.
// Exit 0 on success, 2 with one line on stderr for any invalid input or
// numerical fault, 1 when an output cannot be written.

#include "cli_common.h"
#include "cli_signals.h"

#include "formation/analysis.h"
#include "formation/atomic_file.h"
#include "formation/error.h"
#include "formation/generate.h"
#include "formation/h5_writer.h"
#include "formation/history.h"
#include "formation/printable.h"
#include "formation/scenario_io.h"
#include "formation/simulator.h"
#include "formation/threads.h"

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

struct Args {
    const cli::Args* in = nullptr;
    std::string file;
    std::optional<long long> steps;
    bool unquantized = false;
    std::optional<std::string> csv;
    std::optional<std::string> h5;
    int threads = 0;  ///< --threads: 0 = every core
};

Args simulateArgs(const cli::Args& in) {
    Args a;
    a.in = &in;
    a.file = in.file();
    a.steps = in.integer("--steps");
    a.unquantized = in.has("--unquantized");
    a.csv = in.text("--csv");
    a.h5 = in.text("--h5");
    if (const auto threads = in.integer("--threads")) a.threads = static_cast<int>(*threads);
    if (a.file.empty()) throw cli::BadArgument("missing scenario FILE");
    return a;
}

std::string printable(const std::string& s) { return printableLine(s); }

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

int runSimulate(const Args& a, const Scenario& sc) {
    const Provenance provenance = cli::provenance(*a.in, sc, 0);
    const int steps = a.steps ? static_cast<int>(*a.steps) : sc.steps;
    FiguresObserver figures(sc.formation);
    std::vector<SimulationObserver*> observers{&figures};
    std::ofstream file;
    std::optional<CsvWriter> csv;
    const bool csvToStdout = a.csv && *a.csv == "-";
    // The CSV goes to an AtomicFile, made OUT once complete: a failed or stopped run (a full disk, a
    // numerical fault, a signal) leaves the previous OUT as it was and no partial file.
    std::optional<AtomicFile> tmp;
    if (a.csv) {
        if (!csvToStdout) {
            tmp.emplace(*a.csv);
            if (tmp->ok()) file.open(tmp->writePath(), std::ios::binary | std::ios::trunc);
            if (!file.is_open()) {
                std::cerr << "error: " << printable(*a.csv) << ": cannot open for writing\n";
                return 1;
            }
        }
        // The provenance as a comment line before the header (docs/cli.md, "Provenance").
        (csvToStdout ? std::cout : file) << "# " << provenanceToJson(provenance) << "\n";
        csv.emplace(csvToStdout ? std::cout : file, a.unquantized);
        observers.push_back(&*csv);
    }
    std::optional<H5Writer> h5;
    if (a.h5) {
        try {
            h5.emplace(*a.h5, toJson(sc));
            h5->addAttribute("provenance", provenanceToJson(provenance));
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
            tmp->discard();
        }
        std::cerr << "error: " << printable(e.what()) << "\n";
        return 1;
    } catch (...) {
        if (file.is_open()) {  // never leave a truncated CSV behind
            file.close();
            tmp->discard();
        }
        throw;
    }
    if (file.is_open()) {
        file.close();
        if (!file) {
            tmp->discard();
            std::cerr << "error: " << printable(*a.csv) << ": writing failed (disk full?); the previous file is "
                      << "unchanged\n";
            return 1;
        }
        const std::string failed = tmp->commit();
        if (!failed.empty()) {
            std::cerr << "error: " << printable(*a.csv) << ": " << printable(failed) << "\n";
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
    if (!report.d1Caution.empty()) std::cerr << "warning: " << printable(report.d1Caution) << "\n";
    std::cout << withProvenance(reportToJson(report), cli::provenance(*a.in, sc, 0));
    return 0;
}

/// The scenario of `a.file` with --steps held to the limits of simulation.steps; then `body`.
int withScenario(const Args& a, bool check, int (*body)(const Args&, const Scenario&)) {
    return cli::guarded(a.file, [&] {
        const LoadedScenario loaded = cli::loadWithWarnings(a.file);
        if (a.steps) {  // the override is held to the limits of simulation.steps before any work
            try {
                requireHorizonWithinLimits(loaded.scenario, static_cast<int>(*a.steps));
            } catch (const InputError& e) {
                throw InputError(a.file, "--steps " + std::to_string(*a.steps) + ": " + e.message());
            }
        }
        if (check) return cli::checked();
        int status = 0;
        runOnThreads(a.threads, [&] { status = body(a, loaded.scenario); });
        return status;
    });
}

int simulateVerbRun(const cli::Args& in) { return withScenario(simulateArgs(in), in.check, runSimulate); }
int analyzeVerbRun(const cli::Args& in) { return withScenario(simulateArgs(in), in.check, runAnalyze); }

int generateVerbRun(const cli::Args& in) {
    const auto robots = in.integer("--robots");
    if (!robots) throw cli::BadArgument("generate needs --robots N");
    GenerateOptions g;
    g.robots = static_cast<int>(*robots);
    if (const auto seed = in.integer("--seed")) g.seed = static_cast<unsigned long long>(*seed);
    if (const auto degree = in.integer("--degree")) g.degree = static_cast<int>(*degree);
    if (in.check) return cli::checked();
    try {
        std::cout << toJson(generateScenario(g));
    } catch (const InputError& e) {
        std::cerr << "error: generate: " << printable(e.what()) << "\n";
        return 2;
    }
    return std::cout ? 0 : 1;
}

int run(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "error: missing command\n" << cli::toolUsage();
        return 2;
    }
    const std::string command = argv[1];
    if (command == "-h" || command == "--help") {
        std::cout << cli::toolHelp();
        return std::cout ? 0 : 1;
    }
    if (command == "--version") {
        std::cout << cli::versionText();
        return std::cout ? 0 : 1;
    }
    if (command == "--bash-completion") {  // for the build (app/CMakeLists.txt); not in --help
        std::cout << cli::bashCompletion();
        return std::cout ? 0 : 1;
    }
    const cli::Verb* verb = cli::findVerb(command);
    if (!verb) {
        std::cerr << "error: unknown command '" << printable(command) << "'\n" << cli::toolUsage();
        return 2;
    }
    try {
        const cli::Args args = cli::parse(*verb, argc, argv, 2);
        if (args.help) {
            std::cout << cli::verbHelp(*verb);
            return std::cout ? 0 : 1;
        }
        return verb->run(args);
    } catch (const cli::BadArgument& e) {
        std::cerr << "error: " << verb->name << ": " << cli::oneLine(e.what()) << "\n";
        return 2;
    }
}

}  // namespace

const cli::Verb& simulateVerb() {
    static const cli::Verb verb{
        "simulate",
        {"simulate FILE [--steps N] [--unquantized] [--csv OUT] [--h5 OUT] [--threads K]"},
        "Runs the scenario (the quantized system (8) and its unquantized twin) and prints its figures; writes the "
        "trajectory as CSV or HDF5 (docs/cli.md).",
        {
            cli::integer("--steps", "N", 1, Limits::kMaxSteps,
                         "the horizon (default: the scenario's simulation.steps)"),
            cli::flag("--unquantized", "write the unquantized twin to the CSV instead"),
            cli::text("--csv", "OUT", "write the trajectory as CSV (- for standard output)"),
            cli::text("--h5", "OUT", "write the trajectory and its twin as HDF5"),
            cli::integer("--threads", "K", 1, 1024,
                         "threads (default: every core; a run of 512 robots or more overlaps the quantized system, "
                         "its twin and the figures)"),
        },
        1,
        false,
        simulateVerbRun,
    };
    return verb;
}

const cli::Verb& analyzeVerb() {
    static const cli::Verb verb{
        "analyze",
        {"analyze FILE [--steps N] [--threads K]"},
        "The analysis of the scenario: (C1), (C2), Lemma 1, the Theorem 1 bound and a run's figures, as JSON on "
        "stdout (docs/cli.md).",
        {
            cli::integer("--steps", "N", 1, Limits::kMaxSteps,
                         "the horizon (default: the scenario's simulation.steps)"),
            cli::integer("--threads", "K", 1, 1024, "threads (default: every core)"),
        },
        1,
        false,
        analyzeVerbRun,
    };
    return verb;
}

const cli::Verb& generateVerb() {
    static const cli::Verb verb{
        "generate",
        {"generate --robots N [--seed S] [--degree D]"},
        "A random scenario with N robots, each follower observing 1..D robots of smaller index (so (C1) holds), as "
        "JSON on stdout.",
        {
            cli::integer("--robots", "N", 1, Limits::kMaxRobots, "the number of robots"),
            cli::integer("--seed", "S", 0, 1LL << 62, "the seed (default 1)"),
            cli::integer("--degree", "D", 1, 1000, "each follower observes up to D earlier robots (default 2)"),
        },
        0,
        false,
        generateVerbRun,
    };
    return verb;
}

int main(int argc, char** argv) {
    cli::installSignalHandlers(argc >= 2 ? argv[1] : nullptr);
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << "error: internal: " << printable(e.what()) << "\n";
    }
    return 1;
}
