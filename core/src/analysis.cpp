#include "formation/analysis.h"

#include "formation/controller.h"
#include "formation/error.h"
#include "formation/expression.h"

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

/// Follower-only matrix entries of block `members`: K = D_f A_f (proposed) or
/// I - k L_ff (existing), both indexed by follower position in `members`.
Eigen::MatrixXd followerBlock(const Scenario& sc, const Topology& topo, const std::vector<int>& members) {
    const int m = static_cast<int>(members.size());
    std::vector<int> pos(static_cast<std::size_t>(sc.robotCount()), -1);
    for (int a = 0; a < m; ++a) pos[members[a]] = a;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, m);
    const bool proposed = sc.controller.law == Law::Proposed;
    for (int a = 0; a < m; ++a) {
        const int i = members[a];
        const int deg = topo.degree(i);
        if (!proposed) b(a, a) = 1.0 - sc.controller.k * deg;
        for (int j : topo.in(i)) {
            if (j == 0 || pos[j] < 0) continue;  // the leader is not a follower
            b(a, pos[j]) += proposed ? 1.0 / deg : sc.controller.k;
        }
    }
    return b;
}

/// D_f A_f for all followers (dense, (n-1) x (n-1)).
Eigen::MatrixXd followerMatrix(const Scenario& sc, const Topology& topo) {
    std::vector<int> all;
    for (int i = 1; i < sc.robotCount(); ++i) all.push_back(i);
    Scenario proposed = sc;
    proposed.controller.law = Law::Proposed;
    return followerBlock(proposed, topo, all);
}

} // namespace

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
    const int ncomp = f > 0 ? static_cast<int>(boost::strong_components(
                                  g, boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, g))))
                            : 0;
    std::vector<std::vector<int>> blocks(static_cast<std::size_t>(ncomp));
    for (int v = 0; v < f; ++v) blocks[comp[v]].push_back(v + 1);
    const bool proposed = sc.controller.law == Law::Proposed;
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
            r.note = "a strongly connected group of " + std::to_string(members.size()) +
                     " followers is larger than " + std::to_string(kMaxEigenBlockSize) +
                     "; eigenvalues not computed";
            continue;
        }
        if (members.size() == 1) {
            const int i = members[0];
            r.eigenvalues.emplace_back(proposed ? 0.0 : 1.0 - sc.controller.k * topo.degree(i), 0.0);
            continue;
        }
        const Eigen::MatrixXd b = followerBlock(sc, topo, members);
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
    std::sort(r.eigenvalues.begin(), r.eigenvalues.end(), [](auto a, auto b) {
        return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
    });
    if (!r.closedGroups.empty()) {
        std::string names;
        for (int i : r.closedGroups.front()) names += (names.empty() ? "" : ", ") + std::to_string(i + 1);
        std::string closedNote = "followers " + names + " form a closed group (no edge into it from outside): " +
                                 "D_f A_f has the eigenvalue 1";
        if (r.closedGroups.size() > 1)
            closedNote += " (and " + std::to_string(r.closedGroups.size() - 1) + " more groups)";
        r.note = r.note.empty() ? closedNote : r.note + "; " + closedNote;
    }
    if (proposed) {
        double km = 1.0;
        for (auto l : r.eigenvalues) {
            // |lambda| <= 1 (D_f A_f is substochastic), so eps >= 0: a negative
            // value is rounding on the unit circle (a periodic closed group).
            r.epsilon.push_back(std::max(0.0, epsilonOf(l)));
            km = std::min(km, r.epsilon.back());
        }
        if (!r.closedGroups.empty()) km = 0.0;  // lambda = 1: eps = 0
        r.kappaMax = km;
        r.holds = r.computed && sc.controller.kappa < km;
    } else {
        double rho = 0.0;
        for (auto l : r.eigenvalues) rho = std::max(rho, std::abs(l));
        if (!r.closedGroups.empty()) rho = std::max(rho, 1.0);
        r.holds = r.computed && rho < 1.0;
        const std::string rhoNote = "existing law (5): spectral radius of I - k L_ff = " + std::to_string(rho);
        if (r.computed) r.note = r.note.empty() ? rhoNote : rhoNote + "; " + r.note;
    }
    return r;
}

double leaderVelocityBound(const std::vector<Vec2>& d1) {
    double m = 0.0;
    for (const Vec2& d : d1) m = std::max(m, normInf(d));
    return m;
}

namespace {
double rowSumNorm(const Eigen::MatrixXd& m) {
    return m.rows() == 0 ? 0.0 : m.cwiseAbs().rowwise().sum().maxCoeff();
}
} // namespace

std::optional<double> lemma1Bound(const Scenario& sc, double d1Bar) {
    const int n = sc.robotCount();
    if (sc.controller.law != Law::Proposed) return std::nullopt;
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
    requireValid(sc);
    Report r;
    r.steps = options.steps < 0 ? sc.steps : options.steps;
    if (r.steps < 1 || r.steps > Limits::kMaxSteps)
        throw InputError("steps", "must be in 1.." + std::to_string(Limits::kMaxSteps));
    r.c1 = checkC1(sc);
    r.c2 = checkC2(sc);
    sampleLeaderVelocity(sc.leaderVelocity, r.steps);  // the simulated horizon must be finite (throws)
    const LeaderVelocityBound d1 = leaderVelocityBoundOver(sc.leaderVelocity, r.steps);
    r.d1Bar = d1.bar;
    r.d1Horizon = d1.horizon;
    r.d1Note = d1.note;
    r.quantizationErrorBound = quantizationErrorBound(sc.controller.step, sc.controller.vbar, sc.controller.rotationDivisions);
    Theorem1Options t1 = options.theorem1;
    if (!t1.cancel) t1.cancel = options.cancel;
    r.theorem1 = theorem1Sum(sc, t1);
    if (r.theorem1.finite) r.theorem1Bound = (1.0 + r.theorem1.sum) * r.quantizationErrorBound;
    if (options.simulate) {
        FiguresObserver figures(sc.formation);
        SimulationOptions so;
        so.steps = r.steps;
        so.cancel = options.cancel;
        simulate(sc, so, {&figures});
        r.run = figures.figures();
        r.simulated = true;
    }
    applyLemma1(sc, r);
    applyTheorem1Premises(sc, r);
    return r;
}

} // namespace formation
