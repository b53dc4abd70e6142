#pragma once
// The followers' position laws, one unit each (core/src/law_*.cpp): everything
// the rest of the program needs to know about a law lives in its ControlLaw.
//  - its desired-velocity rule u-tilde_i for the reference FormationController;
//  - its follower matrices: the matrix whose eigenvalues (C2) tests (D_f A_f
//    for (9), I - k L_ff for (5)) and the rows of the recurrence of Theorem 1
//    (G of the Kronecker-reduced F* of (22), or F = I - k L of Remark 1);
//  - which checks apply to it, with the reason when one does not;
//  - its parameters (names, scenario keys, ranges, tooltips), read by the
//    parameter panel, the file reader/writer and the CLI;
//  - whether FastStepper has a kernel for it (simulate() falls back to the
//    reference controller otherwise, with identical results).
// docs/architecture.md ("A new law") lists the files a new law touches.

#include "formation/types.h"

#include <complex>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace formation {

struct ControllerParams;
struct Scenario;
struct LoopState;
struct C2Result;
struct Diagnostic;

/// The law in force for the followers (the leader always follows d_1(t)).
enum class Law {
    Proposed,  ///< K'_i0, eq. (9)
    Existing  ///< K_i0, eq. (5)
};

/// A numeric scenario parameter edited by name. Valid values are finite,
/// > 0 and at most Limits::kMaxMagnitude (validate() checks them).
struct ParameterSpec {
    const char* key;  ///< name inside its file object and for the CLI / sweeps: "kappa"
    const char* path;  ///< JSON path in the file and in errors: "controller.kappa"
    const char* symbol;  ///< label (UTF-8): "κ"
    const char* unit;  ///< spin-box suffix: " m" or ""
    const char* tooltip;  ///< with the equation it appears in
    double uiMin, uiMax, uiStep;  ///< the spin box's range and step
    int decimals;
    double (*get)(const Scenario&);
    void (*set)(Scenario&, double);
};

/// Whether a check of Sect. 4 covers a law; `reason` says why not (or on what grounds).
struct Applicability {
    bool applies = true;
    const char* reason = "";
};

/// Row i of a follower matrix K: K_ii and K_ij for every j in N_i (rows are
/// uniform over the in-neighbours; |N_i| = degree).
struct FollowerRow {
    double self = 0.0;
    double neighbour = 0.0;
};

/// Row i >= 2 of the recurrence U_{l+1} = B U_l - C U_{l-1} that Theorem 1's
/// series iterates: B_ii, B_ij and C_ij for j in N_i (the leader's row is e_1).
struct SeriesRow {
    double self = 0.0;
    double neighbour = 0.0;
    double memory = 0.0;  ///< C_ij; 0 for a law without the y_j term
};

/// The shapes of u-tilde_i FastStepper's vector kernel computes.
struct FastKernel {
    enum class Form {
        NeighbourMean,  ///< (1/|N_i|) sum_j (xi_j0 - gain (x_i - x_j - r_ij)), as (9)
        NeighbourSum  ///< -gain sum_j (x_i - x_j - r_ij), as (5)
    };
    Form form = Form::NeighbourMean;
    double gain = 0.0;
};

class ControlLaw {
public:
    virtual ~ControlLaw() = default;

    virtual Law id() const = 0;
    /// The value of controller.law in files: "proposed".
    virtual const char* key() const = 0;
    /// The paper's equation: "(9)" (the CLI prints "proposed (9)").
    virtual const char* equation() const = 0;
    /// For menus: "Proposed K′ᵢ₀, eq. (9)".
    virtual const char* title() const = 0;
    virtual const char* tooltip() const = 0;
    /// The parameters only this law reads (shared ones: sharedParameters()).
    virtual std::span<const ParameterSpec* const> parameters() const = 0;

    /// u-tilde_i(t) of follower i with in-neighbours nb (non-empty), before
    /// the avoidance term (11). The reference: FastStepper's kernels match it bit for bit.
    virtual Vec2 followerVelocity(int i, std::span<const int> nb, const LoopState& s,
                                  const std::vector<Vec2>& formation, const ControllerParams& p) const = 0;

    /// Row of the follower matrix whose eigenvalues (C2) tests.
    virtual FollowerRow c2Row(int degree, const ControllerParams& p) const = 0;
    /// (C2)'s verdict from the sorted eigenvalues in `r` (holds, kappaMax, epsilon, note).
    virtual void c2Verdict(const ControllerParams& p, C2Result& r) const = 0;
    /// Row of the Theorem 1 recurrence (degree >= 1).
    virtual SeriesRow theorem1Row(int degree, const ControllerParams& p) const = 0;
    /// True when C != 0 (G of (22) is 2n x 2n; else F is n x n).
    virtual bool theorem1HasMemory() const = 0;
    /// The largest |mu| among the eigenvalues mu of the twin's tracking matrix
    /// (M of (12) for (9)) that belong to the eigenvalue `lambda` of the (C2)
    /// matrix (docs/analysis.md, "Settling"). Followers without in-neighbours
    /// are not covered (their ũ is 0: radius 1 for every law).
    virtual double trackingRadius(std::complex<double> lambda, const ControllerParams& p) const = 0;

    virtual Applicability c2() const { return {}; }
    virtual Applicability lemma1() const { return {}; }
    virtual Applicability theorem1() const { return {}; }

    /// Warnings about this law's parameters for validate() (e.g. kappa >= 1 for (9)).
    virtual void diagnose(const Scenario&, std::vector<Diagnostic>&) const {}

    /// FastStepper's kernel for this law and these parameters, if it has one.
    virtual std::optional<FastKernel> fastKernel(const ControllerParams&) const { return std::nullopt; }
};

/// The registered laws, in menu order.
std::span<const ControlLaw* const> allLaws();
const ControlLaw& lawOf(Law law);
const ControlLaw& lawOf(const ControllerParams& params);
/// nullptr for an unknown key.
const ControlLaw* findLaw(std::string_view key);

/// Parameters every law reads: v-bar and s of (6)-(8), kappa_phi and r of (10).
std::span<const ParameterSpec* const> sharedParameters();
/// Every law's parameters (each once) then the shared ones: the order of the file.
std::span<const ParameterSpec* const> allParameters();
/// nullptr for an unknown key.
const ParameterSpec* findParameter(std::string_view key);

namespace laws {
const ControlLaw& proposed();  ///< law (9), core/src/law_proposed.cpp
const ControlLaw& existing();  ///< law (5), core/src/law_existing.cpp
}  // namespace laws

}  // namespace formation
