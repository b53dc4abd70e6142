// The sharp Theorem 1 (docs/analysis.md, "The sharp Theorem 1"). With
// Delta(t) = X(t) - X*(t) for the stacked state X = (x(t), x(t-1)) of (22),
// and no sat, Delta(t+1) = G Delta(t) + B (xi(t) - xi(t-1)), B = [I_n; 0],
// xi(-1) = 0, xi the quantization errors of (8). Summation by parts:
//
//   x(t) - x*(t) = xi(t-1) + sum_{l>=1} (G^l - G^{l-1}) B xi(t-1-l),
//
// so, per coordinate (G acts as G (x) I_2), E <= (1 + S_B) e-bar_inf with
// S_B = max_r sum_{l>=1} ||row_r((G^l - G^{l-1}) B)||_1 over the n position
// rows. Row r of G^l B is a_l of the row recurrence (theorem1_rows.cpp), so
// S_B = max_i sum_{l>=0} ||a_{l+1} - a_l||_1: the rows keep their own sums.
// The tail: P_{l+m} B = E_m P_l B, so ||row_r(P_{l+m} B)|| <= ||E_m|| ||P_l B||
// for every r, and the stop rule of (21) run on ||P_l B||_inf (the max over
// the top rows, ||a_{l+1} - a_l||, and the bottom rows, ||a_l - a_{l-1}||)
// bounds every row's tail at once. The existing law (5): G = I - k L (leader
// row zero), B = I_n, a_{l+1} = a_l G.

#include "formation/analysis.h"
#include "theorem1_series.h"

namespace formation {

Theorem1Result theorem1SharpSum(const Scenario& sc, const Theorem1Options& opt) {
    return detail::rowSeries(sc, opt, detail::RowMode::Sharp);
}

}  // namespace formation
