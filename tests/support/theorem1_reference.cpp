// The straightforward version of the Theorem 1 sum (21)-(22) (the first
// implementation, kept as the baseline of the benchmarks and the reference of
// the tests): dense n x 2n Eigen products and temporaries per term, the same
// stop rule as theorem1_columns.cpp.

#include "formation/analysis.h"
#include "formation/controller.h"
#include "formation/error.h"
#include "theorem1_oracles.h"
#include "theorem1_series.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cmath>
#include <sstream>

namespace formation {

namespace {

using Sparse = detail::SparseRows;

double rowSumNorm(const Eigen::MatrixXd& m) { return m.cwiseAbs().rowwise().sum().maxCoeff(); }

}  // namespace

Theorem1Result theorem1SumReference(const Scenario& sc, const Theorem1Options& opt) {
    Theorem1Result res;
    if (detail::tooLarge(sc, res)) return res;
    const int n = sc.robotCount();
    const Topology topo = Topology::fromEdges(n, sc.edges);
    if (detail::uncertifiable(sc, topo, res)) return res;
    const detail::Recurrence rec = detail::buildRecurrence(sc, topo);
    const int maxTerms = detail::termLimit(sc, opt);
    const bool proposed = rec.proposed;
    const int cols = rec.cols;
    const Sparse& b = rec.b;
    const Sparse& c = rec.c;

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

    detail::SeriesStopRule rule(opt, proposed ? std::max(rowSumNorm(u), rowSumNorm(uPrev)) : rowSumNorm(u));
    double prevTopDiff = proposed ? rowSumNorm(u - uPrev) : 0.0;  // top of P_{l-1}... see below

    for (int l = 0; l < maxTerms; ++l) {
        if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) throw Cancelled();
        if (proposed)
            uNext.noalias() = b * u - c * uPrev;
        else
            uNext.noalias() = b * u;
        // P_l = E_{l+1} - E_l: top = U_{l+1} - U_l, bottom = U_l - U_{l-1}.
        const double topDiff = rowSumNorm(uNext - u);
        const double term = proposed ? std::max(topDiff, prevTopDiff) : topDiff;
        prevTopDiff = topDiff;
        if (proposed) uPrev.swap(u);
        u.swap(uNext);
        const double en = proposed ? std::max(rowSumNorm(u), rowSumNorm(uPrev)) : rowSumNorm(u);  // ||E_{l+1}||
        if (rule.add(l, term, en, res) == detail::SeriesStopRule::Verdict::Done) return res;
    }
    rule.giveUp(maxTerms, res);
    return res;
}

}  // namespace formation
