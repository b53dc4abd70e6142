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

/// Size above which the eigenvalues of a strongly connected group of
/// followers (dense, O(m^3)) are not computed; (C2) then says "not computed".
/// Lemma 1 and Theorem 1 have no size limit (sparse; docs/analysis.md).
inline constexpr int kMaxEigenBlockSize = 2000;

/// (C2), eqs. (14)-(15). Proposed law: lambda_i = eigenvalues of D_f A_f
/// (computed per strongly connected block: D_f A_f is block-triangular in
/// that order), eps_i = 2|1-l|^2 (1-|l|^2) / (|1-l|^4 + 4 Im(l)^2), and
/// (C2) holds when kappa < kappa_max = min{1, eps_i}.
/// Existing law (5) (not in the paper's Sect. 4): the fixed-formation
/// analogue, eigenvalues of I - k L_ff with (C2) when all |lambda| < 1.
struct C2Result {
    bool computed = true;  ///< false when a block is too large (see note)
    bool holds = false;
    std::optional<double> kappaMax;  ///< proposed law only
    std::vector<std::complex<double>> eigenvalues;  ///< sorted by real, then imaginary part, descending
    std::vector<double> epsilon;  ///< eps_i in the order of eigenvalues (proposed law)
    /// Closed groups: strongly connected groups of >= 2 followers with no edge
    /// into them from outside (nor from the leader), 0-based. Each gives D_f A_f
    /// (and I - k L_ff) the eigenvalue 1 exactly: eps = 0, kappa_max = 0, (C2) fails.
    std::vector<std::vector<int>> closedGroups;
    std::string note;
};
C2Result checkC2(const Scenario& scenario);

/// eps of eq. (15) for one eigenvalue (0 where |1 - lambda| = 0).
double epsilonOf(std::complex<double> lambda);

/// rho(M) from (C2)'s eigenvalues and the law (ControlLaw::trackingRadius);
/// at least 1 when a follower has no in-neighbours; null when c2 is not computed.
std::optional<double> trackingSpectralRadius(const Scenario& scenario, const C2Result& c2);
/// ceil(ln 0.01 / ln rho), at least 1 (rho = 0 gives 1); null for rho >= 1 or not finite.
std::optional<int> settlingStepsOf(std::optional<double> rho);

/// The certified worst-case settling of the twin's tracking error
/// (docs/analysis.md, "Settling"): with T = M of (12) for (9) (I - k L_ff for
/// (5)), steps = the first t after which ||T^t||_inf <= 0.01 for every later t,
/// and peak = max_t ||T^t||_inf (the transient from the worst start, >= 1).
struct WorstSettling {
    bool computed = false;  ///< false: note says why (never settles, or not certified)
    std::optional<int> steps;
    std::optional<double> peak;
    int horizon = 0;  ///< ||T^t|| computed for t <= horizon (the certificate's window ends there)
    std::string note;
};
/// ||T^t|| row by row up to a horizon, and a certificate for every later t:
/// once ||T^m|| <= 1 and the last m norms are <= 0.01, all later ones are.
/// `rho` >= 1 gives "never settles" at once; `workLimit` bounds the
/// multiply-adds (at least 1000 and at most 2e6 steps).
WorstSettling worstCaseSettling(const Scenario& scenario, std::optional<double> rho, double workLimit = 2e8);

/// d-bar_1 = max_t ||d_1(t)||_inf over the samples (Lemma 1).
double leaderVelocityBound(const std::vector<Vec2>& d1);

/// d-bar_1 over the longer horizon Lemma 1 needs (it assumes ||d_1(t)|| <= d-bar_1
/// for every t >= 0): t = 0..horizon-1 with horizon = leaderVelocityHorizon().
struct LeaderVelocityBound {
    double bar = 0.0;  ///< max ||d_1(t)||_inf over the finite samples
    int horizon = 0;  ///< samples t = 0..horizon-1
    bool bounded = true;  ///< false: d_1 is not finite somewhere, or still grows at the end
    bool declared = false;  ///< bar is leader_velocity.bound
    std::string note;  ///< why not bounded
    std::string warning;  ///< bounded, but the sampled max could understate the sup
};
/// max(10 N, kMinLeaderVelocityHorizon) samples, capped at kMaxLeaderVelocityHorizon
/// and by the expression work limit, never fewer than N (docs/analysis.md).
int leaderVelocityHorizon(const LeaderVelocity& velocity, int steps);
inline constexpr int kMaxLeaderVelocityHorizon = 2000000;
inline constexpr int kMinLeaderVelocityHorizon = 20000;
/// The declared leader_velocity.bound against every sample t = 0..H-1 of d_1
/// (H = leaderVelocityHorizon): empty when respected, else the one-line reason.
std::string checkDeclaredBound(const LeaderVelocity& velocity, int steps);
/// Without a declared bound: "still grows" when the max over the second half
/// of the horizon exceeds the max over the first half by more than 1e-3
/// (relative); bounded but "could be understated" (a warning) when it exceeds
/// it by more than 1e-6 (docs/analysis.md, "d-bar_1"). With a declared bound:
/// bar = the bound, after checkDeclaredBound (throws InputError naming
/// leader_velocity.bound when a sample exceeds it).
/// Old rule, replaced: "Still grows": the max over the last tenth of the horizon exceeds the max
/// before it (relative 1e-9). Never throws for values past N.
LeaderVelocityBound leaderVelocityBoundOver(const LeaderVelocity& velocity, int steps);

/// Lemma 1, the paper's eq. (13) (`lemma1_paper`; not a bound in general, docs/paper-notes.md): 2 d-bar_1 ||(I_{2(n-1)} - M)^{-1}||_inf with M of (12).
/// nullopt when I - M is singular or for the existing law. Uses
/// (I - M)^{-1} = [[R/k, -(R - I)/k], [R/k, I - (R - I)/k]], R = (I - D_f A_f)^{-1},
/// with the rows of R from a sparse LU of (I - D_f A_f)^T, 256 at a time.
std::optional<double> lemma1Bound(const Scenario& scenario, double d1Bar);
/// The same norm from the full 2(n-1) x 2(n-1) matrix (reference for tests).
std::optional<double> lemma1NormDirect(const Scenario& scenario);

/// Lemma 2, eq. (20): e-bar = sqrt((s/2)^2 + (1 - cos(pi/8)) (4 vbar^2 + sqrt(2) s vbar)),
/// and for a rotation step pi/m (docs/rotation-step.md)
/// e-bar(m) = sqrt((s/2)^2 + (1 - cos(pi/(2m))) (4 vbar^2 + sqrt(2) s vbar)); m = 4 is (20).
double quantizationErrorBound(double step, double vbar, int rotationDivisions = 4);

/// e-bar_inf: the sup of ||g - v||_inf over the quantization error set of (8)
/// (every v in [-vbar, vbar]^2, every heading, step s, rotation step pi/m);
/// certified from above to 1e-10 vbar (core/src/quantization_inf.cpp,
/// docs/analysis.md). NaN for s <= 0, vbar <= 0 or m < 1.
double quantizationErrorInf(double step, double vbar, int rotationDivisions = 4);

struct Theorem1Options {
    double tolerance = 1e-12;  ///< stop when the certified tail is below tolerance * max(1, sum)
    /// Term limit; 0: automatic (theorem1TermLimit). When it runs out with a
    /// certified tail above the tolerance, that (looser) certified tail is used.
    int maxTerms = 0;
    /// Called now and then with (terms so far, current tail estimate); return false to cancel.
    std::function<bool(int, double)> progress;
    const std::atomic<bool>* cancel = nullptr;
};

struct Theorem1Result {
    bool finite = false;
    double sum = 0.0;  ///< partial sum + certified tail bound of sum_l ||F*^{l+1} - F*^l||_inf
    double partialSum = 0.0;
    double tailBound = 0.0;
    int terms = 0;
    std::string reason;  ///< why not finite
};

/// The automatic term limit: a budget of kTheorem1Work multiply-adds of the
/// recurrence, at least 20 000 and at most 2 * 10^6 terms (docs/analysis.md).
int theorem1TermLimit(const Scenario& scenario);
inline constexpr double kTheorem1Work = 1e9;
/// Memory limit of the state theorem1Sum keeps (two doubles per robot pair
/// (i, j) with j an ancestor of i); above it the bound is "not computed".
inline constexpr double kTheorem1MaxStateBytes = 2e9;

/// The series of Theorem 1, eq. (21), on the Kronecker-reduced 2n x 2n
/// G = [[I + DA - kappa DL, -DA], [I, 0]] (proposed law) or, per Remark 1,
/// F = I - k L (existing law, leader row zero). See docs/analysis.md for the
/// stop rule: with Pi = 1 w^T (w = e_1, G Pi = Pi G = Pi), the terms obey
/// P_{l+m} = (G^m - Pi) P_l, so once rho = ||G^m - Pi|| < 1 the tail after N
/// is at most rho / (1 - rho) times the sum of the last m terms.
/// Throws Cancelled when cancelled.
Theorem1Result theorem1Sum(const Scenario& scenario, const Theorem1Options& options = {});

/// The sharp Theorem 1 (docs/analysis.md): S_B = max over the n position rows r
/// of sum_{l>=1} ||row_r((G^l - G^{l-1}) B)||_1, B = [I_n; 0] (proposed law,
/// G of (22)) or B = I_n (existing law, G = I - k L), with the same certified
/// tail as theorem1Sum; E <= (1 + S_B) e-bar_inf. `sum` is S_B.
Theorem1Result theorem1SharpSum(const Scenario& scenario, const Theorem1Options& options = {});

/// Lemma 1, certified (docs/analysis.md): S_L = max over the followers i of
/// sum_{l>=0} |h_i(l) - h_i(l-1)|, h_i(l) = row_i(M^l) [1; 0] the impulse
/// response of the twin's error recursion (12), h_i(-1) = 0, with the
/// certified tail of theorem1Sum; the bound is d-bar_1 S_L for every d_1 with
/// ||d_1(t)||_inf <= d-bar_1 (core/src/lemma1_certified.cpp). `sum` is S_L. Law (9) only.
Theorem1Result lemma1Series(const Scenario& scenario, const Theorem1Options& options = {});

struct AnalysisOptions {
    int steps = -1;  ///< horizon override (-1: scenario.steps)
    bool simulate = true;  ///< run the simulation for the measured figures
    Theorem1Options theorem1;
    const std::atomic<bool>* cancel = nullptr;
};

struct Report {
    int steps = 0;
    C1Result c1;
    C2Result c2;
    double d1Bar = 0.0;
    int d1Horizon = 0;  ///< d1Bar is the max over t = 0..d1Horizon-1
    std::string d1Note;  ///< non-empty when d_1 is not bounded over that horizon
    bool d1Declared = false;  ///< d1Bar is the file's leader_velocity.bound
    std::string d1Caution;  ///< bounded, but the sampled d1Bar could be understated
    /// d-bar_1 S_L, the certified Lemma 1 (lemma1Series); null when a premise
    /// of Lemma 1 fails or S_L is not finite (lemma1Note says which).
    std::optional<double> lemma1Bound;
    std::string lemma1Note;
    /// The paper's (13), 2 d-bar_1 ||(I - M)^{-1}||: not a bound in general
    /// (docs/paper-notes.md); null under the same premises as lemma1Bound.
    std::optional<double> lemma1Paper;
    double lemma1Sum = 0.0;  ///< S_L (with its certified tail) when lemma1Bound is set
    double quantizationErrorBound = 0.0;
    /// rho(M): the spectral radius of the twin's tracking matrix, M of (12) for
    /// (9), I - k L_ff for (5); null when (C2)'s eigenvalues were not computed.
    std::optional<double> rhoM;
    /// ceil(ln 0.01 / ln rho(M)) (at least 1): steps for the twin's tracking error
    /// to shrink 100-fold at the asymptotic rate; null when rho(M) >= 1 or unknown.
    std::optional<int> rateSteps;
    /// The certified worst case (worstCaseSettling): the first t after which
    /// ||T^t||_inf <= 0.01 for all later t; null when it never settles or is
    /// not certified (settlingNote says why).
    std::optional<int> settlingSteps;
    std::optional<double> transientPeak;  ///< max_t ||T^t||_inf
    std::string settlingNote;
    Theorem1Result theorem1;
    std::optional<double> theorem1Bound;  ///< (1 + sum) * e-bar, when finite
    /// The premises of Theorem 1 hold: (C1), (C2), sat never acted in the run,
    /// avoidance off. Otherwise theorem1Note says which fail and the bound is
    /// only a number, not a guarantee.
    bool theorem1Guaranteed = false;
    std::string theorem1Note;
    /// e-bar_inf = quantizationErrorInf(s, vbar, m).
    double quantizationErrorInf = 0.0;
    Theorem1Result theorem1SharpSeries;  ///< S_B (theorem1SharpSum)
    /// (1 + S_B) e-bar_inf, when S_B is finite; its premises are Theorem 1's
    /// (theorem1Guaranteed, theorem1Note).
    std::optional<double> theorem1Sharp;
    bool simulated = false;
    RunFigures run;
};

/// Lemma 1 with its premises: sets lemma1Bound (null when a premise fails or
/// I - M is singular) and lemma1Note. Needs c1, c2, d1*, and run when simulated.
void applyLemma1(const Scenario& scenario, Report& report, const Theorem1Options& options = {});
/// Sets theorem1Guaranteed and theorem1Note from c1, c2, run and the scenario.
void applyTheorem1Premises(const Scenario& scenario, Report& report);

/// Everything above for one scenario: the quick, run and dense stages of
/// formation/pipeline.h in that order. Throws InputError / NumericalError /
/// Cancelled like simulate().
Report analyze(const Scenario& scenario, const AnalysisOptions& options = {});

/// The JSON object `formation-cli analyze` prints (keys in docs/cli.md).
std::string reportToJson(const Report& report);

/// The measured figures of one run as a JSON object (the "analysis"
/// attribute of `formation-cli simulate --h5`, keys in docs/cli.md).
std::string runFiguresToJson(const RunFigures& figures);

}  // namespace formation
