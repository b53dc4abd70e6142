// The straightforward version of the Theorem 1 sum (21)-(22) (the first
// implementation, kept as the baseline of the benchmarks and the reference of
// the tests): dense n x 2n Eigen products and temporaries per term, the same
// stop rule as theorem1.cpp.

#include "formation/theorem1_reference.h"
#include "formation/analysis.h"
#include "formation/controller.h"
#include "formation/error.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cmath>
#include <sstream>

namespace formation {

namespace {

using Sparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;

double rowSumNorm(const Eigen::MatrixXd& m) { return m.cwiseAbs().rowwise().sum().maxCoeff(); }

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

} // namespace

Theorem1Result theorem1SumReference(const Scenario& sc, const Theorem1Options& opt) {
    Theorem1Result res;
    const int n = sc.robotCount();
    if (n > kMaxDenseAnalysisSize) {
        res.reason = "not computed: " + std::to_string(n) + " robots exceed the analysis limit of " +
                     std::to_string(kMaxDenseAnalysisSize);
        return res;
    }
    const Topology topo = Topology::fromEdges(n, sc.edges);
    const bool proposed = sc.controller.law == Law::Proposed;
    const int cols = proposed ? 2 * n : n;

    std::vector<Eigen::Triplet<double>> tb, tc;
    tb.emplace_back(0, 0, 1.0);  // leader row: x_1(t+1) = x_1(t) + d_1(t)
    for (int i = 1; i < n; ++i) {
        const int deg = topo.degree(i);
        if (deg == 0) { tb.emplace_back(i, i, 1.0); continue; }  // u-tilde_i = 0
        if (proposed) {
            const double kap = sc.controller.kappa;
            tb.emplace_back(i, i, 1.0 - kap);                 // I - kappa (DL)_ii
            for (int j : topo.in(i)) {
                tb.emplace_back(i, j, (1.0 + kap) / deg);      // (DA)_ij - kappa (DL)_ij
                tc.emplace_back(i, j, 1.0 / deg);              // (DA)_ij
            }
        } else {
            const double k = sc.controller.k;
            tb.emplace_back(i, i, 1.0 - k * deg);
            for (int j : topo.in(i)) tb.emplace_back(i, j, k);
        }
    }
    Sparse b(n, n), c(n, n);
    b.setFromTriplets(tb.begin(), tb.end());
    c.setFromTriplets(tc.begin(), tc.end());

    // E_0 = I - Pi, top and bottom block rows.
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(n, cols);
    u.leftCols(n).setIdentity();
    u.col(0).array() -= 1.0;
    Eigen::MatrixXd uPrev;  // U_{l-1}: bottom block row of E_l (proposed law only)
    if (proposed) {
        uPrev = Eigen::MatrixXd::Zero(n, cols);
        uPrev.rightCols(n).setIdentity();
        uPrev.col(0).array() -= 1.0;
    }
    Eigen::MatrixXd uNext(n, cols);

    std::vector<double> prefix{0.0};   // prefix[l] = sum of the first l terms
    std::vector<double> eNorm;         // eNorm[l] = ||E_l||
    eNorm.push_back(proposed ? std::max(rowSumNorm(u), rowSumNorm(uPrev)) : rowSumNorm(u));
    double prevTopDiff = proposed ? rowSumNorm(u - uPrev) : 0.0;  // top of P_{l-1}... see below

    for (int l = 0; l < opt.maxTerms; ++l) {
        if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) throw Cancelled();
        if (proposed) uNext.noalias() = b * u - c * uPrev;
        else uNext.noalias() = b * u;
        // P_l = E_{l+1} - E_l: top = U_{l+1} - U_l, bottom = U_l - U_{l-1}.
        const double topDiff = rowSumNorm(uNext - u);
        const double term = proposed ? std::max(topDiff, prevTopDiff) : topDiff;
        prevTopDiff = topDiff;
        if (proposed) uPrev.swap(u);
        u.swap(uNext);
        const double en = proposed ? std::max(rowSumNorm(u), rowSumNorm(uPrev)) : rowSumNorm(u);  // ||E_{l+1}||
        if (!std::isfinite(term) || !std::isfinite(en) || en > 1e12) {
            res.terms = l + 1;
            res.partialSum = prefix.back();
            res.reason = "F*^l diverges: ||F*^l|| exceeds 1e12 at l = " + std::to_string(l + 1) +
                         " (check (C1) and (C2))";
            return res;
        }
        prefix.push_back(prefix.back() + term);
        eNorm.push_back(en);
        const int count = l + 1;  // terms summed: P_0 .. P_l
        res.terms = count;
        res.partialSum = prefix.back();
        if (term == 0.0 && en == 0.0) {  // G^{l+1} = Pi exactly: every later term is zero
            res.finite = true;
            res.tailBound = 0.0;
            res.sum = res.partialSum;
            return res;
        }
        double best = std::numeric_limits<double>::infinity();
        for (int m : {count, (count + 1) / 2, (count + 3) / 4, (count + 7) / 8}) {
            if (m < 1 || m > count) continue;
            const double rho = eNorm[static_cast<std::size_t>(m)];
            if (rho >= 1.0) continue;
            const double window = prefix[static_cast<std::size_t>(count)] - prefix[static_cast<std::size_t>(count - m)];
            best = std::min(best, window * rho / (1.0 - rho));
        }
        res.tailBound = best;
        if (best <= opt.tolerance * std::max(1.0, res.partialSum)) {
            res.finite = true;
            res.sum = res.partialSum + best;
            return res;
        }
        if (opt.progress && (l % 16) == 0 && !opt.progress(count, best)) throw Cancelled();
    }
    res.reason = "F*^l did not converge to its leader-following limit within " + std::to_string(opt.maxTerms) +
                 " terms (||F*^l - Pi|| = " + fmt(eNorm.back()) + "); the bound is not finite or not certified";
    return res;
}

} // namespace formation
