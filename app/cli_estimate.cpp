// formation-cli estimate: an estimate of E (19) from below (docs/estimate.md).
//   formation-cli estimate FILE --samples N [--seed S] [--spread R] [--threads K]
//                          [--shard I/K] [--bound B] [--write-start OUT.json]
//   formation-cli estimate --merge A.json B.json ... [--threads K] [--write-start OUT.json]
// JSON on stdout; exit 2 with one line on stderr for bad arguments or input,
// 1 when an output cannot be written or there is no valid start to write.

#include "cli_common.h"
#include "cli_signals.h"

#include "formation/error.h"
#include "formation/estimate.h"
#include "formation/scenario_io.h"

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
using cli::readFile;
using cli::writeAtomically;

struct Args {
    std::string file;
    std::vector<std::string> merge;
    bool merging = false;
    EstimateOptions options;
    std::optional<std::string> writeStart;
};

Args parse(const cli::Args& in) {
    Args a;
    a.file = in.file();
    a.merge = in.merge;
    a.merging = in.merging;
    for (const cli::Given& g : in.given) {
        const std::string name = g.option->name;
        if (name == "--samples")
            a.options.samples = g.value.integer;
        else if (name == "--seed")
            a.options.seed = g.value.unsignedInteger;
        else if (name == "--spread")
            a.options.spread = g.value.real;
        else if (name == "--threads")
            a.options.threads = static_cast<int>(g.value.integer);
        else if (name == "--bound")
            a.options.bound = g.value.real;
        else if (name == "--write-start")
            a.writeStart = g.value.text;
        else if (name == "--shard") {
            a.options.shardIndex = g.value.shardIndex;
            a.options.shardCount = g.value.shardCount;
        }
    }
    if (a.merging) {
        if (!a.file.empty()) throw BadArgument("--merge takes shard files only, not a scenario FILE");
        if (a.merge.empty()) throw BadArgument("--merge needs shard files");
        if (in.has("--samples") || a.options.shardCount != 1 || a.options.bound)
            throw BadArgument("--merge takes the samples, seed, spread, shards and bound from the shard files");
        return a;
    }
    if (a.file.empty()) throw BadArgument("missing scenario FILE");
    if (!in.has("--samples")) throw BadArgument("estimate needs --samples N");
    return a;
}

/// What estimateE() checks of the options before it runs (for --check): the
/// random phase (all but kEstimateLocalPercent of the budget) holds every shard.
void checkOptions(const EstimateOptions& o) {
    const long long random = o.samples - o.samples * kEstimateLocalPercent / 100;
    if (o.shardCount > random)
        throw InputError("--shard", "needs 1 <= I <= K <= " + std::to_string(random) + " (the random samples)");
}

int report(const EstimateResult& r, const Args& a, const Scenario& sc, const Provenance& provenance) {
    std::cout << withProvenance(estimateToJson(r), provenance) << std::flush;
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

int runEstimate(const cli::Args& in) {
    const Args a = parse(in);
    std::string current = a.merging ? std::string("--merge") : a.file;
    return cli::guarded(
        current,
        [&] {
            if (a.merging && in.check) return cli::checked();  // the shards are read when merging
            if (a.merging) {
                std::vector<EstimateResult> shards;
                std::vector<std::pair<std::string, std::string>> texts;
                for (const std::string& name : a.merge) {
                    current = name;
                    try {
                        texts.emplace_back(name, readFile(name));
                        shards.push_back(estimateFromJson(texts.back().second));
                    } catch (const InputError& e) {
                        const std::string what = e.what();
                        throw InputError(what.rfind(name, 0) == 0 ? "" : name, what);
                    }
                }
                current = "--merge";
                const std::uint64_t seed = shards.front().seed;
                const Provenance provenance = cli::mergedProvenance(in, texts, a.options.threads, seed);
                const EstimateResult r = mergeEstimates(std::move(shards), a.options, a.merge);
                return report(r, a, parseScenario(r.scenarioJson).scenario, provenance);
            }
            const LoadedScenario loaded = cli::loadWithWarnings(a.file);
            if (in.check) {
                checkOptions(a.options);
                return cli::checked();
            }
            const Provenance provenance = cli::provenance(in, loaded.scenario, a.options.threads, a.options.seed);
            EstimateOptions options = a.options;  // a stop by a signal says how many samples were evaluated
            options.progress = &cli::progress().done;
            const long long random = a.options.samples - a.options.samples * kEstimateLocalPercent / 100;
            cli::progress().total = options.shardCount > 1 ? random * (options.shardIndex + 1) / options.shardCount -
                                                                 random * options.shardIndex / options.shardCount
                                                           : options.samples;
            return report(estimateE(loaded.scenario, options), a, loaded.scenario, provenance);
        },
        a.merging);
}

}  // namespace

const cli::Verb& estimateVerb() {
    static const cli::Verb verb{
        "estimate",
        {"estimate FILE --samples N [--seed S] [--spread R] [--threads K] [--shard I/K]",
         "         [--bound B] [--write-start OUT.json]",
         "estimate --merge A.json B.json ... [--threads K] [--write-start OUT.json]"},
        "An estimate of the performance index E (19) from below: random starts, then a local search (docs/estimate.md). "
        "JSON on stdout.",
        {
            cli::integer("--samples", "N", 1, kEstimateMaxSamples,
                         "the sample budget (random starts and local search)"),
            cli::unsignedInteger("--seed", "S", "the seed of the random stream (default 1)"),
            cli::real("--spread", "R", 0.0, kEstimateMaxSpread, "follower offsets uniform in [-R, R]^2 (default 1)"),
            cli::integer("--threads", "K", 1, 1024, "worker threads (default: every core)"),
            cli::shard("--shard", "run shard I of K (the random phase of its part only)"),
            cli::real("--bound", "B", 0.0, 1e300, "compare against B instead of the Theorem 1 bound"),
            cli::text("--write-start", "OUT.json", "write the scenario with the worst start found"),
            cli::flag("--merge", "combine the shard files that follow and run the local search"),
        },
        1,
        true,
        runEstimate,
    };
    return verb;
}
