// The proposed law K'_i0, eq. (9): u-tilde_i = (1/|N_i|) sum_j (y_j - kappa (x_i - x_j - r_ij)),
// y_j = xi_j0 the displacement robot j made at t - 1. The paper's Sect. 4
// (C2), Lemma 1 and Theorem 1 are about this law.

#include "formation/analysis.h"
#include "formation/controller.h"
#include "formation/error.h"
#include "formation/laws.h"
#include "formation/scenario.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace formation {

namespace {

const ParameterSpec kKappa{"kappa",
                           "controller.kappa",
                           "\u03ba",
                           "",
                           "\u03ba: gain of the proposed law (9); (C2) needs \u03ba < \u03ba_max \u2264 1.",
                           0.0001,
                           10,
                           0.01,
                           4,
                           [](const Scenario& s) { return s.controller.kappa; },
                           [](Scenario& s, double v) { s.controller.kappa = v; }};
const std::array<const ParameterSpec*, 1> kParameters{&kKappa};

class ProposedLaw final : public ControlLaw {
public:
    Law id() const override { return Law::Proposed; }
    const char* key() const override { return "proposed"; }
    const char* equation() const override { return "(9)"; }
    const char* title() const override { return "Proposed K\u2032\u1d62\u2080, eq. (9)"; }
    const char* tooltip() const override {
        return "The proposed law (9) with gain \u03ba: each follower repeats its neighbours' last displacement "
               "and corrects its offset, so it tracks a moving leader (Fig. 7).";
    }
    std::span<const ParameterSpec* const> parameters() const override { return kParameters; }

    Vec2 followerVelocity(int i, std::span<const int> nb, const LoopState& s, const std::vector<Vec2>& formation,
                          const ControllerParams& p) const override {
        // (9): (1/|N_i|) sum_j (y_j - kappa (x_i - x_j - r_ij)), r_ij = p_i - p_j
        const Vec2 pi = formation[static_cast<std::size_t>(i)];
        double ax = 0.0, ay = 0.0;
        for (int j : nb) {
            const Vec2 pj = formation[static_cast<std::size_t>(j)];
            ax += s.yx[j] - p.kappa * (s.x[i] - s.x[j] - (pi.x - pj.x));
            ay += s.yy[j] - p.kappa * (s.y[i] - s.y[j] - (pi.y - pj.y));
        }
        ax /= static_cast<double>(nb.size());
        ay /= static_cast<double>(nb.size());
        return {ax, ay};
    }

    // (C2): the eigenvalues of D_f A_f, eqs. (14)-(15).
    FollowerRow c2Row(int degree, const ControllerParams&) const override {
        return {0.0, degree > 0 ? 1.0 / degree : 0.0};
    }
    void c2Verdict(const ControllerParams& p, C2Result& r) const override {
        double km = 1.0;  // kappa_max = min{1, eps_i}
        for (auto l : r.eigenvalues) {
            // |lambda| <= 1 (D_f A_f is substochastic), so eps >= 0: a negative
            // value is rounding on the unit circle (a periodic closed group).
            r.epsilon.push_back(std::max(0.0, epsilonOf(l)));
            km = std::min(km, r.epsilon.back());
        }
        if (!r.closedGroups.empty()) km = 0.0;  // lambda = 1: eps = 0
        r.kappaMax = km;
        r.holds = r.computed && p.kappa < km;
    }

    // Theorem 1: G = [[I + DA - kappa DL, -DA], [I, 0]] (docs/paper-notes.md, "(22)").
    SeriesRow theorem1Row(int degree, const ControllerParams& p) const override {
        return {1.0 - p.kappa, (1.0 + p.kappa) / degree, 1.0 / degree};
    }
    bool theorem1HasMemory() const override { return true; }

    // M of (12) is G of (22) on the followers: [[(1 - kappa) I + (1 + kappa) D_f A_f, -D_f A_f], [I, 0]].
    // Its blocks commute, so each eigenvalue lambda of D_f A_f gives the two roots of
    // mu^2 - (1 - kappa + (1 + kappa) lambda) mu + lambda = 0 (docs/analysis.md, "Settling").
    double trackingRadius(std::complex<double> lambda, const ControllerParams& p) const override {
        const std::complex<double> beta = (1.0 - p.kappa) + (1.0 + p.kappa) * lambda;
        if (lambda == 0.0) return std::abs(beta);  // roots beta and 0, exactly
        // The root of larger modulus without cancellation, the other from mu1 mu2 = lambda.
        const std::complex<double> root = std::sqrt(beta * beta - 4.0 * lambda);
        const std::complex<double> mu1 = 0.5 * (std::real(std::conj(beta) * root) >= 0.0 ? beta + root : beta - root);
        return std::max(std::abs(mu1), std::abs(lambda) / std::abs(mu1));
    }

    void diagnose(const Scenario& sc, std::vector<Diagnostic>& out) const override {
        const double kappa = sc.controller.kappa;
        if (std::isfinite(kappa) && kappa >= 1.0 && sc.robotCount() > 1) {
            out.push_back({Diagnostic::Severity::Warning, "controller.kappa",
                           formatValue(kappa) + " >= 1: (C2) cannot hold (kappa_max = min{1, eps_i} <= 1, eq. (15))"});
        }
    }

    std::optional<FastKernel> fastKernel(const ControllerParams& p) const override {
        return FastKernel{FastKernel::Form::NeighbourMean, p.kappa};
    }
};

}  // namespace

const ControlLaw& laws::proposed() {
    static const ProposedLaw law;
    return law;
}

}  // namespace formation
