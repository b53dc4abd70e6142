// formation-cli estimate: an estimate of E (19) from below (docs/estimate.md).
//   formation-cli estimate FILE --samples N [--seed S] [--spread R] [--threads K]
//                          [--shard I/K] [--bound B] [--write-start OUT.json]
//   formation-cli estimate --merge A.json B.json ... [--threads K] [--write-start OUT.json]
// JSON on stdout; exit 2 with one line on stderr for bad arguments or input,
// 1 when an output cannot be written or there is no valid start to write.

#include "cli_estimate.h"
#include "cli_common.h"

#include "formation/error.h"
#include "formation/estimate.h"
#include "formation/scenario_io.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using namespace formation;

using cli::BadArgument;
using cli::oneLine;
using cli::parseNumber;
using cli::readFile;
using cli::writeAtomically;

struct Args {
    std::string file;
    std::vector<std::string> merge;
    bool merging = false;
    EstimateOptions options;
    bool samplesGiven = false;
    std::optional<std::string> writeStart;
};

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw BadArgument(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--merge")
            a.merging = true;
        else if (arg == "--samples") {
            a.options.samples = parseNumber<long long>(arg, value(), 1, kEstimateMaxSamples);
            a.samplesGiven = true;
        } else if (arg == "--seed")
            a.options.seed = parseNumber<unsigned long long>(arg, value(), 0, ~0ULL);
        else if (arg == "--spread")
            a.options.spread = parseNumber<double>(arg, value(), 0.0, kEstimateMaxSpread);
        else if (arg == "--threads")
            a.options.threads = parseNumber<int>(arg, value(), 1, 1024);
        else if (arg == "--bound")
            a.options.bound = parseNumber<double>(arg, value(), 0.0, 1e300);
        else if (arg == "--write-start")
            a.writeStart = value();
        else if (arg == "--shard") {
            cli::parseShard(value(), a.options.shardIndex, a.options.shardCount);
        } else
            cli::takePositional(arg, a.merging, a.merge, a.file);
    }
    if (a.merging) {
        if (!a.file.empty()) throw BadArgument("--merge takes shard files only, not a scenario FILE");
        if (a.merge.empty()) throw BadArgument("--merge needs shard files");
        if (a.samplesGiven || a.options.shardCount != 1 || a.options.bound)
            throw BadArgument("--merge takes the samples, seed, spread, shards and bound from the shard files");
        return a;
    }
    if (a.file.empty()) throw BadArgument("missing scenario FILE");
    if (!a.samplesGiven) throw BadArgument("estimate needs --samples N");
    return a;
}

int report(const EstimateResult& r, const Args& a, const Scenario& sc) {
    std::cout << estimateToJson(r) << std::flush;
    int rc = std::cout ? 0 : 1;
    if (r.violations() > 0)
        std::cerr << "warning: VIOLATION: " << r.violations() << " valid sample(s) exceed the "
                  << (r.boundFromOption ? "--bound " : "Theorem 1 bound ") << *r.bound << "; the largest index is "
                  << *r.estimate << " (a counterexample to the bound or a bug; its start is in the JSON)\n";
    if (a.writeStart) {
        if (!r.estimate) {
            std::cerr << "error: " << oneLine(*a.writeStart)
                      << ": not written: no valid start (sat acted in every sample)\n";
            return 1;
        }
        if (!writeAtomically(*a.writeStart, toJson(withStart(sc, r.start)))) {
            std::cerr << "error: " << oneLine(*a.writeStart) << ": cannot write\n";
            return 1;
        }
    }
    return rc;
}

}  // namespace

int runEstimate(int argc, char** argv) {
    Args a;
    if (!cli::parseArguments("estimate", [&] { a = parse(argc, argv); })) return 2;
    std::string current = a.merging ? std::string("--merge") : a.file;
    return cli::guarded(
        current,
        [&] {
            if (a.merging) {
                std::vector<EstimateResult> shards;
                for (const std::string& name : a.merge) {
                    current = name;
                    try {
                        shards.push_back(estimateFromJson(readFile(name)));
                    } catch (const InputError& e) {
                        const std::string what = e.what();
                        throw InputError(what.rfind(name, 0) == 0 ? "" : name, what);
                    }
                }
                current = "--merge";
                const EstimateResult r = mergeEstimates(std::move(shards), a.options, a.merge);
                return report(r, a, parseScenario(r.scenarioJson).scenario);
            }
            const LoadedScenario loaded = cli::loadWithWarnings(a.file);
            return report(estimateE(loaded.scenario, a.options), a, loaded.scenario);
        },
        a.merging);
}
