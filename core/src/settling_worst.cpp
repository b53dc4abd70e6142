// The certified worst-case settling of the twin's tracking error
// (docs/analysis.md, "Settling"): the first t after which ||T^t||_inf <= 0.01
// holds for every later t, T = M of (12) for (9) and I - k L_ff for (5), and
// the transient peak max_t ||T^t||_inf.
//
// T is the followers' block of G of (22) (the leader's row of G is e_1, so
// dropping its column does not change the followers' part of G^t). Row i of
// the top block of T^t is [a_t, b_t] with the recurrence of the Theorem 1 rows
// (core/src/theorem1_rows.cpp): a_0 = e_i, a_{-1} = 0,
// a_{t+1} = a_t B - a_{t-1} C, b_t = -a_{t-1} C, a_t non-zero only on the
// follower ancestors of i. The bottom block rows of T^t are the top rows of
// T^{t-1} (t >= 1), so ||T^t|| = max(top_t, top_{t-1}) with top_t the largest
// row sum of [a_t, b_t]; for (5) there is no memory and ||T^t|| = top_t.
//
// Certificate: let m >= 1 be the first t with ||T^m|| <= 1. Once the m norms
// at t = H-m+1..H are all <= 0.01, every t > H is s + k m with s in that
// window and k >= 1, and ||T^t|| <= ||T^m||^k ||T^s|| <= 0.01. So the norms up
// to H decide the settling time and the peak exactly.

#include "formation/analysis.h"
#include "formation/controller.h"
#include "theorem1_series.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace formation {

namespace {

/// One follower row: its local pattern over the follower ancestors and its state.
struct Row {
    std::vector<int> start, col;  ///< local CSR of B and C restricted to the ancestors
    std::vector<double> vb, vc;
    std::vector<double> a, cPrev;  ///< a_t and c_{t-1} = a_{t-1} C
};

/// Follower ancestors of i (i first), BFS along in-edges, leader excluded.
std::vector<int> followerAncestors(const Topology& topo, int i, std::vector<int>& mark) {
    std::vector<int> out{i};
    mark[static_cast<std::size_t>(i)] = 0;
    for (std::size_t q = 0; q < out.size(); ++q)
        for (int j : topo.in(out[q]))
            if (j != 0 && mark[static_cast<std::size_t>(j)] < 0) {
                mark[static_cast<std::size_t>(j)] = static_cast<int>(out.size());
                out.push_back(j);
            }
    return out;
}

}  // namespace

WorstSettling worstCaseSettling(const Scenario& sc, std::optional<double> rho, double workLimit) {
    WorstSettling w;
    const int n = sc.robotCount();
    if (n < 2) {
        w.steps = 0;
        w.peak = 0.0;
        w.computed = true;
        return w;
    }
    if (rho && *rho >= 1.0) {
        w.note = "never settles: rho(M) >= 1";
        return w;
    }
    const Topology topo = Topology::fromEdges(n, sc.edges);
    const detail::Recurrence rec = detail::buildRecurrence(sc, topo);
    const bool memory = rec.proposed;
    std::vector<Row> rows(static_cast<std::size_t>(n - 1));
    std::vector<int> mark(static_cast<std::size_t>(n), -1);
    double costPerTerm = 0.0;
    for (int i = 1; i < n; ++i) {
        Row& r = rows[static_cast<std::size_t>(i - 1)];
        const std::vector<int> members = followerAncestors(topo, i, mark);
        const int m = static_cast<int>(members.size());
        r.start.assign(static_cast<std::size_t>(m) + 1, 0);
        for (int p = 0; p < m; ++p) {
            const int k = members[static_cast<std::size_t>(p)];
            detail::SparseRows::InnerIterator ib(rec.b, k);
            detail::SparseRows::InnerIterator ic(rec.c, k);
            // B and C share the pattern off the diagonal (C has no diagonal); merge by column.
            while (ib || ic) {
                const int jb = ib ? static_cast<int>(ib.col()) : n, jc = ic ? static_cast<int>(ic.col()) : n;
                const int j = std::min(jb, jc);
                if (j != 0) {  // the leader's column is not part of T
                    r.col.push_back(mark[static_cast<std::size_t>(j)]);
                    r.vb.push_back(jb == j ? ib.value() : 0.0);
                    r.vc.push_back(jc == j ? ic.value() : 0.0);
                }
                if (jb == j) ++ib;
                if (jc == j) ++ic;
            }
            r.start[static_cast<std::size_t>(p) + 1] = static_cast<int>(r.col.size());
        }
        for (int k : members) mark[static_cast<std::size_t>(k)] = -1;
        r.a.assign(static_cast<std::size_t>(m), 0.0);
        r.a[0] = 1.0;
        r.cPrev.assign(static_cast<std::size_t>(m), 0.0);
        costPerTerm += static_cast<double>(r.col.size() + static_cast<std::size_t>(m));
    }
    const int maxTerms = static_cast<int>(std::clamp(workLimit / std::max(1.0, costPerTerm), 1000.0, 2e6));

    // norms[t] = ||T^t||_inf; top of t = 0 is 1 (a_0 = e_i, b_0 = 0), so is ||T^0|| = ||I||.
    std::vector<double> norms{1.0};
    double prevTop = 1.0;
    int contraction = -1;  // m: the first t >= 1 with ||T^t|| <= 1
    int lastAbove = 0;  // the last t with ||T^t|| > 0.01
    std::vector<double> next, c;
    for (int t = 1; t <= maxTerms; ++t) {
        double top = 0.0;
        for (Row& r : rows) {
            const int m = static_cast<int>(r.a.size());
            next.assign(static_cast<std::size_t>(m), 0.0);
            c.assign(static_cast<std::size_t>(m), 0.0);
            for (int p = 0; p < m; ++p) {
                const double ap = r.a[static_cast<std::size_t>(p)];
                if (ap == 0.0) continue;
                for (int e = r.start[static_cast<std::size_t>(p)]; e < r.start[static_cast<std::size_t>(p) + 1]; ++e) {
                    next[static_cast<std::size_t>(r.col[static_cast<std::size_t>(e)])] +=
                        ap * r.vb[static_cast<std::size_t>(e)];
                    c[static_cast<std::size_t>(r.col[static_cast<std::size_t>(e)])] +=
                        ap * r.vc[static_cast<std::size_t>(e)];
                }
            }
            double sum = 0.0;
            for (int q = 0; q < m; ++q) {
                const auto uq = static_cast<std::size_t>(q);
                const double an = memory ? next[uq] - r.cPrev[uq] : next[uq];  // a_t
                sum += std::fabs(an);
                if (memory) sum += std::fabs(c[uq]);  // b_t = -a_{t-1} C
                r.a[uq] = an;
                r.cPrev[uq] = c[uq];
            }
            top = std::max(top, sum);
        }
        const double norm = memory ? std::max(top, prevTop) : top;
        prevTop = top;
        norms.push_back(norm);
        if (!std::isfinite(norm) || norm > 1e12) {
            w.note = "never settles: ||T^t|| grows";
            return w;
        }
        if (norm > 0.01) lastAbove = t;
        if (contraction < 0 && norm <= 1.0) contraction = t;
        if (contraction > 0 && t - lastAbove >= contraction) {
            w.computed = true;
            w.steps = lastAbove + 1;
            w.peak = *std::max_element(norms.begin(), norms.end());
            w.horizon = t;
            return w;
        }
    }
    w.note = "not certified within " + std::to_string(maxTerms) + " steps (rho(M) too close to 1)";
    return w;
}

}  // namespace formation
