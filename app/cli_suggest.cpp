// formation-cli suggest: the design assistant's suggestions (docs/cli.md).
//   formation-cli suggest FILE [--top K] [--max-settling T | --max-bound X] [--threads K]
// JSON on stdout; exit 2 with one line for bad arguments or input.

#include "cli_common.h"
#include "cli_design.h"

#include "formation/error.h"
#include "formation/scenario_io.h"
#include "formation/suggest.h"

#include <iostream>
#include <optional>
#include <string>

namespace {

using namespace formation;
using cli::BadArgument;
using cli::oneLine;
using cli::parseNumber;

struct Args {
    std::string file;
    int top = 5;
    int threads = 0;
    KappaTarget target;
};

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw BadArgument(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--top")
            a.top = parseNumber<int>(arg, value(), 0, 100000);
        else if (arg == "--threads")
            a.threads = parseNumber<int>(arg, value(), 1, 1024);
        else if (arg == "--max-settling")
            a.target.maxSettling = parseNumber<int>(arg, value(), 1, 2000000000);
        else if (arg == "--max-bound")
            a.target.maxBound = parseNumber<double>(arg, value(), 1e-300, 1e300);
        else {
            std::vector<std::string> none;
            cli::takePositional(arg, false, none, a.file);
        }
    }
    if (a.file.empty()) throw BadArgument("missing scenario FILE");
    if (a.target.maxSettling && a.target.maxBound) throw BadArgument("give --max-settling or --max-bound, not both");
    return a;
}

}  // namespace

int runSuggest(int argc, char** argv) {
    Args a;
    if (!cli::parseArguments("suggest", [&] { a = parse(argc, argv); })) return 2;
    return cli::guarded(a.file, [&] {
        const LoadedScenario loaded = cli::loadWithWarnings(a.file);
        const Scenario& sc = loaded.scenario;
        const std::vector<Edge> repair = c1Repair(sc);
        const EdgeRanking ranking = rankEdges(sc, a.top, a.threads);
        std::optional<KappaAdvice> kappa;
        if (a.target.maxSettling || a.target.maxBound) kappa = adviseKappa(sc, a.target);
        std::cout << suggestionsToJson(sc, repair, ranking, kappa) << std::flush;
        return std::cout ? 0 : 1;
    });
}
