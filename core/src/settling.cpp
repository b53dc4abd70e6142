// rho(M) and the settling steps of the twin's tracking error (docs/analysis.md,
// "Settling"): for (9), M of (12) is the followers' block of G of (22), whose
// eigenvalues follow from those of D_f A_f that (C2) already computed.

#include "formation/analysis.h"
#include "formation/controller.h"

#include <algorithm>
#include <cmath>

namespace formation {

std::optional<double> trackingSpectralRadius(const Scenario& sc, const C2Result& c2) {
    if (!c2.computed) return std::nullopt;
    const ControlLaw& law = lawOf(sc.controller);
    double rho = 0.0;
    for (auto l : c2.eigenvalues) rho = std::max(rho, law.trackingRadius(l, sc.controller));
    // A follower without in-neighbours has u-tilde = 0: it never closes its
    // error (eigenvalue 1 of M, which the eigenvalue 0 of D_f A_f hides).
    const Topology topo = Topology::fromEdges(sc.robotCount(), sc.edges);
    for (int i = 1; i < sc.robotCount(); ++i)
        if (topo.degree(i) == 0) rho = std::max(rho, 1.0);
    // A closed group has lambda = 1 exactly; rounding may leave 1 - 1e-16.
    if (!c2.closedGroups.empty()) rho = std::max(rho, 1.0);
    if (!std::isfinite(rho)) return std::nullopt;
    return rho;
}

std::optional<int> settlingStepsOf(std::optional<double> rho) {
    if (!rho || !std::isfinite(*rho) || *rho >= 1.0 || *rho < 0.0) return std::nullopt;
    if (*rho == 0.0) return 1;  // the limit of ceil(ln 0.01 / ln rho) as rho -> 0+
    const double steps = std::ceil(std::log(0.01) / std::log(*rho));
    if (!(steps < 2e9)) return std::nullopt;  // rho within 1e-9 of 1: not an int
    return std::max(1, static_cast<int>(steps));
}

}  // namespace formation
