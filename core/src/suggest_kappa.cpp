// kappa advice (formation/suggest.h; docs/analysis.md, "Suggestions"): the
// eigenvalues of D_f A_f do not depend on kappa, so rho(M) at any kappa is
// cheap (settling.cpp); the Theorem 1 bound is one series per kappa. A
// 48-point log grid over (0, kappa_max) brackets the answer, which bisection
// (on a constraint's boundary) or golden-section search (inside) refines to
// 1e-4 relative.

#include "formation/error.h"
#include "formation/pipeline.h"
#include "formation/suggest.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace formation {

namespace {

constexpr int kGrid = 48;
constexpr double kRelative = 1e-5;  // refine until the bracket is below this (the answer: 1e-4)

class KappaSearch {
public:
    KappaSearch(const Scenario& sc, const C2Result& c2, double ebar, const std::atomic<bool>* cancel)
        : sc_(sc), c2_(c2), ebar_(ebar), cancel_(cancel) {}

    double rho(double kappa) const {
        Scenario s = sc_;
        s.controller.kappa = kappa;
        return trackingSpectralRadius(s, c2_).value_or(INFINITY);
    }
    /// The Theorem 1 bound (21) at kappa; +inf when the series is not finite.
    double bound(double kappa) {
        if (cancel_ && cancel_->load()) throw Cancelled();
        Scenario s = sc_;
        s.controller.kappa = kappa;
        Theorem1Options t1;
        t1.cancel = cancel_;
        const Theorem1Result r = theorem1Sum(s, t1);
        ++evaluations;
        return r.finite ? (1.0 + r.sum) * ebar_ : INFINITY;
    }
    /// The last kappa in [good, bad] (or [bad, good]) where ok() holds, by bisection.
    template <class Ok>
    static double boundary(double good, double bad, Ok ok) {
        while (std::abs(bad - good) > kRelative * std::abs(good)) {
            const double mid = 0.5 * (good + bad);
            (ok(mid) ? good : bad) = mid;
        }
        return good;
    }
    /// Golden-section minimum of f on [a, b] among points where ok() holds, starting from `best`.
    template <class F, class Ok>
    static double golden(double a, double b, double best, F f, Ok ok) {
        const double g = 0.5 * (std::sqrt(5.0) - 1.0);
        double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
        while (b - a > kRelative * a) {
            if (fc <= fd)
                b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
            else
                a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
        }
        const double m = fc <= fd ? c : d;
        return ok(m) && f(m) < f(best) ? m : best;
    }

    int evaluations = 0;

private:
    const Scenario& sc_;
    const C2Result& c2_;
    double ebar_;
    const std::atomic<bool>* cancel_;
};

/// The figures `analyze` prints at kappa (quick and dense stages), and whether
/// Theorem 1 is guaranteed there (a run: sat must never act).
struct Figures {
    std::optional<double> bound, rho, peak;
    std::optional<int> settling, rate;
    bool guaranteed = false;
    std::string note;
};
Figures figuresAt(const Scenario& sc, double kappa, const std::atomic<bool>* cancel) {
    Scenario s = sc;
    s.controller.kappa = kappa;
    Report r;
    quickStage(s, -1, r);
    PipelineHooks hooks;
    hooks.cancel = cancel;
    runStage(s, r, hooks);
    denseStage(s, r, hooks);
    return {r.theorem1Bound,      r.rhoM,        r.transientPeak, r.settlingSteps, r.rateSteps,
            r.theorem1Guaranteed, r.theorem1Note};
}

/// Worst-case settling steps at kappa (quick: no series, no run); INT_MAX when it never settles.
int worstSteps(const Scenario& sc, double kappa, const C2Result& c2) {
    Scenario s = sc;
    s.controller.kappa = kappa;
    const auto rho = trackingSpectralRadius(s, c2);
    return worstCaseSettling(s, rho).steps.value_or(std::numeric_limits<int>::max());
}

/// Theorem 1 guaranteed at kappa: (C1), (C2) and the premises of a run
/// (sat never acts; applyTheorem1Premises), memoized.
class Guarantee {
public:
    Guarantee(const Scenario& sc, const std::atomic<bool>* cancel) : sc_(sc), cancel_(cancel) {}
    bool operator()(double kappa) {
        const auto it = memo_.find(kappa);
        if (it != memo_.end()) return it->second;
        Scenario s = sc_;
        s.controller.kappa = kappa;
        Report r;
        quickStage(s, -1, r);
        PipelineHooks hooks;
        hooks.cancel = cancel_;
        runStage(s, r, hooks);
        r.theorem1.finite = true;  // the premises only: the series is judged by the caller's bound
        applyTheorem1Premises(s, r);
        return memo_[kappa] = r.theorem1Guaranteed;
    }

private:
    const Scenario& sc_;
    const std::atomic<bool>* cancel_;
    std::map<double, bool> memo_;
};

/// The kappa where rho(M) <= rhoT (the rate, necessary for the worst case since
/// ||T^t|| >= rho^t): a fine scan of the cheap rho, every local minimum of rho
/// refined by golden section (a feasible dip narrower than the scan is found),
/// and each interval's ends by bisection. Returns [lo, hi] intervals.
std::vector<std::pair<double, double>> rateIntervals(KappaSearch& search, double km, double rhoT) {
    constexpr int kScan = 2048;
    std::vector<double> k(kScan), r(kScan);
    for (int g = 0; g < kScan; ++g) {
        const auto u = static_cast<std::size_t>(g);
        k[u] = km * std::exp(std::log(1e-4) * (1.0 - static_cast<double>(g) / (kScan - 1))) *
               (g == kScan - 1 ? 1.0 - 1e-4 : 1.0);
        r[u] = search.rho(k[u]);
    }
    auto ok = [&](double x) { return search.rho(x) <= rhoT; };
    std::vector<std::pair<double, double>> out;
    auto add = [&](double inside, double lo, double hi) {
        const double a = ok(lo) ? lo : KappaSearch::boundary(inside, lo, ok);
        const double b = ok(hi) ? hi : KappaSearch::boundary(inside, hi, ok);
        if (!out.empty() && a <= out.back().second)
            out.back().second = std::max(out.back().second, b);
        else
            out.push_back({a, b});
    };
    for (int g = 0; g < kScan; ++g) {
        const auto u = static_cast<std::size_t>(g);
        const double lo = k[g > 0 ? u - 1 : u], hi = k[g + 1 < kScan ? u + 1 : u];
        if (r[u] <= rhoT) {
            add(k[u], lo, hi);
        } else if (g > 0 && g + 1 < kScan && r[u] <= r[u - 1] && r[u] <= r[u + 1]) {
            const double m = KappaSearch::golden(
                lo, hi, k[u], [&](double x) { return search.rho(x); }, [](double) { return true; });
            if (ok(m)) add(m, lo, hi);
        }
    }
    return out;
}

}  // namespace

KappaAdvice adviseKappa(const Scenario& sc, const KappaTarget& target, const std::atomic<bool>* cancel) {
    if (target.maxSettling.has_value() == target.maxBound.has_value())
        throw InputError("suggest", "give exactly one target: --max-settling T or --max-bound X");
    if (target.maxSettling && *target.maxSettling < 1)
        throw InputError("--max-settling", "must be at least 1, got " + std::to_string(*target.maxSettling));
    if (target.maxBound && !(*target.maxBound > 0.0 && std::isfinite(*target.maxBound)))
        throw InputError("--max-bound", "must be finite and > 0, got " + formatValue(*target.maxBound));
    Report r;
    quickStage(sc, -1, r);
    KappaAdvice a;
    a.current = sc.controller.kappa;
    a.kappaMax = r.c2.kappaMax;
    if (lawOf(sc.controller).id() != Law::Proposed) {
        a.applicable = false;
        a.note = std::string("the ") + lawOf(sc.controller).key() + " law " + lawOf(sc.controller).equation() +
                 " has no kappa";
        return a;
    }
    {
        const Figures now = figuresAt(sc, sc.controller.kappa, cancel);
        a.currentBound = now.bound;
        a.currentSettling = now.settling;
        a.currentRate = now.rate;
    }
    if (!r.c2.computed || !a.kappaMax || *a.kappaMax <= 0.0) {
        a.note = r.c2.computed ? "(C2) holds for no kappa (kappa_max = 0)" : "(C2) not computed: " + r.c2.note;
        return a;
    }
    KappaSearch search(sc, r.c2, r.quantizationErrorBound, cancel);
    const double km = *a.kappaMax;
    std::vector<double> grid(kGrid), bounds(kGrid);
    for (int g = 0; g < kGrid; ++g)  // log-spaced over [1e-4, 1 - 1e-4] * kappa_max
        grid[static_cast<std::size_t>(g)] = km *
                                            std::exp(std::log(1e-4) * (1.0 - static_cast<double>(g) / (kGrid - 1))) *
                                            (g == kGrid - 1 ? 1.0 - 1e-4 : 1.0);
    tbb::parallel_for(0, kGrid, [&](int g) {
        KappaSearch local(sc, r.c2, r.quantizationErrorBound, cancel);
        bounds[static_cast<std::size_t>(g)] = local.bound(grid[static_cast<std::size_t>(g)]);
    });
    search.evaluations += kGrid;

    std::optional<double> best;
    Guarantee guaranteed(sc, cancel);
    if (target.maxSettling) {
        // Feasible: the worst-case settling_steps <= T. The rate is necessary
        // (ceil(ln 0.01 / ln rho) <= worst case), so the worst case is sampled
        // only inside the intervals where rho(M) <= 0.01^(1/T); objective: the
        // smallest bound among the feasible kappa where Theorem 1 is guaranteed.
        const int T = *target.maxSettling;
        const double rhoT = std::pow(0.01, 1.0 / T);
        auto steps = [&](double k) {
            if (!target.rate) return worstSteps(sc, k, r.c2);
            return settlingStepsOf(search.rho(k)).value_or(std::numeric_limits<int>::max());
        };
        auto feasible = [&](double k) { return steps(k) <= T; };
        std::vector<double> cand;  // feasible samples, ascending
        int fastest = std::numeric_limits<int>::max();
        for (const auto& [lo, hi] : rateIntervals(search, km, rhoT)) {
            constexpr int kSamples = 64;
            std::vector<double> ks;
            for (int q = 0; q <= kSamples; ++q) ks.push_back(lo + (hi - lo) * q / kSamples);
            std::vector<int> w(ks.size());
            for (std::size_t q = 0; q < ks.size(); ++q) w[q] = steps(ks[q]);
            // Where the worst case crosses T between two samples, the crossing itself.
            for (std::size_t q = 0; q + 1 < ks.size(); ++q) {
                if ((w[q] <= T) != (w[q + 1] <= T)) {
                    const bool left = w[q] <= T;
                    cand.push_back(KappaSearch::boundary(left ? ks[q] : ks[q + 1], left ? ks[q + 1] : ks[q], feasible));
                }
            }
            // The fastest sample, refined between its neighbours (a dip below T narrower than the samples).
            const auto best = static_cast<std::size_t>(std::min_element(w.begin(), w.end()) - w.begin());
            if (w[best] > T && best > 0 && best + 1 < ks.size()) {
                double a0 = ks[best - 1], b0 = ks[best + 1];
                for (int round = 0; round < 3 && w[best] > T; ++round) {
                    for (int q = 1; q < 16; ++q) {
                        const double x = a0 + (b0 - a0) * q / 16;
                        const int wx = steps(x);
                        fastest = std::min(fastest, wx);
                        if (wx <= T) cand.push_back(x);
                    }
                    if (!cand.empty()) break;
                    const double c0 = ks[best], h = (b0 - a0) / 16;
                    a0 = c0 - h, b0 = c0 + h;
                }
            }
            for (std::size_t q = 0; q < ks.size(); ++q) {
                fastest = std::min(fastest, w[q]);
                if (w[q] <= T) cand.push_back(ks[q]);
            }
        }
        std::sort(cand.begin(), cand.end());
        cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
        // Smallest bound first; the first where Theorem 1 is guaranteed wins.
        std::vector<std::pair<double, double>> byBound;
        for (double k : cand) byBound.push_back({search.bound(k), k});
        std::stable_sort(byBound.begin(), byBound.end(), [](auto x, auto y) { return x.first < y.first; });
        for (const auto& [b, k] : byBound) {
            if (!std::isfinite(b)) break;
            if (guaranteed(k)) {
                best = k;
                break;
            }
        }
        if (!best && !byBound.empty() && std::isfinite(byBound.front().first)) {
            a.note = "no kappa that settles within " + std::to_string(T) +
                     " steps has Theorem 1 guaranteed (sat acts in the run or a premise fails)";
            a.evaluations = search.evaluations;
            return a;
        }
        if (!best && fastest != std::numeric_limits<int>::max() && cand.empty())
            a.note = "no kappa in (0, kappa_max) meets the target: the fastest found settles in " +
                     std::to_string(fastest) + " steps (worst case)";
        if (best) {
            // Towards a smaller bound: bisection onto the edge of the feasible, guaranteed set.
            auto okg = [&](double k) { return feasible(k) && guaranteed(k); };
            const double here = search.bound(*best);
            for (const double dir : {-1.0, 1.0}) {
                const double step = 0.02 * *best;
                const double probe = *best + dir * step;
                if (probe <= 0.0 || probe >= km) continue;
                if (search.bound(probe) < here && !okg(probe)) {
                    const double edge = KappaSearch::boundary(*best, probe, okg);
                    if (search.bound(edge) < search.bound(*best)) best = edge;
                }
            }
        }
    } else {
        // Feasible: bound <= X (a series each); objective: the smallest rho (cheap).
        const double X = *target.maxBound;
        // Only where Theorem 1 is guaranteed (sat never acts in the run).
        auto ok = [&](double k) { return search.bound(k) <= X && guaranteed(k); };
        std::optional<int> pick;
        bool anyBound = false;
        for (int g = 0; g < kGrid; ++g) {
            if (!(bounds[g] <= X)) continue;
            anyBound = true;
            if (guaranteed(grid[g]) && (!pick || search.rho(grid[g]) < search.rho(grid[*pick]))) pick = g;
        }
        if (anyBound && !pick)
            a.note = "no kappa with E <= " + formatValue(X) +
                     " has Theorem 1 guaranteed (sat acts in the run or a premise fails)";
        if (pick) {
            const int g = *pick;
            best = grid[g];
            const double here = search.rho(grid[g]);
            const bool rightLower = g + 1 < kGrid && search.rho(grid[g + 1]) < here;
            const bool leftLower = g > 0 && search.rho(grid[g - 1]) < here;
            if (rightLower && !ok(grid[g + 1]))
                best = KappaSearch::boundary(grid[g], grid[g + 1], ok);
            else if (leftLower && !ok(grid[g - 1]))
                best = KappaSearch::boundary(grid[g], grid[g - 1], ok);
            else {
                const double lo = g > 0 ? grid[g - 1] : grid[g], hi = g + 1 < kGrid ? grid[g + 1] : grid[g];
                if (hi > lo)
                    best = KappaSearch::golden(
                        lo, hi, *best, [&](double k) { return search.rho(k); }, ok);
            }
        }
    }
    a.evaluations = search.evaluations;
    if (!best) {
        if (a.note.empty()) a.note = "no kappa in (0, kappa_max) meets the target";
        return a;
    }
    a.best = *best;
    const Figures f = figuresAt(sc, *best, cancel);
    a.theorem1Bound = f.bound;
    a.settlingSteps = f.settling;
    a.rateSteps = f.rate;
    a.transientPeak = f.peak;
    a.rho = f.rho;
    a.guaranteed = f.guaranteed;
    if (!f.guaranteed && a.note.empty()) a.note = f.note;
    return a;
}

}  // namespace formation
