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

/// The figures `analyze` prints at kappa (quick and dense stages).
void figuresAt(const Scenario& sc, double kappa, std::optional<double>& bound, std::optional<int>& settling,
               std::optional<double>* rho = nullptr) {
    Scenario s = sc;
    s.controller.kappa = kappa;
    Report r;
    quickStage(s, -1, r);
    denseStage(s, r, {});
    bound = r.theorem1Bound;
    settling = r.settlingSteps;
    if (rho) *rho = r.rhoM;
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
    figuresAt(sc, sc.controller.kappa, a.currentBound, a.currentSettling);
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
    if (target.maxSettling) {
        // Feasible: settling_steps <= T, i.e. rho(M) <= 0.01^(1/T) (cheap); objective: the bound.
        const double rhoT = std::pow(0.01, 1.0 / *target.maxSettling);
        auto ok = [&](double k) { return search.rho(k) <= rhoT; };
        std::optional<int> pick;
        for (int g = 0; g < kGrid; ++g)
            if (ok(grid[g]) && std::isfinite(bounds[g]) && (!pick || bounds[g] < bounds[*pick])) pick = g;
        if (pick) {
            const int g = *pick;
            best = grid[g];
            if (g > 0 && !ok(grid[g - 1])) {
                // The bracket's left end is infeasible: the best may be at the constraint's boundary.
                const double edge = KappaSearch::boundary(grid[g], grid[g - 1], ok);
                if (search.bound(edge) <= bounds[g]) best = edge;
            } else {
                const double lo = g > 0 ? grid[g - 1] : grid[g], hi = g + 1 < kGrid ? grid[g + 1] : grid[g];
                if (hi > lo)
                    best = KappaSearch::golden(
                        lo, hi, *best, [&](double k) { return ok(k) ? search.bound(k) : INFINITY; }, ok);
            }
        }
    } else {
        // Feasible: bound <= X (a series each); objective: the smallest rho (cheap).
        const double X = *target.maxBound;
        auto ok = [&](double k) { return search.bound(k) <= X; };
        std::optional<int> pick;
        for (int g = 0; g < kGrid; ++g)
            if (bounds[g] <= X && (!pick || search.rho(grid[g]) < search.rho(grid[*pick]))) pick = g;
        if (pick) {
            const int g = *pick;
            best = grid[g];
            const double here = search.rho(grid[g]);
            const bool rightLower = g + 1 < kGrid && search.rho(grid[g + 1]) < here;
            const bool leftLower = g > 0 && search.rho(grid[g - 1]) < here;
            if (rightLower && !(bounds[g + 1] <= X))
                best = KappaSearch::boundary(grid[g], grid[g + 1], ok);
            else if (leftLower && !(bounds[g - 1] <= X))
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
        a.note = "no kappa in (0, kappa_max) meets the target";
        return a;
    }
    a.best = *best;
    figuresAt(sc, *best, a.theorem1Bound, a.settlingSteps, &a.rho);
    return a;
}

}  // namespace formation
