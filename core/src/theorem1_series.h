#pragma once
// Internal to the series (theorem1_rows.cpp) and its test oracles
// (tests/support: theorem1_columns.cpp, theorem1_reference.cpp): the
// recurrence they iterate and the bookkeeping of the certified stop rule (see
// theorem1_columns.cpp's header comment for why it is sound). One copy, so the fast sum and its
// reference cannot drift apart.

#include "formation/analysis.h"
#include "formation/controller.h"

#include <Eigen/Sparse>

#include <string>
#include <vector>

namespace formation::detail {

using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// U_{l+1} = B U_l - C U_{l-1} on the top block row of E_l = G^l - Pi, with
/// the rows of B and C from the law (ControlLaw::theorem1Row):
/// B = I + DA - kappa DL, C = DA (proposed law, 2n columns); B = I - k L with
/// the leader row zero and C = 0 (existing law, Remark 1, n columns).
struct Recurrence {
    SparseRows b, c;
    bool proposed = true;  ///< C != 0 (ControlLaw::theorem1HasMemory): 2n columns, as for law (9)
    int cols = 0;
};
Recurrence buildRecurrence(const Scenario& scenario, const Topology& topology);

/// options.maxTerms, or theorem1TermLimit() when it is 0.
int termLimit(const Scenario& scenario, const Theorem1Options& options);

/// Size limit of the column and reference versions (n x 2n dense state).
inline constexpr int kMaxColumnsSize = 2000;
/// True (with the "not computed" reason in `result`) when n is above kMaxColumnsSize.
bool tooLarge(const Scenario& scenario, Theorem1Result& result);

/// True (with the reason in `result`) when (C1) fails: the row of a robot the
/// leader cannot reach never involves the leader's column, so ||E_l|| >= 1 for
/// every l and no tail can be certified (docs/analysis.md).
bool uncertifiable(const Scenario& scenario, const Topology& topology, Theorem1Result& result);

/// What the row iteration of theorem1_rows.cpp sums.
enum class RowMode {
    Paper,  ///< the series of (21), sum_l max_i ||row_i(P_l)||_1 (theorem1Sum)
    Sharp,  ///< max_i sum_l ||row_i(P_l B)||_1, B = [I_n; 0] (theorem1SharpSum)
    Lemma1  ///< max_i sum_l |h_i(l) - h_i(l-1)|, h_i(l) = row_i(M^l) [1; 0] (lemma1Certified)
};
Theorem1Result rowSeries(const Scenario& scenario, const Theorem1Options& options, RowMode mode);

/// Sums ||P_l|| term by term and decides when to stop.
class SeriesStopRule {
public:
    SeriesStopRule(const Theorem1Options& options, double e0Norm) : opt_(options), eNorm_{e0Norm} {}

    enum class Verdict { Continue, Done };
    /// Adds term l (= ||P_l||) with en = ||E_{l+1}||. Done means `result` is
    /// final (converged with a certified tail, or diverged). May throw
    /// Cancelled through the progress callback.
    Verdict add(int l, double term, double en, Theorem1Result& result);
    /// The result when `maxTerms` terms were summed without reaching the
    /// tolerance: finite with the best certified tail if there is one.
    void giveUp(int maxTerms, Theorem1Result& result) const;

private:
    const Theorem1Options& opt_;
    std::vector<double> prefix_{0.0};  ///< prefix_[l] = sum of the first l terms
    std::vector<double> eNorm_;  ///< eNorm_[l] = ||E_l||
};

}  // namespace formation::detail
