#pragma once
// Analysis of a design (Sect. 4): the graph condition (C1), the gain
// condition (C2) with (14)-(15), the bounds of Lemma 1 (12)-(13), Lemma 2
// (20) and Theorem 1 (21)-(22), and the measured figures of a run.

#include "formation/history.h"
#include "formation/scenario.h"

#include <atomic>
#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace formation {

/// (C1): every follower is reachable from robot 1 along directed edges
/// (breadth-first search with Boost.Graph).
struct C1Result {
    bool holds = true;
    std::vector<int> unreachable;  ///< 0-based followers robot 1 cannot reach
};
C1Result checkC1(const Scenario& scenario);

/// Size above which the dense parts of the analysis (eigenvalues of strongly
/// connected blocks larger than this, Lemma 1, Theorem 1) are not computed.
inline constexpr int kMaxDenseAnalysisSize = 2000;

/// (C2), eqs. (14)-(15). Proposed law: lambda_i = eigenvalues of D_f A_f
/// (computed per strongly connected block: D_f A_f is block-triangular in
/// that order), eps_i = 2|1-l|^2 (1-|l|^2) / (|1-l|^4 + 4 Im(l)^2), and
/// (C2) holds when kappa < kappa_max = min{1, eps_i}.
/// Existing law (5) (not in the paper's Sect. 4): the fixed-formation
/// analogue, eigenvalues of I - k L_ff with (C2) when all |lambda| < 1.
struct C2Result {
    bool computed = true;          ///< false when a block is too large (see note)
    bool holds = false;
    std::optional<double> kappaMax;  ///< proposed law only
    std::vector<std::complex<double>> eigenvalues;  ///< sorted by real, then imaginary part, descending
    std::vector<double> epsilon;   ///< eps_i in the order of eigenvalues (proposed law)
    std::string note;
};
C2Result checkC2(const Scenario& scenario);

/// eps of eq. (15) for one eigenvalue (0 where |1 - lambda| = 0).
double epsilonOf(std::complex<double> lambda);

/// d-bar_1 = max_t ||d_1(t)||_inf over the samples (Lemma 1).
double leaderVelocityBound(const std::vector<Vec2>& d1);

/// Lemma 1, eq. (13): 2 d-bar_1 ||(I_{2(n-1)} - M)^{-1}||_inf with M of (12).
/// nullopt when I - M is singular (or n is above kMaxDenseAnalysisSize).
/// Uses (I - M)^{-1} = [[R/k, -(R - I)/k], [R/k, I - (R - I)/k]], R = (I - D_f A_f)^{-1}.
std::optional<double> lemma1Bound(const Scenario& scenario, double d1Bar);
/// The same norm from the full 2(n-1) x 2(n-1) matrix (reference for tests).
std::optional<double> lemma1NormDirect(const Scenario& scenario);

/// Lemma 2, eq. (20): e-bar = sqrt((s/2)^2 + (1 - cos(pi/8)) (4 vbar^2 + sqrt(2) s vbar)).
double quantizationErrorBound(double step, double vbar);

struct Theorem1Options {
    double tolerance = 1e-12;  ///< stop when the certified tail is below tolerance * max(1, sum)
    int maxTerms = 20000;
    /// Called now and then with (terms so far, current tail estimate); return false to cancel.
    std::function<bool(int, double)> progress;
    const std::atomic<bool>* cancel = nullptr;
};

struct Theorem1Result {
    bool finite = false;
    double sum = 0.0;        ///< partial sum + certified tail bound of sum_l ||F*^{l+1} - F*^l||_inf
    double partialSum = 0.0;
    double tailBound = 0.0;
    int terms = 0;
    std::string reason;      ///< why not finite
};

/// The series of Theorem 1, eq. (21), on the Kronecker-reduced 2n x 2n
/// G = [[I + DA - kappa DL, -DA], [I, 0]] (proposed law) or, per Remark 1,
/// F = I - k L (existing law, leader row zero). See docs/analysis.md for the
/// stop rule: with Pi = 1 w^T (w = e_1, G Pi = Pi G = Pi), the terms obey
/// P_{l+m} = (G^m - Pi) P_l, so once rho = ||G^m - Pi|| < 1 the tail after N
/// is at most rho / (1 - rho) times the sum of the last m terms.
/// Throws Cancelled when cancelled.
Theorem1Result theorem1Sum(const Scenario& scenario, const Theorem1Options& options = {});

struct AnalysisOptions {
    int steps = -1;                  ///< horizon override (-1: scenario.steps)
    bool simulate = true;            ///< run the simulation for the measured figures
    Theorem1Options theorem1;
    const std::atomic<bool>* cancel = nullptr;
};

struct Report {
    int steps = 0;
    C1Result c1;
    C2Result c2;
    double d1Bar = 0.0;
    std::optional<double> lemma1Bound;
    double quantizationErrorBound = 0.0;
    Theorem1Result theorem1;
    std::optional<double> theorem1Bound;  ///< (1 + sum) * e-bar, when finite
    bool simulated = false;
    RunFigures run;
};

/// Everything above for one scenario: the quick, run and dense stages of
/// formation/pipeline.h in that order. Throws InputError / NumericalError /
/// Cancelled like simulate().
Report analyze(const Scenario& scenario, const AnalysisOptions& options = {});

/// The JSON object `formation-cli analyze` prints (keys in docs/cli.md).
std::string reportToJson(const Report& report);

} // namespace formation
