#include "formation/analysis.h"

#include "formation/controller.h"
#include "formation/error.h"
#include "formation/expression.h"
#include "formation/pipeline.h"

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/strong_components.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {

namespace {
using Digraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;

/// Follower-only matrix of block `members` (indexed by position in `members`)
/// from the rows `row(degree)` of K: K_ii = self, K_ij = neighbour for the
/// followers j in N_i. The law's c2Row gives D_f A_f for (9), I - k L_ff for (5).
template <class RowOf>
Eigen::MatrixXd followerBlock(const Scenario& sc, const Topology& topo, const std::vector<int>& members, RowOf row) {
    const int m = static_cast<int>(members.size());
    std::vector<int> pos(static_cast<std::size_t>(sc.robotCount()), -1);
    for (int a = 0; a < m; ++a) pos[members[a]] = a;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, m);
    for (int a = 0; a < m; ++a) {
        const int i = members[a];
        const FollowerRow k = row(topo.degree(i));
        b(a, a) = k.self;
        for (int j : topo.in(i)) {
            if (j == 0 || pos[j] < 0) continue;  // the leader is not a follower
            b(a, pos[j]) += k.neighbour;
        }
    }
    return b;
}

/// D_f A_f for all followers (dense, (n-1) x (n-1)): the K of M in (12).
Eigen::MatrixXd followerMatrix(const Scenario& sc, const Topology& topo) {
    std::vector<int> all;
    for (int i = 1; i < sc.robotCount(); ++i) all.push_back(i);
    return followerBlock(sc, topo, all, [](int deg) { return FollowerRow{0.0, deg > 0 ? 1.0 / deg : 0.0}; });
}

}  // namespace

C1Result checkC1(const Scenario& sc) {
    const int n = sc.robotCount();
    Digraph g(static_cast<std::size_t>(n));
    for (const Edge& e : sc.edges) boost::add_edge(static_cast<std::size_t>(e.from), static_cast<std::size_t>(e.to), g);
    std::vector<boost::default_color_type> color(static_cast<std::size_t>(n));
    C1Result r;
    if (n == 0) return r;
    boost::breadth_first_search(
        g, boost::vertex(0, g),
        boost::color_map(boost::make_iterator_property_map(color.begin(), boost::get(boost::vertex_index, g))));
    for (int i = 1; i < n; ++i)
        if (color[static_cast<std::size_t>(i)] == boost::white_color) r.unreachable.push_back(i);
    r.holds = r.unreachable.empty();
    return r;
}

double epsilonOf(std::complex<double> l) {
    const double a2 = std::norm(1.0 - l);  // |1 - lambda|^2
    const double den = a2 * a2 + 4.0 * l.imag() * l.imag();
    if (den == 0.0) return 0.0;
    return 2.0 * a2 * (1.0 - std::norm(l)) / den;  // (15) with 2(1 - Re l) - |1 - l|^2 = 1 - |l|^2
}

C2Result checkC2(const Scenario& sc) {
    const int n = sc.robotCount();
    const Topology topo = Topology::fromEdges(n, sc.edges);
    C2Result r;
    // Strongly connected components of the follower subgraph: the matrix is
    // block-triangular in their order, so its spectrum is the blocks' union.
    const int f = n - 1;
    Digraph g(static_cast<std::size_t>(std::max(f, 0)));
    for (int i = 1; i < n; ++i)
        for (int j : topo.in(i))
            if (j != 0) boost::add_edge(static_cast<std::size_t>(j - 1), static_cast<std::size_t>(i - 1), g);
    std::vector<int> comp(static_cast<std::size_t>(std::max(f, 0)));
    const int ncomp = f > 0
                          ? static_cast<int>(boost::strong_components(
                                g, boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, g))))
                          : 0;
    std::vector<std::vector<int>> blocks(static_cast<std::size_t>(ncomp));
    for (int v = 0; v < f; ++v) blocks[comp[v]].push_back(v + 1);
    const ControlLaw& law = lawOf(sc.controller);
    auto row = [&](int deg) { return law.c2Row(deg, sc.controller); };
    // A closed group: a strongly connected group of two or more followers with
    // no edge into it from outside (the leader included). Its rows of D_f A_f
    // (and of I - k L_ff) sum to exactly 1 within the block, so the block is
    // row-stochastic and has the eigenvalue 1 exactly (Perron-Frobenius). Every
    // other block is irreducible and substochastic with a row below 1, so its
    // spectral radius is < 1: the graph, not a floating-point comparison,
    // decides lambda = 1.
    std::vector<char> closed(static_cast<std::size_t>(ncomp), 0);
    for (int b = 0; b < ncomp; ++b) {
        const auto& members = blocks[b];
        if (members.size() < 2) continue;
        bool isClosed = true;
        for (int i : members)
            for (int j : topo.in(i))
                if (j == 0 || comp[j - 1] != b) isClosed = false;
        if (!isClosed) continue;
        closed[b] = 1;
        std::vector<int> group(members.begin(), members.end());
        r.closedGroups.push_back(std::move(group));
    }
    for (int bi = 0; bi < ncomp; ++bi) {
        const auto& members = blocks[bi];
        if (static_cast<int>(members.size()) > kMaxEigenBlockSize) {
            r.computed = false;
            r.note = "a strongly connected group of " + std::to_string(members.size()) + " followers is larger than " +
                     std::to_string(kMaxEigenBlockSize) + "; eigenvalues not computed";
            continue;
        }
        if (members.size() == 1) {
            const int i = members[0];
            r.eigenvalues.emplace_back(row(topo.degree(i)).self, 0.0);
            continue;
        }
        const Eigen::MatrixXd b = followerBlock(sc, topo, members, row);
        Eigen::EigenSolver<Eigen::MatrixXd> es(b, false);
        if (es.info() != Eigen::Success) {
            r.computed = false;
            r.note = "the eigenvalue iteration did not converge";
            continue;
        }
        Eigen::VectorXcd ev = es.eigenvalues();
        if (closed[bi]) {  // the eigenvalue nearest 1 is 1 exactly (see above)
            Eigen::Index nearest = 0;
            (ev.array() - 1.0).abs().minCoeff(&nearest);
            ev[nearest] = 1.0;
        }
        for (int k = 0; k < ev.size(); ++k) r.eigenvalues.push_back(ev[k]);
    }
    std::sort(r.eigenvalues.begin(), r.eigenvalues.end(),
              [](auto a, auto b) { return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag(); });
    if (!r.closedGroups.empty()) {
        std::string names;
        for (int i : r.closedGroups.front()) names += (names.empty() ? "" : ", ") + std::to_string(i + 1);
        std::string closedNote = "followers " + names + " form a closed group (no edge into it from outside): " +
                                 "D_f A_f has the eigenvalue 1";
        if (r.closedGroups.size() > 1)
            closedNote += " (and " + std::to_string(r.closedGroups.size() - 1) + " more groups)";
        r.note = r.note.empty() ? closedNote : r.note + "; " + closedNote;
    }
    law.c2Verdict(sc.controller, r);
    return r;
}

double leaderVelocityBound(const std::vector<Vec2>& d1) {
    double m = 0.0;
    for (const Vec2& d : d1) m = std::max(m, normInf(d));
    return m;
}

namespace {
double rowSumNorm(const Eigen::MatrixXd& m) { return m.rows() == 0 ? 0.0 : m.cwiseAbs().rowwise().sum().maxCoeff(); }
}  // namespace

std::optional<double> lemma1Bound(const Scenario& sc, double d1Bar) {
    const int n = sc.robotCount();
    if (!lawOf(sc.controller).lemma1().applies) return std::nullopt;
    if (n == 1) return 0.0;
    const Topology topo = Topology::fromEdges(n, sc.edges);
    const int f = n - 1;
    // (I - D_f A_f)^T, sparse: row i of R = (I - D_f A_f)^{-1} solves (I - D_f A_f)^T x = e_i.
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 1; i < n; ++i) {
        t.emplace_back(i - 1, i - 1, 1.0);
        for (int j : topo.in(i))
            if (j != 0) t.emplace_back(j - 1, i - 1, -1.0 / topo.degree(i));
    }
    Eigen::SparseMatrix<double> at(f, f);
    at.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
    lu.compute(at);
    if (lu.info() != Eigen::Success) return std::nullopt;
    const double kap = sc.controller.kappa;
    // (I - M)^{-1} = [[R/k, -(R - I)/k], [R/k, I - (R - I)/k]]: row sums of the
    // two block rows, for kBlock rows of R at a time.
    constexpr int kBlock = 256;
    double norm = 0.0;
    for (int first = 0; first < f; first += kBlock) {
        const int cols = std::min(kBlock, f - first);
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(f, cols);
        for (int c = 0; c < cols; ++c) rhs(first + c, c) = 1.0;
        const Eigen::MatrixXd x = lu.solve(rhs);  // column c = row first + c of R
        if (lu.info() != Eigen::Success) return std::nullopt;
        for (int c = 0; c < cols; ++c) {
            const int i = first + c;
            double top = 0.0, bottom = 0.0;
            for (int j = 0; j < f; ++j) {
                const double r = x(j, c), d = j == i ? 1.0 : 0.0;
                top += std::fabs(r / kap) + std::fabs((r - d) / kap);
                bottom += std::fabs(r / kap) + std::fabs(d - (r - d) / kap);
            }
            norm = std::max({norm, top, bottom});
        }
    }
    if (!std::isfinite(norm)) return std::nullopt;
    return 2.0 * d1Bar * norm;
}

std::optional<double> lemma1NormDirect(const Scenario& sc) {
    const int n = sc.robotCount();
    const int f = n - 1;
    const Topology topo = Topology::fromEdges(n, sc.edges);
    const Eigen::MatrixXd k = followerMatrix(sc, topo);
    const double kap = sc.controller.kappa;
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2 * f, 2 * f);  // (12)
    m.topLeftCorner(f, f) = (1.0 - kap) * Eigen::MatrixXd::Identity(f, f) + (1.0 + kap) * k;
    m.topRightCorner(f, f) = -k;
    m.bottomLeftCorner(f, f) = Eigen::MatrixXd::Identity(f, f);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd::Identity(2 * f, 2 * f) - m);
    if (!lu.isInvertible()) return std::nullopt;
    return rowSumNorm(lu.inverse());
}

double quantizationErrorBound(double s, double vbar, int m) {
    // |delta| <= pi/(2m) between v and the chosen direction (pi/8 for m = 4).
    return std::sqrt((s / 2.0) * (s / 2.0) +
                     (1.0 - std::cos(kPi / (2.0 * m))) * (4.0 * vbar * vbar + std::sqrt(2.0) * s * vbar));
}

Report analyze(const Scenario& sc, const AnalysisOptions& options) {
    // The stages of formation/pipeline.h, the same the designer runs.
    Report r;
    PipelineHooks hooks;
    hooks.cancel = options.cancel;
    quickStage(sc, options.steps, r);
    if (options.simulate) runStage(sc, r, hooks);
    denseStage(sc, r, hooks, options.theorem1);
    return r;
}

}  // namespace formation
