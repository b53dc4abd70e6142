// Sweeps over a grid of scenario parameters (formation/sweep.h): every point is
// the quick, run and dense stages of formation/pipeline.h on its own copy of the
// scenario, exactly as formation::analyze, spread over the cores with oneTBB.

#include "formation/sweep.h"

#include "formation/error.h"
#include "formation/laws.h"
#include "formation/pipeline.h"
#include "formation/rules.h"
#include "parallel.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace formation {

namespace {

std::vector<SweepParameter> makeParameters() {
    std::vector<SweepParameter> out;
    for (const ParameterSpec* p : allParameters()) out.push_back({p->key, p->path, false, p->get, p->set});
    out.push_back({"rotation_divisions", "controller.rotation_divisions", true,
                   [](const Scenario& s) { return static_cast<double>(s.controller.rotationDivisions); },
                   [](Scenario& s, double v) { s.controller.rotationDivisions = static_cast<int>(v); }});
    return out;
}

}  // namespace

std::span<const SweepParameter> sweepParameters() {
    static const std::vector<SweepParameter> parameters = makeParameters();
    return parameters;
}

const SweepParameter* findSweepParameter(std::string_view key) {
    for (const SweepParameter& p : sweepParameters())
        if (key == p.key) return &p;
    return nullptr;
}

std::string checkSweepValue(const SweepParameter& p, double v) {
    if (!p.integer) return rules::positive(v);
    if (!std::isfinite(v) || v != std::floor(v) || std::abs(v) > 1e9) return formatValue(v) + " is not an integer";
    return rules::rotationDivisions(static_cast<long long>(v));
}

std::vector<double> sweepRange(double from, double to, int count, bool log) {
    if (!std::isfinite(from) || !std::isfinite(to)) throw InputError("--from", "the range must be finite");
    if (count < 1 || count > kMaxSweepPoints)
        throw InputError("--count",
                         "must be in 1.." + std::to_string(kMaxSweepPoints) + ", got " + std::to_string(count));
    if (log && !(from > 0.0 && to > 0.0))
        throw InputError("--log", "needs --from and --to > 0, got " + formatValue(from) + " and " + formatValue(to));
    std::vector<double> v(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const double f = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
        v[static_cast<std::size_t>(i)] =
            log ? std::exp(std::log(from) + f * (std::log(to) - std::log(from))) : from + f * (to - from);
    }
    v.front() = from;  // the ends exactly as given
    if (count > 1) v.back() = to;
    return v;
}

Scenario withValues(const Scenario& sc, const std::vector<const SweepParameter*>& parameters,
                    const std::vector<double>& values) {
    Scenario out = sc;
    for (std::size_t a = 0; a < parameters.size(); ++a) {
        const std::string bad = checkSweepValue(*parameters[a], values[a]);
        if (!bad.empty()) throw InputError(parameters[a]->path, bad);
        parameters[a]->set(out, values[a]);
    }
    return out;
}

std::optional<std::size_t> bestPoint(const std::vector<SweepPoint>& points, std::optional<int> maxSettling) {
    std::optional<std::size_t> best;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const SweepPoint& p = points[k];
        const Report& r = p.report;
        if (!p.error.empty() || !r.c1.holds || !r.c2.holds || !r.theorem1Bound) continue;
        if (!r.theorem1Guaranteed) continue;  // the bound is a guarantee only there
        if (maxSettling && !(r.settlingSteps && *r.settlingSteps <= *maxSettling)) continue;
        if (!best || *r.theorem1Bound < *points[*best].report.theorem1Bound) best = k;
    }
    return best;
}

SweepResult sweep(const Scenario& sc, const std::vector<SweepAxis>& axes, const SweepOptions& o) {
    if (axes.empty()) throw InputError("--param", "a sweep needs at least one parameter");
    if (o.shardCount < 1 || o.shardIndex < 0 || o.shardIndex >= o.shardCount)
        throw InputError("--shard", "must be I/K with 0 <= I < K");
    SweepResult res;
    res.run = o.run;
    res.maxSettling = o.maxSettling;
    res.shardIndex = o.shardIndex;
    res.shardCount = o.shardCount;
    long long total = 1;
    for (const SweepAxis& a : axes) {
        if (!a.parameter) throw InputError("--param", "unknown parameter");
        for (const SweepAxis* b = axes.data(); b != &a; ++b)
            if (b->parameter == a.parameter)
                throw InputError("--param", std::string(a.parameter->key) + " given twice");
        if (a.values.empty()) throw InputError(a.parameter->key, "no values");
        for (double v : a.values) {
            const std::string bad = checkSweepValue(*a.parameter, v);
            if (!bad.empty()) throw InputError(a.parameter->path, bad);
        }
        total *= static_cast<long long>(a.values.size());
        if (total > kMaxSweepPoints)
            throw InputError("--param", "the grid has more than " + std::to_string(kMaxSweepPoints) + " points");
        res.parameters.push_back(a.parameter);
        res.axes.push_back(a.values);
    }
    requireValid(sc);  // the scenario itself, before any point

    for (int index = o.shardIndex; index < total; index += o.shardCount) {
        SweepPoint p;
        p.index = index;
        int rest = index;  // the last axis varies fastest
        p.values.resize(axes.size());
        for (std::size_t a = axes.size(); a-- > 0;) {
            const int m = static_cast<int>(axes[a].values.size());
            p.values[a] = axes[a].values[static_cast<std::size_t>(rest % m)];
            rest /= m;
        }
        res.points.push_back(std::move(p));
    }

    std::atomic<int> done{0};
    const int count = static_cast<int>(res.points.size());
    detail::onThreads(o.threads, [&] {
        tbb::parallel_for(0, count, [&](int k) {
            if (o.cancel && o.cancel->load()) throw Cancelled();
            SweepPoint& p = res.points[static_cast<std::size_t>(k)];
            try {
                const Scenario point = withValues(sc, res.parameters, p.values);
                PipelineHooks hooks;
                hooks.cancel = o.cancel;
                quickStage(point, o.steps, p.report);
                if (o.run) runStage(point, p.report, hooks);
                denseStage(point, p.report, hooks);
            } catch (const InputError& e) {
                p.error = e.what();
            } catch (const NumericalError& e) {
                p.error = e.what();
            }
            const int d = ++done;
            if (o.progress) o.progress(d, count);
        });
    });
    if (o.cancel && o.cancel->load()) throw Cancelled();
    res.best = bestPoint(res.points, o.maxSettling);
    return res;
}

}  // namespace formation
