// The existing consensus law K_i0, eq. (5): u-tilde_i = -k sum_j (x_i - x_j - r_ij).
// The paper's Sect. 4 does not analyse it; Remark 1 gives Theorem 1 with
// F = I - k L, and (C2) here is the fixed-formation analogue (every
// eigenvalue of I - k L_ff inside the unit circle).

#include "formation/analysis.h"
#include "formation/controller.h"
#include "formation/laws.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace formation {

namespace {

const ParameterSpec kK{"k",
                       "controller.k",
                       "k",
                       "",
                       "k: gain of the existing law (5).",
                       0.0001,
                       10,
                       0.01,
                       4,
                       [](const Scenario& s) { return s.controller.k; },
                       [](Scenario& s, double v) { s.controller.k = v; }};
const std::array<const ParameterSpec*, 1> kParameters{&kK};

class ExistingLaw final : public ControlLaw {
public:
    Law id() const override { return Law::Existing; }
    const char* key() const override { return "existing"; }
    const char* equation() const override { return "(5)"; }
    const char* title() const override { return "Existing K\u1d62\u2080, eq. (5)"; }
    const char* tooltip() const override {
        return "The existing consensus law (5) with gain k: followers correct their offsets only, so they lag "
               "behind a moving leader (Fig. 11).";
    }
    std::span<const ParameterSpec* const> parameters() const override { return kParameters; }

    Vec2 followerVelocity(int i, std::span<const int> nb, const LoopState& s, const std::vector<Vec2>& formation,
                          const ControllerParams& p) const override {
        // (5): -k sum_j (x_i - x_j - r_ij)
        const Vec2 pi = formation[static_cast<std::size_t>(i)];
        double ax = 0.0, ay = 0.0;
        for (int j : nb) {
            const Vec2 pj = formation[static_cast<std::size_t>(j)];
            ax -= p.k * (s.x[i] - s.x[j] - (pi.x - pj.x));
            ay -= p.k * (s.y[i] - s.y[j] - (pi.y - pj.y));
        }
        return {ax, ay};
    }

    // (C2) analogue: the eigenvalues of I - k L_ff.
    FollowerRow c2Row(int degree, const ControllerParams& p) const override { return {1.0 - p.k * degree, p.k}; }
    // The twin's tracking matrix under (5) is I - k L_ff itself, the (C2) matrix.
    double trackingRadius(std::complex<double> lambda, const ControllerParams&) const override {
        return std::abs(lambda);
    }
    void c2Verdict(const ControllerParams&, C2Result& r) const override {
        double rho = 0.0;
        for (auto l : r.eigenvalues) rho = std::max(rho, std::abs(l));
        if (!r.closedGroups.empty()) rho = std::max(rho, 1.0);
        r.holds = r.computed && rho < 1.0;
        const std::string rhoNote = "existing law (5): spectral radius of I - k L_ff = " + std::to_string(rho);
        if (r.computed) r.note = r.note.empty() ? rhoNote : rhoNote + "; " + r.note;
    }

    // Remark 1: F = I - k L with the leader's row e_1, no memory term.
    SeriesRow theorem1Row(int degree, const ControllerParams& p) const override {
        return {1.0 - p.k * degree, p.k, 0.0};
    }
    bool theorem1HasMemory() const override { return false; }

    Applicability c2() const override {
        return {true, "(C2) for law (5) is the fixed-formation analogue: all |\u03bb(I \u2212 k L_ff)| < 1"};
    }
    Applicability lemma1() const override { return {false, "Lemma 1 is about the proposed law (9)"}; }
    Applicability theorem1() const override { return {true, "Remark 1: Theorem 1 with F = I \u2212 k L"}; }

    std::optional<FastKernel> fastKernel(const ControllerParams& p) const override {
        return FastKernel{FastKernel::Form::NeighbourSum, p.k};
    }
};

}  // namespace

const ControlLaw& laws::existing() {
    static const ExistingLaw law;
    return law;
}

}  // namespace formation
