#include "theorem1_series.h"

#include "formation/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation::detail {

Recurrence buildRecurrence(const Scenario& sc, const Topology& topo) {
    const int n = sc.robotCount();
    Recurrence r;
    const ControlLaw& law = lawOf(sc.controller);
    r.proposed = law.theorem1HasMemory();
    r.cols = r.proposed ? 2 * n : n;
    std::vector<Eigen::Triplet<double>> tb, tc;
    tb.emplace_back(0, 0, 1.0);  // leader row: x_1(t+1) = x_1(t) + d_1(t)
    for (int i = 1; i < n; ++i) {
        const int deg = topo.degree(i);
        if (deg == 0) {
            tb.emplace_back(i, i, 1.0);
            continue;
        }  // u-tilde_i = 0
        const SeriesRow row = law.theorem1Row(deg, sc.controller);
        tb.emplace_back(i, i, row.self);  // (9): I - kappa (DL)_ii; (5): 1 - k |N_i|
        for (int j : topo.in(i)) {
            tb.emplace_back(i, j, row.neighbour);  // (9): (DA)_ij - kappa (DL)_ij; (5): k
            if (r.proposed) tc.emplace_back(i, j, row.memory);  // (9): (DA)_ij
        }
    }
    r.b.resize(n, n);
    r.c.resize(n, n);
    r.b.setFromTriplets(tb.begin(), tb.end());
    r.c.setFromTriplets(tc.begin(), tc.end());
    return r;
}

int termLimit(const Scenario& sc, const Theorem1Options& opt) {
    return opt.maxTerms > 0 ? opt.maxTerms : theorem1TermLimit(sc);
}

bool tooLarge(const Scenario& sc, Theorem1Result& res) {
    const int n = sc.robotCount();
    if (n <= kMaxColumnsSize) return false;
    res.reason = "not computed: " + std::to_string(n) + " robots exceed the analysis limit of " +
                 std::to_string(kMaxColumnsSize);
    return true;
}

bool uncertifiable(const Scenario& sc, const Topology& topo, Theorem1Result& res) {
    const int n = sc.robotCount();
    // Breadth-first search from robot 1 along j -> i (robot i observes j).
    std::vector<std::vector<int>> out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        for (int j : topo.in(i)) out[static_cast<std::size_t>(j)].push_back(i);
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    std::vector<int> queue{0};
    if (n > 0) seen[0] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q)
        for (int i : out[static_cast<std::size_t>(queue[q])])
            if (!seen[static_cast<std::size_t>(i)]) {
                seen[static_cast<std::size_t>(i)] = 1;
                queue.push_back(i);
            }
    for (int i = 1; i < n; ++i) {
        if (seen[static_cast<std::size_t>(i)]) continue;
        res.reason = "not certified: robot 1 cannot reach robot " + std::to_string(i + 1) + " ((C1) fails), so row " +
                     std::to_string(i + 1) + " of F*^l never involves the leader and ||F*^l - Pi|| >= 1 for every l";
        return true;
    }
    return false;
}

SeriesStopRule::Verdict SeriesStopRule::add(int l, double term, double en, Theorem1Result& res) {
    if (!std::isfinite(term) || !std::isfinite(en) || en > 1e12) {
        res.terms = l + 1;
        res.partialSum = prefix_.back();
        res.reason = "F*^l diverges: ||F*^l|| exceeds 1e12 at l = " + std::to_string(l + 1) + " (check (C1) and (C2))";
        return Verdict::Done;
    }
    prefix_.push_back(prefix_.back() + term);
    eNorm_.push_back(en);
    const int count = l + 1;  // terms summed: P_0 .. P_l
    res.terms = count;
    res.partialSum = prefix_.back();
    if (term == 0.0 && en == 0.0) {  // G^{l+1} = Pi exactly: every later term is zero
        res.finite = true;
        res.tailBound = 0.0;
        res.sum = res.partialSum;
        return Verdict::Done;
    }
    // P_{l+km} = E_m^k P_l: with rho = ||E_m|| < 1 the tail after `count` terms
    // is at most rho / (1 - rho) times the sum of the last m terms.
    double best = std::numeric_limits<double>::infinity();
    for (int m : {count, (count + 1) / 2, (count + 3) / 4, (count + 7) / 8}) {
        if (m < 1 || m > count) continue;
        const double rho = eNorm_[static_cast<std::size_t>(m)];
        if (rho >= 1.0) continue;
        const double window = prefix_[static_cast<std::size_t>(count)] - prefix_[static_cast<std::size_t>(count - m)];
        best = std::min(best, window * rho / (1.0 - rho));
    }
    res.tailBound = best;
    if (best <= opt_.tolerance * std::max(1.0, res.partialSum)) {
        res.finite = true;
        res.sum = res.partialSum + best;
        return Verdict::Done;
    }
    if (opt_.progress && (l % 16) == 0 && !opt_.progress(count, best)) throw Cancelled();
    return Verdict::Continue;
}

void SeriesStopRule::giveUp(int maxTerms, Theorem1Result& res) const {
    if (std::isfinite(res.tailBound) && res.terms > 0) {
        // Certified, only less tight than asked: partial sum + a proven tail.
        res.finite = true;
        res.sum = res.partialSum + res.tailBound;
        return;
    }
    // Not "diverges": the series may converge more slowly than the budget
    // allows (||F*^l - Pi|| still >= 1 at the last term), so say only what is known.
    res.reason = "not certified within " + std::to_string(maxTerms) +
                 " terms: ||F*^l - Pi|| = " + formatValue(eNorm_.back()) +
                 " at the last term, so no tail bound yet (F*^l may still converge, more slowly than the "
                 "term budget allows, or not at all: check (C1) and (C2))";
}

}  // namespace formation::detail

namespace formation {

int theorem1TermLimit(const Scenario& sc) {
    // Multiply-adds per term of U_{l+1} = B U_l - C U_{l-1}: (nnz B + nnz C) x columns (padded to 16).
    const double n = sc.robotCount();
    const double cols = (lawOf(sc.controller).theorem1HasMemory() ? 2.0 : 1.0) * n;
    const double perTerm = (n + 2.0 * static_cast<double>(sc.edges.size())) * (std::ceil(cols / 16.0) * 16.0);
    const double terms = kTheorem1Work / std::max(perTerm, 1.0);
    return static_cast<int>(std::clamp(terms, 20000.0, 2e6));
}

}  // namespace formation
