// Lemma 1 as a certified bound (docs/analysis.md, "Lemma 1, certified").
//
// Without quantization, (16)-(18) give for the followers' tracking errors
// e(t) = z_f(t) - 1 z_1(t) (per coordinate) the recursion of M in (12),
//
//   (e(t+1), e(t)) = M (e(t), e(t-1)) + [1; 0] (d_1(t-1) - d_1(t)),
//
// so with the impulse response h_i(l) = row_i(M^l) [1; 0] (h_i(0) = 1) and
// summation by parts (the input is a difference), as t -> infinity
//
//   |e_i(t)| <= d-bar_1 (|h_i(0)| + sum_{l>=1} |h_i(l) - h_i(l-1)|)
//
// for every d_1 with ||d_1(t)||_inf <= d-bar_1 (and never more than the
// plain l1 bound 2 d-bar_1 sum_l |h_i(l)|). (13) is 2 d-bar_1 ||(I - M)^{-1}||,
// the gain for a constant input: it is exceeded when h oscillates.
//
// M is the followers' block of G of (22) (the leader's row of G is e_1), so
// row i of the top block of M^l is a_l of the row recurrence restricted to the
// followers, and h_i(l) is the sum of those entries: theorem1_rows.cpp
// computes it in its Lemma 1 mode, with the stop rule of (21): the vector
// w(l) = M^l [1; 0] - M^{l-1} [1; 0] satisfies w(l+m) = M^m w(l) and
// ||M^m|| <= ||G^m - Pi||, so the certified tail bounds every row's tail.

#include "formation/analysis.h"
#include "theorem1_series.h"

namespace formation {

Theorem1Result lemma1Series(const Scenario& sc, const Theorem1Options& opt) {
    if (sc.robotCount() == 1) {  // no follower: nothing to track
        Theorem1Result r;
        r.finite = true;
        return r;
    }
    return detail::rowSeries(sc, opt, detail::RowMode::Lemma1);
}

}  // namespace formation
