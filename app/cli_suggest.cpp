// formation-cli suggest: the design assistant's suggestions (docs/cli.md).
//   formation-cli suggest FILE [--top K] [--max-settling T | --max-bound X] [--threads K]
// JSON on stdout; exit 2 with one line for bad arguments or input.

#include "cli_common.h"

#include "formation/error.h"
#include "formation/scenario_io.h"
#include "formation/suggest.h"

#include <iostream>
#include <optional>
#include <string>

namespace {

using namespace formation;
using cli::BadArgument;

struct Args {
    std::string file;
    int top = 5;
    int threads = 0;
    KappaTarget target;
};

Args parse(const cli::Args& in) {
    Args a;
    a.file = in.file();
    if (const auto top = in.integer("--top")) a.top = static_cast<int>(*top);
    if (const auto threads = in.integer("--threads")) a.threads = static_cast<int>(*threads);
    if (const auto t = in.integer("--max-settling")) a.target.maxSettling = static_cast<int>(*t);
    a.target.maxBound = in.real("--max-bound");
    if (a.file.empty()) throw BadArgument("missing scenario FILE");
    if (a.target.maxSettling && a.target.maxBound) throw BadArgument("give --max-settling or --max-bound, not both");
    return a;
}

int runSuggest(const cli::Args& in) {
    const Args a = parse(in);
    return cli::guarded(a.file, [&] {
        const LoadedScenario loaded = cli::loadWithWarnings(a.file);
        const Scenario& sc = loaded.scenario;
        if (in.check) return cli::checked();
        const std::vector<Edge> repair = c1Repair(sc);
        const EdgeRanking ranking = rankEdges(sc, a.top, a.threads);
        std::optional<KappaAdvice> kappa;
        if (a.target.maxSettling || a.target.maxBound) kappa = adviseKappa(sc, a.target);
        std::cout << suggestionsToJson(sc, repair, ranking, kappa) << std::flush;
        return std::cout ? 0 : 1;
    });
}

}  // namespace

const cli::Verb& suggestVerb() {
    static const cli::Verb verb{
        "suggest",
        {"suggest FILE [--top K] [--max-settling T | --max-bound X] [--threads K]"},
        "The design assistant's suggestions: a (C1) repair, the edges that lower the bound most, a kappa for a target "
        "(docs/cli.md). JSON on stdout.",
        {
            cli::integer("--top", "K", 0, 100000, "rank the K best edges to add (default 5)"),
            cli::integer("--max-settling", "T", 1, 2000000000, "advise the kappa that settles within T steps"),
            cli::real("--max-bound", "X", 1e-300, 1e300, "advise the kappa whose Theorem 1 bound is at most X"),
            cli::integer("--threads", "K", 1, 1024, "worker threads (default: every core)"),
        },
        1,
        false,
        runSuggest,
    };
    return verb;
}
