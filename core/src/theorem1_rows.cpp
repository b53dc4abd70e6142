// Theorem 1, eqs. (21)-(22), row by row: the sum theorem1Sum() computes.
//
// The same series, recurrence and stop rule as theorem1SumColumns (tests/support/theorem1_columns.cpp; see its
// header comment for the reduction to G and why the stop rule is certified),
// but iterated on the rows of G^l instead of its columns. The inf-norm is a
// maximum over rows, and row i of G^l only involves the robots that reach i
// (its ancestors along the observation edges), so each row is a short vector
// that evolves on its own:
//
//   row i of the top block of G^l = [a_l, b_l],   a_0 = e_i, a_{-1} = 0,
//   a_{l+1} = a_l B - a_{l-1} C,   b_{l+1} = -a_l C      (proposed law)
//   a_{l+1} = a_l B,               no b                  (existing law)
//
// so with c_l = a_l C (one sparse product per term, sharing B's pattern):
//   row i of U_{l+1} - U_l:  ||a_{l+1} - a_l||_1 + ||c_l - c_{l-1}||_1,
//   row i of U_{l+1}:        ||a_{l+1} - e_1||_1 + ||c_l||_1.
// The maxima over rows feed detail::SeriesStopRule term by term exactly as in
// the column version. Rows are processed in passes of K terms (their state,
// a_l and c_{l-1} over the row's ancestors, is kept between passes), in
// parallel on oneTBB in the caller's arena (core/src/parallel.h: a sweep's or
// an estimate's thread count bounds them too); the maximum does not depend on
// the order, so the result does not depend on the number of threads.
//
// Cost per term: sum over rows of |ancestors| x (degree + 1), against
// n x 2n x (degree + 1) for the columns: a tree costs n x depth.

#include "formation/analysis.h"
#include "formation/controller.h"
#include "formation/error.h"
#include "theorem1_series.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

namespace formation {

namespace {

/// Rows below this many run on the calling thread.
constexpr std::size_t kParallelRows = 128;

/// B and C of the recurrence in one pattern: row k holds (column j, B_kj, C_kj).
struct Merged {
    std::vector<int> start, col;
    std::vector<double> vb, vc;
};

Merged merge(const detail::Recurrence& rec, int n) {
    Merged m;
    m.start.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int k = 0; k < n; ++k) {
        detail::SparseRows::InnerIterator ib(rec.b, k);
        detail::SparseRows::InnerIterator ic(rec.c, k);
        while (ib || ic) {
            const int jb = ib ? static_cast<int>(ib.col()) : n, jc = ic ? static_cast<int>(ic.col()) : n;
            const int j = std::min(jb, jc);
            m.col.push_back(j);
            m.vb.push_back(jb == j ? ib.value() : 0.0);
            m.vc.push_back(jc == j ? ic.value() : 0.0);
            if (jb == j) ++ib;
            if (jc == j) ++ic;
        }
        m.start[static_cast<std::size_t>(k) + 1] = static_cast<int>(m.col.size());
    }
    return m;
}

/// Rows in descending size (balance), with their ancestor counts and state offsets.
struct RowPlan {
    std::vector<int> rows;  ///< followers 1..n-1, largest ancestor set first
    std::vector<std::size_t> offset;  ///< state of rows[r] at offset[r] (size = its ancestor count)
    std::size_t total = 0;
};

/// Ancestors of i (robots that reach i, i included) in BFS order from i;
/// `mark` is all -1 on entry and on exit.
void ancestors(const Topology& topo, int i, std::vector<int>& mark, std::vector<int>& out) {
    out.clear();
    out.push_back(i);
    mark[static_cast<std::size_t>(i)] = 0;
    for (std::size_t q = 0; q < out.size(); ++q)
        for (int j : topo.in(out[q]))
            if (mark[static_cast<std::size_t>(j)] < 0) {
                mark[static_cast<std::size_t>(j)] = static_cast<int>(out.size());
                out.push_back(j);
            }
}

/// ||c||_1 over the first m entries (those with root[q] == 0 when root is given).
inline double cNorm(const double* c, int m, const char* root) {
    double s = 0.0;
    for (int q = 0; q < m; ++q) s += root && root[q] ? 0.0 : std::fabs(c[q]);
    return s;
}

/// (C1) fails only through followers without in-neighbours: every robot is
/// reachable from the roots (robot 1 and those followers), and some follower
/// is not reachable from robot 1. Then a root's rows of G are e_root, the rows
/// of P_l there are zero, P_l = J P_l with J zeroing the roots' rows (both
/// blocks), and P_{l+m} = G^m J P_l: ||G^m J|| (G^m without the roots'
/// columns) replaces ||G^m - Pi|| in the stop rule (docs/analysis.md).
bool rootsReachAll(const Topology& topo, int n, std::vector<char>& isRoot) {
    isRoot.assign(static_cast<std::size_t>(n), 0);
    std::vector<std::vector<int>> out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        for (int j : topo.in(i)) out[static_cast<std::size_t>(j)].push_back(i);
    auto reach = [&](std::vector<int> queue) {
        std::vector<char> seen(static_cast<std::size_t>(n), 0);
        for (int q : queue) seen[static_cast<std::size_t>(q)] = 1;
        for (std::size_t q = 0; q < queue.size(); ++q)
            for (int i : out[static_cast<std::size_t>(queue[q])])
                if (!seen[static_cast<std::size_t>(i)]) {
                    seen[static_cast<std::size_t>(i)] = 1;
                    queue.push_back(i);
                }
        return queue.size();
    };
    std::vector<int> roots{0};
    for (int i = 1; i < n; ++i)
        if (topo.degree(i) == 0) roots.push_back(i);
    if (roots.size() < 2 || reach({0}) == static_cast<std::size_t>(n)) return false;
    if (reach(roots) != static_cast<std::size_t>(n)) return false;
    for (int r : roots) isRoot[static_cast<std::size_t>(r)] = 1;
    return true;
}

/// Per-thread scratch: local pattern of one row.
struct Scratch {
    std::vector<int> mark, members, start, col;
    std::vector<double> vb, vc, next, c;
    std::vector<char> root;  ///< local: the robot is a root (rootsReachAll)
    explicit Scratch(int n) : mark(static_cast<std::size_t>(n), -1) {}
};

/// Length of the next pass: the terms still needed if they keep decaying at
/// the rate of the last pass (10 % more, at least 16), else twice the last.
/// Only the work past the stopping term depends on it, never the result.
int nextPass(const std::vector<double>& terms, const Theorem1Result& res, double tolerance, int pass) {
    const std::size_t h = terms.size() / 2;
    const double last = terms.back(), earlier = terms[terms.size() - 1 - h];
    if (h >= 4 && last > 0.0 && earlier > last) {
        const double r = std::pow(last / earlier, 1.0 / static_cast<double>(h));
        const double goal = tolerance * std::max(1.0, res.partialSum) * (1.0 - r) / last;
        if (r < 1.0 && goal < 1.0) {
            const double k = std::log(goal) / std::log(r);
            return static_cast<int>(std::clamp(1.1 * k + 8.0, 16.0, 4096.0));
        }
        if (r < 1.0) return 16;
    }
    return std::min(2 * pass, 4096);
}

/// Neumaier's compensated sum: s + c is the sum of the added values with an
/// error of at most 2u |s| + O(count u^2) sum |x| (docs/analysis.md).
inline void neumaier(double& s, double& c, double x) {
    const double t = s + x;
    c += std::fabs(s) >= std::fabs(x) ? (s - t) + x : (x - t) + s;
    s = t;
}

}  // namespace

Theorem1Result detail::rowSeries(const Scenario& sc, const Theorem1Options& opt, RowMode mode) {
    const bool sharp = mode != RowMode::Paper, lemma = mode == RowMode::Lemma1;
    Theorem1Result res;
    const int n = sc.robotCount();
    const Topology topo = Topology::fromEdges(n, sc.edges);
    std::vector<char> isRoot;
    const bool multi = rootsReachAll(topo, n, isRoot);  // (C1) fails only through followers without in-neighbours
    if (!multi && detail::uncertifiable(sc, topo, res)) return res;
    const detail::Recurrence rec = detail::buildRecurrence(sc, topo);
    const int maxTerms = detail::termLimit(sc, opt);
    const bool proposed = rec.proposed;
    const Merged pat = merge(rec, n);

    // Plan: ancestor counts (one BFS per row) and the state pool.
    RowPlan plan;
    {
        Scratch s(n);
        std::vector<std::pair<int, int>> sized;
        for (int i = 1; i < n; ++i) {
            ancestors(topo, i, s.mark, s.members);
            sized.push_back({static_cast<int>(s.members.size()), i});
            for (int k : s.members) s.mark[static_cast<std::size_t>(k)] = -1;
        }
        std::stable_sort(sized.begin(), sized.end(), [](auto a, auto b) { return a.first > b.first; });
        for (auto [m, i] : sized) {
            plan.rows.push_back(i);
            plan.offset.push_back(plan.total);
            plan.total += static_cast<std::size_t>(m);
        }
    }
    const double stateBytes = 2.0 * 8.0 * static_cast<double>(plan.total);
    if (stateBytes > kTheorem1MaxStateBytes) {
        res.reason = "not computed: the rows of F*^l would need " + std::to_string(stateBytes / 1e9).substr(0, 4) +
                     " GB (limit " + std::to_string(kTheorem1MaxStateBytes / 1e9).substr(0, 4) + " GB)";
        return res;
    }
    std::vector<double> aState(plan.total, 0.0), cState(plan.total, 0.0);  // a_l, c_{l-1}
    for (std::size_t r = 0; r < plan.rows.size(); ++r) aState[plan.offset[r]] = 1.0;  // a_0 = e_i (local 0)
    // Sharp mode (theorem1_sharp.cpp): per row, sum_l ||a_{l+1} - a_l||_1, compensated.
    // Lemma 1 mode (lemma1_certified.cpp): per row, sum_l |h(l) - h(l-1)| with
    // h(l) = the sum of a_l over the followers and h(-1) = 0, h(0) = 1.
    std::vector<double> rowSum(sharp ? plan.rows.size() : 0, lemma ? 1.0 : 0.0), rowComp(rowSum.size(), 0.0);
    std::vector<double> hPrev(lemma ? plan.rows.size() : 0, 1.0);
    std::vector<double> rowMass(hPrev.size(), 0.0);  // sum_l sum_followers |a_l|: the rounding of h

    // E_0 = I - Pi: ||U_0|| = 2 (rows i >= 1: e_i - e_1), ||U_{-1}|| = 2 ([0 I] - 1 e_1^T), ||U_0 - U_{-1}|| = 2.
    const double norm0 = n >= 2 ? 2.0 : 0.0;
    // Bottom rows of P_0 = G - I: [I, -I], so ||U_0 - U_{-1}|| = 2 and, on the
    // columns of B = [I; 0] only (sharp mode), 1.
    // Lemma 1 mode: |h(0) - h(-1)| = 1.
    // Roots (multi): ||U_0 J|| = 1 ([I 0] without the roots' columns).
    double prevNorm = multi ? 1.0 : norm0, prevTopDiff = proposed ? (sharp ? 1.0 : 2.0) : 0.0;
    detail::SeriesStopRule rule(opt, proposed ? 2.0 : norm0);

    // Per-thread state of a pass: the scratch of one row and the maxima of
    // its rows (tagged with the pass, so a thread that joins late starts clean).
    struct Local {
        Scratch s;
        std::vector<double> dm, nm;
        int pass = -1;
        explicit Local(int robots) : s(robots) {}
    };
    tbb::enumerable_thread_specific<Local> locals([n] { return Local(n); });
    // Few rows run on the calling thread (the parallel loop would cost more than it saves).
    const bool parallel = plan.rows.size() >= kParallelRows;

    bool finished = false;
    int done = 0;  // terms computed so far
    int pass = 64;
    int passNo = 0;
    std::vector<double> diffMax, normMax;
    while (done < maxTerms) {
        const int count = std::min(pass, maxTerms - done);
        std::atomic<bool> cancelled{false};
        auto row = [&](std::size_t r, Local& L) {
            Scratch& s = L.s;
            double* dmax = L.dm.data();
            double* nmax = L.nm.data();
            const int i = plan.rows[r];
            ancestors(topo, i, s.mark, s.members);
            const int m = static_cast<int>(s.members.size());
            // Local pattern of B and C over the ancestors (closed under in-neighbours).
            s.start.assign(static_cast<std::size_t>(m) + 1, 0);
            s.col.clear();
            s.vb.clear();
            s.vc.clear();
            int leader = -1;
            for (int p = 0; p < m; ++p) {
                const int k = s.members[static_cast<std::size_t>(p)];
                if (k == 0) leader = p;
                for (int e = pat.start[static_cast<std::size_t>(k)]; e < pat.start[static_cast<std::size_t>(k) + 1];
                     ++e) {
                    s.col.push_back(s.mark[static_cast<std::size_t>(pat.col[static_cast<std::size_t>(e)])]);
                    s.vb.push_back(pat.vb[static_cast<std::size_t>(e)]);
                    s.vc.push_back(pat.vc[static_cast<std::size_t>(e)]);
                }
                s.start[static_cast<std::size_t>(p) + 1] = static_cast<int>(s.col.size());
            }
            for (int k : s.members) s.mark[static_cast<std::size_t>(k)] = -1;
            s.root.assign(static_cast<std::size_t>(m), 0);
            if (multi)
                for (int p = 0; p < m; ++p)
                    s.root[static_cast<std::size_t>(p)] =
                        isRoot[static_cast<std::size_t>(s.members[static_cast<std::size_t>(p)])];
            const char* rt = multi ? s.root.data() : nullptr;
            double* a = aState.data() + plan.offset[r];
            double* cPrev = cState.data() + plan.offset[r];
            s.next.assign(static_cast<std::size_t>(m), 0.0);
            s.c.assign(static_cast<std::size_t>(m), 0.0);
            double* next = s.next.data();
            double* c = s.c.data();
            const int* st = s.start.data();
            const int* cl = s.col.data();
            const double* vb = s.vb.data();
            const double* vc = s.vc.data();
            const double leaderOutside = leader < 0 ? 1.0 : 0.0;  // -e_1 outside the row's support
            for (int l = 0; l < count; ++l) {
                std::fill_n(next, m, 0.0);
                if (proposed) std::fill_n(c, m, 0.0);
                for (int p = 0; p < m; ++p) {
                    const double ap = a[p];
                    if (ap == 0.0) continue;
                    if (proposed)
                        for (int e = st[p]; e < st[p + 1]; ++e) {
                            next[cl[e]] += ap * vb[e];
                            c[cl[e]] += ap * vc[e];
                        }
                    else
                        for (int e = st[p]; e < st[p + 1]; ++e) next[cl[e]] += ap * vb[e];
                }
                double diff = 0.0, norm = multi ? 0.0 : leaderOutside;
                for (int q = 0; q < m; ++q) {
                    const double an = proposed ? next[q] - cPrev[q] : next[q];  // a_{l+1}
                    diff += std::fabs(an - a[q]);
                    norm += rt ? (rt[q] ? 0.0 : std::fabs(an)) : std::fabs(q == leader ? an - 1.0 : an);
                    a[q] = an;
                }
                if (lemma) {  // h(l+1) = the sum of a_{l+1} over the followers
                    double h = 0.0, mass = 0.0;
                    for (int q = 0; q < m; ++q)
                        if (q != leader) {
                            h += a[q];
                            mass += std::fabs(a[q]);
                        }
                    rowMass[r] += mass;
                    diff = std::fabs(h - hPrev[r]);
                    hPrev[r] = h;
                }
                if (sharp) {  // only the columns of B = [I; 0]: ||a_{l+1} - a_l||_1 (or |h(l+1) - h(l)|)
                    neumaier(rowSum[r], rowComp[r], diff);
                    dmax[l] = std::max(dmax[l], diff);
                    nmax[l] = std::max(nmax[l], proposed ? norm + cNorm(c, m, rt) : norm);
                    if (proposed) std::copy_n(c, m, cPrev);
                    continue;
                }
                if (proposed)
                    for (int q = 0; q < m; ++q) {
                        diff += std::fabs(c[q] - cPrev[q]);
                        norm += rt && rt[q] ? 0.0 : std::fabs(c[q]);
                        cPrev[q] = c[q];
                    }
                dmax[l] = std::max(dmax[l], diff);
                nmax[l] = std::max(nmax[l], norm);
            }
        };
        auto rows = [&](std::size_t begin, std::size_t end) {
            Local& L = locals.local();
            if (L.pass != passNo) {
                L.dm.assign(static_cast<std::size_t>(count), 0.0);
                L.nm.assign(static_cast<std::size_t>(count), 0.0);
                L.pass = passNo;
            }
            for (std::size_t r = begin; r < end; ++r) {
                if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) {
                    cancelled = true;
                    return;
                }
                row(r, L);
            }
        };
        // The maxima do not depend on the order, so neither does the result on the threads.
        if (parallel)
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, plan.rows.size(), 1),
                              [&](const tbb::blocked_range<std::size_t>& rg) { rows(rg.begin(), rg.end()); });
        else
            rows(0, plan.rows.size());
        if (cancelled) throw Cancelled();
        std::vector<double> dm(static_cast<std::size_t>(count), 0.0), nm(static_cast<std::size_t>(count), 0.0);
        for (const Local& L : locals)
            if (L.pass == passNo)
                for (std::size_t t = 0; t < dm.size(); ++t) {
                    dm[t] = std::max(dm[t], L.dm[t]);
                    nm[t] = std::max(nm[t], L.nm[t]);
                }
        ++passNo;
        // The norms and the stop rule, term by term, as in the column version.
        std::vector<double> terms(static_cast<std::size_t>(count));
        for (int t = 0; t < count; ++t) {
            const double topDiff = dm[static_cast<std::size_t>(t)], nextNorm = nm[static_cast<std::size_t>(t)];
            const double term = proposed ? std::max(topDiff, prevTopDiff) : topDiff;
            prevTopDiff = topDiff;
            const double en = proposed ? std::max(nextNorm, prevNorm) : nextNorm;  // ||E_{l+1}||
            prevNorm = nextNorm;
            terms[static_cast<std::size_t>(t)] = term;
            if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) throw Cancelled();
            if (rule.add(done + t, term, en, res) == detail::SeriesStopRule::Verdict::Done) {
                if (!sharp) return res;
                finished = true;
                break;
            }
        }
        done += count;
        if (finished) break;
        pass = nextPass(terms, res, opt.tolerance, pass);
    }
    if (!finished) rule.giveUp(maxTerms, res);
    if (sharp && res.finite) {
        // The rows' sums run to the end of the pass, past the term the tail
        // was certified after: a larger partial sum, still an upper bound.
        double best = 0.0, mass = 0.0;
        for (std::size_t r = 0; r < rowSum.size(); ++r) best = std::max(best, rowSum[r] + rowComp[r]);
        for (double v : rowMass) mass = std::max(mass, v);
        // Rounding of the sums (docs/analysis.md): Neumaier's sum is within
        // 2u S + 2 N u^2 S of the sum of its terms, each term (a sum of at most
        // `widest` + 1 magnitudes) within (widest + 2) u of its value, and h
        // within widest u of the followers' |a_l| (rowMass; Lemma 1 mode), counted
        // for h(l) and h(l-1). Added to the certified tail.
        std::size_t widest = 1;
        for (std::size_t r = 0; r + 1 < plan.offset.size(); ++r)
            widest = std::max(widest, plan.offset[r + 1] - plan.offset[r]);
        if (!plan.offset.empty()) widest = std::max(widest, plan.total - plan.offset.back());
        const double u = std::numeric_limits<double>::epsilon() / 2.0, w = static_cast<double>(widest);
        const double rounding =
            u * ((2.0 + 2.0 * (res.terms + 4096.0) * u + w + 2.0) * best + 2.0 * w * mass) * (1.0 + 4.0 * u);
        res.partialSum = best;
        res.tailBound += rounding;
        res.sum = best + res.tailBound;
    }
    return res;
}

Theorem1Result theorem1Sum(const Scenario& sc, const Theorem1Options& opt) {
    return detail::rowSeries(sc, opt, detail::RowMode::Paper);
}

}  // namespace formation
