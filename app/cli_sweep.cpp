// formation-cli sweep: the analysis at every point of a grid of parameters.
//   formation-cli sweep FILE --param NAME (--values a,b,c | --from A --to B --count N [--log])
//                       [--param NAME2 ...] [--no-run] [--steps N] [--threads K] [--max-settling T]
//                       [--shard I/K] [--csv OUT]
//   formation-cli sweep --merge A.json B.json ... [--csv OUT]
// JSON on stdout (docs/cli.md); exit 2 with one line for bad arguments or input,
// 1 when an output cannot be written.

#include "cli_common.h"
#include "cli_signals.h"

#include "formation/error.h"
#include "formation/scenario_io.h"
#include "formation/sweep.h"

#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace formation;
using cli::BadArgument;
using cli::oneLine;

struct AxisArgs {
    const SweepParameter* parameter = nullptr;
    std::vector<double> values;
    std::optional<double> from, to;
    std::optional<int> count;
    bool log = false;
};

struct Args {
    std::string file;
    bool merging = false;
    std::vector<std::string> merge;
    std::vector<AxisArgs> axes;
    SweepOptions options;
    std::optional<std::string> csv;
};

std::string parameterNames() {
    std::string names;
    for (const SweepParameter& p : sweepParameters()) names += (names.empty() ? "" : ", ") + std::string(p.key);
    return names;
}

std::vector<std::string> parameterList() {
    std::vector<std::string> names;
    for (const SweepParameter& p : sweepParameters()) names.emplace_back(p.key);
    return names;
}

std::vector<SweepAxis> makeAxes(std::vector<AxisArgs>& in) {
    std::vector<SweepAxis> out;
    for (AxisArgs& a : in) {
        const std::string name = std::string("--param ") + a.parameter->key;
        const bool range = a.from || a.to || a.count || a.log;
        if (range && !a.values.empty()) throw BadArgument(name + ": give --values or --from/--to/--count, not both");
        if (!range && a.values.empty()) throw BadArgument(name + ": needs --values a,b,c or --from A --to B --count N");
        if (range) {
            if (!a.from || !a.to || !a.count) throw BadArgument(name + ": a range needs --from, --to and --count");
            try {
                a.values = sweepRange(*a.from, *a.to, *a.count, a.log);
            } catch (const InputError& e) {
                throw BadArgument(name + ": " + e.what());
            }
        }
        for (double v : a.values) {
            const std::string bad = checkSweepValue(*a.parameter, v);
            if (!bad.empty()) throw BadArgument(name + ": " + a.parameter->path + ": " + bad);
        }
        out.push_back({a.parameter, a.values});
    }
    return out;
}

Args parse(const cli::Args& in) {
    Args a;
    a.file = in.file();
    a.merging = in.merging;
    a.merge = in.merge;
    for (const cli::Given& g : in.given) {
        const std::string arg = g.option->name;
        auto axis = [&]() -> AxisArgs& {
            if (a.axes.empty()) throw BadArgument(arg + " must follow --param NAME");
            return a.axes.back();
        };
        if (arg == "--param") {
            const std::string& name = g.value.text;
            const SweepParameter* p = findSweepParameter(name);
            if (!p) throw BadArgument("--param: unknown parameter '" + name + "' (one of " + parameterNames() + ")");
            a.axes.push_back({p, {}, {}, {}, {}, false});
        } else if (arg == "--values")
            axis().values = g.value.list;
        else if (arg == "--from")
            axis().from = g.value.real;
        else if (arg == "--to")
            axis().to = g.value.real;
        else if (arg == "--count")
            axis().count = static_cast<int>(g.value.integer);
        else if (arg == "--log")
            axis().log = true;
        else if (arg == "--no-run")
            a.options.run = false;
        else if (arg == "--steps")
            a.options.steps = static_cast<int>(g.value.integer);
        else if (arg == "--threads")
            a.options.threads = static_cast<int>(g.value.integer);
        else if (arg == "--max-settling")
            a.options.maxSettling = static_cast<int>(g.value.integer);
        else if (arg == "--shard") {
            a.options.shardIndex = g.value.shardIndex;
            a.options.shardCount = g.value.shardCount;
        } else if (arg == "--csv")
            a.csv = g.value.text;
    }
    if (a.merging) {
        if (!a.file.empty() || !a.axes.empty())
            throw BadArgument("--merge takes shard files only (the grid and options come from them)");
        if (a.merge.empty()) throw BadArgument("--merge needs shard files");
        return a;
    }
    if (a.file.empty()) throw BadArgument("missing scenario FILE");
    if (a.axes.empty()) throw BadArgument("needs --param NAME with --values or --from/--to/--count");
    for (std::size_t k = 0; k < a.axes.size(); ++k)
        for (std::size_t m = 0; m < k; ++m)
            if (a.axes[k].parameter == a.axes[m].parameter)
                throw BadArgument(std::string("--param ") + a.axes[k].parameter->key + " given twice");
    if (a.csv && a.options.shardCount > 1) throw BadArgument("--csv writes a whole sweep: not with --shard");
    return a;
}

/// The parameters the scenario's law (or avoidance setting) does not read: every point is the same.
void warnUnread(const Scenario& sc, const std::vector<SweepAxis>& axes) {
    for (const SweepAxis& a : axes) {
        const std::string key = a.parameter->key;
        bool read = key == "vbar" || key == "step" || key == "rotation_divisions";
        for (const ParameterSpec* p : lawOf(sc.controller).parameters()) read = read || key == p->key;
        if ((key == "kappa_phi" || key == "radius") && sc.avoidance.enabled) read = true;
        if (!read)
            std::cerr << "warning: sweep: " << key << " is not read by this scenario ("
                      << ((key == "kappa_phi" || key == "radius") ? std::string("collision avoidance is off")
                                                                  : std::string("the ") + lawOf(sc.controller).key() +
                                                                        " law " + lawOf(sc.controller).equation())
                      << "): every point is the same\n";
    }
}

int runSweep(const cli::Args& in) {
    Args a = parse(in);
    std::vector<SweepAxis> axes;
    if (!a.merging) axes = makeAxes(a.axes);
    const std::string current = a.merging ? std::string("--merge") : a.file;
    return cli::guarded(
        current,
        [&] {
            if (a.merging && in.check) return cli::checked();  // the shards are read when merging
            if (a.merging) {
                std::vector<std::pair<std::string, std::string>> shards;
                for (const std::string& name : a.merge) shards.emplace_back(name, cli::readFile(name));
                const std::string merged = mergeSweepShards(shards);
                const Provenance provenance = cli::mergedProvenance(in, shards, a.options.threads, std::nullopt);
                if (a.csv && !cli::writeAtomically(*a.csv, "# " + provenanceToJson(provenance) + "\n" +
                                                               sweepCsvFromJson(merged))) {
                    std::cerr << "error: " << oneLine(*a.csv) << ": cannot write (the previous file is unchanged)\n";
                    return 1;
                }
                std::cout << withProvenance(merged, provenance) << std::flush;
                return std::cout ? 0 : 1;
            }
            const LoadedScenario loaded = cli::loadWithWarnings(a.file);
            if (a.options.steps > 0) requireHorizonWithinLimits(loaded.scenario, a.options.steps);
            warnUnread(loaded.scenario, axes);
            if (in.check) return cli::checked();
            const Provenance provenance = cli::provenance(in, loaded.scenario, a.options.threads);
            SweepOptions options = a.options;  // a stop by a signal says how many points were done
            cli::progress().unit = "points";
            long long points = 1;
            for (const SweepAxis& axis : axes) points *= static_cast<long long>(axis.values.size());
            cli::progress().total = (points - options.shardIndex + options.shardCount - 1) / options.shardCount;
            options.progress = [](int done, int total) {
                cli::progress().total = total;
                cli::progress().done = done;
            };
            const SweepResult result = sweep(loaded.scenario, axes, options);
            if (a.csv &&
                !cli::writeAtomically(*a.csv, "# " + provenanceToJson(provenance) + "\n" + sweepToCsv(result))) {
                std::cerr << "error: " << oneLine(*a.csv) << ": cannot write (the previous file is unchanged)\n";
                return 1;
            }
            std::cout << withProvenance(sweepToJson(result), provenance) << std::flush;
            return std::cout ? 0 : 1;
        },
        a.merging);
}

cli::Option withChoices(cli::Option o, std::vector<std::string> (*choices)()) {
    o.choices = choices;
    return o;
}

}  // namespace

const cli::Verb& sweepVerb() {
    static const cli::Verb verb{
        "sweep",
        {"sweep FILE --param NAME (--values a,b,c | --from A --to B --count N [--log])",
         "      [--param NAME2 ...] [--no-run] [--steps N] [--threads K] [--max-settling T]",
         "      [--shard I/K] [--csv OUT]", "sweep --merge A.json B.json ... [--csv OUT]"},
        "The analysis (and a run) at every point of a grid of parameters (docs/cli.md). JSON on stdout.",
        {
            withChoices(
                cli::text("--param", "NAME", "a parameter to sweep; the --values or range options that follow are its"),
                parameterList),
            cli::realList("--values", "a,b,c", "the values of the last --param"),
            cli::real("--from", "A", -1e300, 1e300, "the first value of a range of the last --param"),
            cli::real("--to", "B", -1e300, 1e300, "the last value of the range"),
            cli::integer("--count", "N", 1, kMaxSweepPoints, "the number of values of the range"),
            cli::flag("--log", "space the range logarithmically"),
            cli::flag("--no-run", "the analysis only, no simulation at each point"),
            cli::integer("--steps", "N", 1, Limits::kMaxSteps,
                         "the horizon (default: the scenario's simulation.steps)"),
            cli::integer("--threads", "K", 1, 1024, "worker threads (default: every core)"),
            cli::integer("--max-settling", "T", 1, 2000000000, "pick the best point that settles within T steps"),
            cli::shard("--shard", "run shard I of K of the grid points"),
            cli::text("--csv", "OUT", "also write the sweep as CSV"),
            cli::flag("--merge", "combine the shard files that follow"),
        },
        1,
        true,
        runSweep,
    };
    return verb;
}
