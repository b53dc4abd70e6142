#include "theorem1_series.h"

#include "formation/error.h"

#include <cmath>
#include <limits>
#include <sstream>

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
        if (deg == 0) { tb.emplace_back(i, i, 1.0); continue; }  // u-tilde_i = 0
        const SeriesRow row = law.theorem1Row(deg, sc.controller);
        tb.emplace_back(i, i, row.self);                     // (9): I - kappa (DL)_ii; (5): 1 - k |N_i|
        for (int j : topo.in(i)) {
            tb.emplace_back(i, j, row.neighbour);            // (9): (DA)_ij - kappa (DL)_ij; (5): k
            if (r.proposed) tc.emplace_back(i, j, row.memory);  // (9): (DA)_ij
        }
    }
    r.b.resize(n, n);
    r.c.resize(n, n);
    r.b.setFromTriplets(tb.begin(), tb.end());
    r.c.setFromTriplets(tc.begin(), tc.end());
    return r;
}

bool tooLarge(const Scenario& sc, Theorem1Result& res) {
    const int n = sc.robotCount();
    if (n <= kMaxDenseAnalysisSize) return false;
    res.reason = "not computed: " + std::to_string(n) + " robots exceed the analysis limit of " +
                 std::to_string(kMaxDenseAnalysisSize);
    return true;
}

SeriesStopRule::Verdict SeriesStopRule::add(int l, double term, double en, Theorem1Result& res) {
    if (!std::isfinite(term) || !std::isfinite(en) || en > 1e12) {
        res.terms = l + 1;
        res.partialSum = prefix_.back();
        res.reason = "F*^l diverges: ||F*^l|| exceeds 1e12 at l = " + std::to_string(l + 1) +
                     " (check (C1) and (C2))";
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

void SeriesStopRule::giveUp(Theorem1Result& res) const {
    std::ostringstream s;
    s.precision(6);
    s << eNorm_.back();
    res.reason = "F*^l did not converge to its leader-following limit within " + std::to_string(opt_.maxTerms) +
                 " terms (||F*^l - Pi|| = " + s.str() + "); the bound is not finite or not certified";
}

} // namespace formation::detail
