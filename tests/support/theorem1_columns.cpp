// Theorem 1, eqs. (21)-(22): the series sum_{l>=0} ||F*^{l+1} - F*^l||_inf,
// column by column (theorem1SumColumns, the previous fast version; the sum
// theorem1Sum() computes works on rows, theorem1_rows.cpp).
//
// Kronecker reduction (docs/paper-notes.md, "(22)"): F* = G (x) I_2 up to a permutation, with
//   G = [[B, -C], [I, 0]],  B = I + DA - kappa DL,  C = DA   (2n x 2n),
// and the inf-norm is unchanged, so we work with G. Per Remark 1 the
// existing law uses G = I - k L (leader row zero, n x n).
//
// Stop rule. Let Pi = 1 w^T with w = (e_1, 0): G 1 = 1 (L 1 = 0) and
// w^T G = w^T (the leader's rows of D are zero), so G Pi = Pi G = Pi = Pi^2.
// With E_l = G^l - Pi: E_{l+1} = G E_l, E_{l+m} = E_m E_l, and the terms
// P_l = G^{l+1} - G^l = E_{l+1} - E_l satisfy Pi P_l = 0, hence
// P_{l+m} = E_m P_l and ||P_{l+km}|| <= rho^k ||P_l|| for rho = ||E_m||.
// So once rho < 1 for some m <= N, sum_{l>=N} ||P_l|| <= S * rho / (1 - rho)
// with S the sum of the m terms before N. That tail is added to the sum,
// which makes the reported value an upper bound of the infinite series.
//
// Only the top block row of E_l is kept: U_{l+1} = B U_l - C U_{l-1}, and
// the bottom block row of E_l is U_{l-1}. The products are sparse-by-dense.
//
// Speed (theorem1_reference.cpp is the straightforward version): the columns
// of U evolve independently, so they are processed in blocks of kBlock
// columns that stay in cache for kChunk terms at a time, accumulating the
// per-row sums of |U_{l+1} - U_l| and |U_{l+1}| for each term; the norms and
// the stop rule are then evaluated term by term exactly as before (the work
// done past the stopping term is discarded). No temporaries per term.

#include "formation/analysis.h"
#include "formation/controller.h"
#include "formation/error.h"
#include "theorem1_oracles.h"
#include "theorem1_series.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace formation {

namespace {

using Sparse = detail::SparseRows;

constexpr int kBlock = 16;  ///< columns per block (a row of a block is one 128-byte run)
constexpr int kChunk = 32;  ///< terms per pass over the blocks

/// Compressed rows of a sparse matrix.
struct Csr {
    std::vector<int> start, col;
    std::vector<double> val;
    explicit Csr(const Sparse& m) : start(m.outerIndexPtr(), m.outerIndexPtr() + m.outerSize() + 1) {
        col.assign(m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
        val.assign(m.valuePtr(), m.valuePtr() + m.nonZeros());
    }
};

/// Block-major storage of an n x cols matrix: block b holds columns
/// [b kBlock, (b+1) kBlock) as an n x kBlock row-major array (zero padded).
/// Columns are stored in the order `slot` (slot[j] = stored position of
/// column j): the row sums do not depend on the order of the columns.
struct Blocked {
    int n = 0, blocks = 0;
    const std::vector<int>* slot = nullptr;
    std::vector<double> data;
    Blocked(int rows, int cols, const std::vector<int>& slots)
        : n(rows), blocks((cols + kBlock - 1) / kBlock), slot(&slots),
          data(static_cast<std::size_t>(rows) * blocks * kBlock, 0.0) {}
    double* block(int b) { return data.data() + static_cast<std::size_t>(b) * n * kBlock; }
    double& at(int i, int j) {
        const int p = (*slot)[static_cast<std::size_t>(j)];
        return block(p / kBlock)[static_cast<std::size_t>(i) * kBlock + p % kBlock];
    }
    double rowSumNorm() {
        double m = 0.0;
        for (int i = 0; i < n; ++i) {
            double r = 0.0;
            for (int b = 0; b < blocks; ++b)
                for (int w = 0; w < kBlock; ++w) r += std::fabs(block(b)[static_cast<std::size_t>(i) * kBlock + w]);
            m = std::max(m, r);
        }
        return m;
    }
};

/// next = B cur - C prev (C may be empty) on one block; adds per row
/// sum_w |next - cur| to diff and sum_w |next| to abs.
/// Rows below `first` are zero in every column of the block for every l
/// (not reachable from its columns) and are skipped.
void stepBlock(const Csr& b, const Csr* c, const double* cur, const double* prev, double* next, int first, int n,
               double* diff, double* abs) {
    for (int i = first; i < n; ++i) {
        double acc[kBlock] = {};
        for (int e = b.start[i]; e < b.start[i + 1]; ++e) {
            const double v = b.val[e];
            const double* src = cur + static_cast<std::size_t>(b.col[e]) * kBlock;
            for (int w = 0; w < kBlock; ++w) acc[w] += v * src[w];
        }
        if (c) {
            for (int e = c->start[i]; e < c->start[i + 1]; ++e) {
                const double v = c->val[e];
                const double* src = prev + static_cast<std::size_t>(c->col[e]) * kBlock;
                for (int w = 0; w < kBlock; ++w) acc[w] -= v * src[w];
            }
        }
        const double* old = cur + static_cast<std::size_t>(i) * kBlock;
        double* out = next + static_cast<std::size_t>(i) * kBlock;
        double d = 0.0, a = 0.0;
        for (int w = 0; w < kBlock; ++w) {
            out[w] = acc[w];
            d += std::fabs(acc[w] - old[w]);
            a += std::fabs(acc[w]);
        }
        diff[i] += d;
        abs[i] += a;
    }
}

}  // namespace

Theorem1Result theorem1SumColumns(const Scenario& sc, const Theorem1Options& opt) {
    Theorem1Result res;
    if (detail::tooLarge(sc, res)) return res;
    const int n = sc.robotCount();
    const Topology topo = Topology::fromEdges(n, sc.edges);
    if (detail::uncertifiable(sc, topo, res)) return res;
    const detail::Recurrence rec = detail::buildRecurrence(sc, topo);
    const int maxTerms = detail::termLimit(sc, opt);
    const bool proposed = rec.proposed;
    const int cols = rec.cols;
    const Csr b(rec.b), c(rec.c);

    // Column j (and n + j) of E_l is supported on the robots reachable from
    // robot j (and on all rows for the leader's column 0, which holds -Pi):
    // minReach[j] = the smallest such index. Columns are sorted by it so each
    // block skips the rows above its smallest minReach.
    std::vector<int> minReach(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) minReach[j] = j;
    minReach[0] = 0;
    for (bool changed = true; changed;) {  // fixed point: min over i with j in N_i (<= n rounds)
        changed = false;
        for (int i = n - 1; i >= 1; --i)
            for (int j : topo.in(i))
                if (minReach[i] < minReach[j]) {
                    minReach[j] = minReach[i];
                    changed = true;
                }
    }
    std::vector<int> order(static_cast<std::size_t>(cols));
    for (int j = 0; j < cols; ++j) order[j] = j;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return minReach[a % n] < minReach[b % n]; });
    std::vector<int> slot(static_cast<std::size_t>(cols));
    for (int p = 0; p < cols; ++p) slot[order[p]] = p;
    const int blocks = (cols + kBlock - 1) / kBlock;
    std::vector<int> firstRow(static_cast<std::size_t>(blocks), n);
    for (int p = 0; p < cols; ++p) firstRow[p / kBlock] = std::min(firstRow[p / kBlock], minReach[order[p] % n]);

    // E_0 = I - Pi: top block row U_0 = [I 0] - 1 e_1^T, bottom U_{-1} = [0 I] - 1 e_1^T.
    Blocked u(n, cols, slot), uPrev(n, proposed ? cols : 0, slot);
    for (int i = 0; i < n; ++i) {
        u.at(i, i) += 1.0;
        u.at(i, 0) -= 1.0;
        if (proposed) {
            uPrev.at(i, n + i) += 1.0;
            uPrev.at(i, 0) -= 1.0;
        }
    }
    const double norm0 = u.rowSumNorm();
    double prevNorm = norm0;  // ||U_l|| for the current l
    double prevTopDiff = 0.0;  // top of P_{l-1} = U_l - U_{l-1}, see below
    if (proposed) {
        double m = 0.0;  // ||U_0 - U_{-1}||
        for (int i = 0; i < n; ++i) {
            double r = 0.0;
            for (int j = 0; j < cols; ++j) r += std::fabs(u.at(i, j) - uPrev.at(i, j));
            m = std::max(m, r);
        }
        prevTopDiff = m;
    }

    detail::SeriesStopRule rule(opt, proposed ? std::max(norm0, uPrev.rowSumNorm()) : norm0);

    const std::size_t blockSize = static_cast<std::size_t>(n) * kBlock;
    std::vector<double> bufA(blockSize), bufB(blockSize), bufC(blockSize);
    std::vector<double> diff(static_cast<std::size_t>(kChunk) * n), absSum(static_cast<std::size_t>(kChunk) * n);

    for (int l0 = 0; l0 < maxTerms; l0 += kChunk) {
        const int count0 = std::min(kChunk, maxTerms - l0);
        std::fill(diff.begin(), diff.end(), 0.0);
        std::fill(absSum.begin(), absSum.end(), 0.0);
        // Terms l0 .. l0 + count0 - 1 for every block of columns.
        for (int blk = 0; blk < u.blocks; ++blk) {
            if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) throw Cancelled();
            double* cur = bufA.data();
            double* prev = bufB.data();
            double* next = bufC.data();
            std::copy_n(u.block(blk), blockSize, cur);
            if (proposed) std::copy_n(uPrev.block(blk), blockSize, prev);
            // The rows stepBlock skips stay zero in all three rotating buffers.
            std::fill_n(next, static_cast<std::size_t>(firstRow[blk]) * kBlock, 0.0);
            if (!proposed) std::fill_n(prev, static_cast<std::size_t>(firstRow[blk]) * kBlock, 0.0);
            for (int t = 0; t < count0; ++t) {
                stepBlock(b, proposed ? &c : nullptr, cur, prev, next, firstRow[blk], n,
                          diff.data() + static_cast<std::size_t>(t) * n,
                          absSum.data() + static_cast<std::size_t>(t) * n);
                std::swap(prev, cur);  // prev <- U_l, cur <- U_{l+1}
                std::swap(cur, next);
            }
            std::copy_n(cur, blockSize, u.block(blk));
            if (proposed) std::copy_n(prev, blockSize, uPrev.block(blk));
        }
        // The norms and the stop rule, term by term, as in the reference.
        for (int t = 0; t < count0; ++t) {
            const int l = l0 + t;
            if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) throw Cancelled();
            const double* dRow = diff.data() + static_cast<std::size_t>(t) * n;
            const double* aRow = absSum.data() + static_cast<std::size_t>(t) * n;
            const double topDiff = *std::max_element(dRow, dRow + n);  // ||U_{l+1} - U_l||
            const double nextNorm = *std::max_element(aRow, aRow + n);  // ||U_{l+1}||
            // P_l = E_{l+1} - E_l: top = U_{l+1} - U_l, bottom = U_l - U_{l-1}.
            const double term = proposed ? std::max(topDiff, prevTopDiff) : topDiff;
            prevTopDiff = topDiff;
            const double en = proposed ? std::max(nextNorm, prevNorm) : nextNorm;  // ||E_{l+1}||
            prevNorm = nextNorm;
            if (rule.add(l, term, en, res) == detail::SeriesStopRule::Verdict::Done) return res;
        }
    }
    rule.giveUp(maxTerms, res);
    return res;
}

}  // namespace formation
