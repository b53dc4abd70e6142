// Graph suggestions (formation/suggest.h): the (C1) repair and the ranking of
// edge additions and removals by the Theorem 1 bound (docs/analysis.md,
// "Suggestions").

#include "formation/error.h"
#include "formation/pipeline.h"
#include "formation/suggest.h"
#include "parallel.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace formation {

namespace {

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// The quick and dense stages (no run): the figures `analyze` prints for them.
EdgeEffect effectOf(const Scenario& sc, Edge edge, const std::atomic<bool>* cancel) {
    Report r;
    quickStage(sc, -1, r);
    PipelineHooks hooks;
    hooks.cancel = cancel;
    denseStage(sc, r, hooks);
    return {edge, r.theorem1Bound, r.c2.kappaMax, r.settlingSteps, r.c1.holds, r.c2.holds, false, {}};
}

bool eligible(const EdgeEffect& e) { return e.c1 && e.c2 && e.theorem1Bound.has_value(); }

/// Smallest bound first; then the larger kappa_max; then the edge order.
bool better(const EdgeEffect& a, const EdgeEffect& b) {
    if (*a.theorem1Bound != *b.theorem1Bound) return *a.theorem1Bound < *b.theorem1Bound;
    const double ka = a.kappaMax.value_or(0.0), kb = b.kappaMax.value_or(0.0);
    if (ka != kb) return ka > kb;
    return std::pair(a.edge.to, a.edge.from) < std::pair(b.edge.to, b.edge.from);
}

std::vector<EdgeEffect> bestOf(std::vector<EdgeEffect> all, int top) {
    std::erase_if(all, [](const EdgeEffect& e) { return !eligible(e); });
    std::sort(all.begin(), all.end(), better);
    if (static_cast<int>(all.size()) > top) all.resize(static_cast<std::size_t>(std::max(top, 0)));
    return all;
}

}  // namespace

std::vector<Edge> c1Repair(const Scenario& sc) {
    const C1Result c1 = checkC1(sc);
    if (c1.holds) return {};
    const int n = sc.robotCount();
    std::vector<int> local(static_cast<std::size_t>(n), -1);  // robot -> index among the unreachable
    for (std::size_t k = 0; k < c1.unreachable.size(); ++k)
        local[static_cast<std::size_t>(c1.unreachable[k])] = static_cast<int>(k);
    using Digraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
    Digraph g(c1.unreachable.size());
    for (const Edge& e : sc.edges) {
        const int a = local[static_cast<std::size_t>(e.from)], b = local[static_cast<std::size_t>(e.to)];
        if (a >= 0 && b >= 0 && a != b) boost::add_edge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), g);
    }
    std::vector<int> comp(c1.unreachable.size());
    const int count = static_cast<int>(boost::strong_components(
        g, boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, g))));
    std::vector<bool> fed(static_cast<std::size_t>(count), false);  // an edge from another unreachable group
    for (const Edge& e : sc.edges) {
        const int a = local[static_cast<std::size_t>(e.from)], b = local[static_cast<std::size_t>(e.to)];
        if (a >= 0 && b >= 0 && comp[static_cast<std::size_t>(a)] != comp[static_cast<std::size_t>(b)])
            fed[static_cast<std::size_t>(comp[static_cast<std::size_t>(b)])] = true;
    }
    std::vector<int> reachable;
    for (int i = 0; i < n; ++i)
        if (local[static_cast<std::size_t>(i)] < 0) reachable.push_back(i);
    // One edge per source group, from the reachable robot nearest to any member.
    std::vector<std::optional<Edge>> pick(static_cast<std::size_t>(count));
    std::vector<double> best(static_cast<std::size_t>(count), 0.0);
    for (int u : c1.unreachable) {  // increasing robot order: ties keep the smaller indices
        const auto c = static_cast<std::size_t>(comp[static_cast<std::size_t>(local[static_cast<std::size_t>(u)])]);
        if (fed[c]) continue;
        for (int r : reachable) {
            const double d =
                distance(sc.formation[static_cast<std::size_t>(r)], sc.formation[static_cast<std::size_t>(u)]);
            if (!pick[c] || d < best[c]) pick[c] = Edge{r, u}, best[c] = d;
        }
    }
    std::vector<Edge> out;
    for (const auto& e : pick)
        if (e) out.push_back(*e);
    std::sort(out.begin(), out.end(),
              [](const Edge& a, const Edge& b) { return std::pair(a.to, a.from) < std::pair(b.to, b.from); });
    return out;
}

EdgeRanking rankEdges(const Scenario& sc, int top, int threads, const std::atomic<bool>* cancel,
                      const std::function<void(int, int)>& progress) {
    requireValid(sc);
    const int n = sc.robotCount();
    if (n > kImproveMaxRobots) {
        EdgeRanking out;
        out.computed = false;
        out.note = "not computed above " + std::to_string(kImproveMaxRobots) + " robots (n = " + std::to_string(n) +
                   "; one Theorem 1 sum per candidate edge)";
        return out;
    }
    std::set<std::pair<int, int>> present;
    for (const Edge& e : sc.edges) present.insert({e.from, e.to});
    std::vector<Edge> additions;
    for (int i = 1; i < n; ++i) {  // into followers only: the leader ignores its in-edges
        std::vector<int> from;
        for (int j = 0; j < n; ++j)
            if (j != i && !present.count({j, i})) from.push_back(j);
        if (n > kImproveAllPairsRobots && static_cast<int>(from.size()) > kImproveNearest) {
            const Vec2 pi = sc.formation[static_cast<std::size_t>(i)];
            std::partial_sort(from.begin(), from.begin() + kImproveNearest, from.end(), [&](int a, int b) {
                const double da = distance(sc.formation[static_cast<std::size_t>(a)], pi);
                const double db = distance(sc.formation[static_cast<std::size_t>(b)], pi);
                return da != db ? da < db : a < b;
            });
            from.resize(kImproveNearest);
            std::sort(from.begin(), from.end());
        }
        for (int j : from) additions.push_back({j, i});
    }
    std::vector<Edge> removals;
    for (const auto& [j, i] : present)
        if (i != 0) removals.push_back({j, i});

    EdgeRanking out;
    out.candidates = static_cast<int>(additions.size());
    {
        Report r;
        quickStage(sc, -1, r);
        denseStage(sc, r, {});
        out.theorem1Bound = r.theorem1Bound;
        if (!r.theorem1Bound) {
            const std::string premise = r.theorem1Note.rfind("not guaranteed: ", 0) == 0
                                            ? r.theorem1Note.substr(std::string("not guaranteed: ").size())
                                            : r.theorem1Note;
            out.boundNote = premise.empty() ? r.theorem1.reason : premise;
        }
    }
    std::vector<EdgeEffect> added(additions.size()), removed(removals.size());
    const int total = static_cast<int>(additions.size() + removals.size());
    std::atomic<int> done{0};
    detail::onThreads(threads, [&] {
        tbb::parallel_for(std::size_t{0}, additions.size() + removals.size(), [&](std::size_t k) {
            if (cancel && cancel->load()) throw Cancelled();
            Scenario changed = sc;
            if (k < additions.size()) {
                changed.edges.push_back(additions[k]);  // as a file with the edge appended
                added[k] = effectOf(changed, additions[k], cancel);
            } else {
                const Edge e = removals[k - additions.size()];
                std::erase_if(changed.edges, [&](const Edge& x) { return x == e; });
                removed[k - additions.size()] = effectOf(changed, e, cancel);
            }
            const int d = ++done;
            if (progress) progress(d, total);
        });
    });
    // Improvements only: a bound lower than the graph's own by more than
    // kImproveRelative (a change at the series' rounding is not a suggestion).
    if (out.theorem1Bound)
        std::erase_if(added, [&](const EdgeEffect& e) {
            return !(e.theorem1Bound && *e.theorem1Bound < *out.theorem1Bound * (1.0 - kImproveRelative));
        });
    out.additions = bestOf(std::move(added), top);
    out.removals = bestOf(std::move(removed), top);
    // The kept suggestions with a run: Theorem 1 is guaranteed only where sat never acts.
    auto premises = [&](EdgeEffect& e, bool add) {
        Scenario changed = sc;
        if (add)
            changed.edges.push_back(e.edge);
        else
            std::erase_if(changed.edges, [&](const Edge& x) { return x == e.edge; });
        Report r;
        quickStage(changed, -1, r);
        PipelineHooks hooks;
        hooks.cancel = cancel;
        runStage(changed, r, hooks);
        r.theorem1.finite = e.theorem1Bound.has_value();
        applyTheorem1Premises(changed, r);
        e.guaranteed = r.theorem1Guaranteed;
        e.note = r.theorem1Note;
    };
    detail::onThreads(threads, [&] {
        tbb::parallel_for(std::size_t{0}, out.additions.size() + out.removals.size(), [&](std::size_t k) {
            if (k < out.additions.size())
                premises(out.additions[k], true);
            else
                premises(out.removals[k - out.additions.size()], false);
        });
    });
    return out;
}

}  // namespace formation
