#include "report_json.h"

#include "formation/analysis.h"

#include <cmath>

namespace formation {

namespace {
nlohmann::ordered_json numberOrNull(std::optional<double> v) {
    if (!v || !std::isfinite(*v)) return nullptr;
    return *v;
}
nlohmann::ordered_json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }
/// What theorem1_sharp is, or why it is null / not a guarantee.
std::string theorem1SharpNote(const Report& r) {
    if (!r.theorem1SharpSeries.finite) return r.theorem1SharpSeries.reason;
    std::string s = "(1 + S_B) e-bar_inf, the sharp Theorem 1 (docs/analysis.md)";
    if (!r.theorem1Guaranteed) s += "; " + (r.theorem1Note.empty() ? std::string("not guaranteed") : r.theorem1Note);
    return s;
}
}  // namespace

nlohmann::ordered_json reportObject(const Report& r) {
    nlohmann::ordered_json j;
    j["c1"] = r.c1.holds;
    auto unreachable = nlohmann::ordered_json::array();
    for (int i : r.c1.unreachable) unreachable.push_back(i + 1);
    j["unreachable"] = unreachable;
    j["c2"] = r.c2.holds;
    j["kappa_max"] = numberOrNull(r.c2.kappaMax);
    auto eig = nlohmann::ordered_json::array();
    for (auto l : r.c2.eigenvalues) eig.push_back({l.real(), l.imag()});
    j["eigenvalues"] = eig;
    j["epsilon"] = r.c2.epsilon;
    if (!r.c2.closedGroups.empty()) {
        auto groups = nlohmann::ordered_json::array();
        for (const auto& g : r.c2.closedGroups) {
            auto members = nlohmann::ordered_json::array();
            for (int i : g) members.push_back(i + 1);
            groups.push_back(members);
        }
        j["closed_groups"] = groups;
    }
    j["rho_m"] = numberOrNull(r.rhoM);
    j["settling_steps"] = r.settlingSteps ? nlohmann::ordered_json(*r.settlingSteps) : nullptr;
    j["rate_steps"] = r.rateSteps ? nlohmann::ordered_json(*r.rateSteps) : nullptr;
    j["transient_peak"] = numberOrNull(r.transientPeak);
    if (!r.settlingSteps && !r.settlingNote.empty()) j["settling_note"] = r.settlingNote;
    j["d1_bar"] = r.d1Bar;
    j["d1_bar_horizon"] = r.d1Horizon;
    j["d1_bar_declared"] = r.d1Declared;
    if (!r.d1Note.empty()) j["d1_warning"] = r.d1Note;
    if (!r.d1Caution.empty()) j["d1_caution"] = r.d1Caution;
    j["lemma1_bound"] = numberOrNull(r.lemma1Bound);
    if (!r.lemma1Bound) j["lemma1_note"] = r.lemma1Note;
    j["lemma1_paper"] = numberOrNull(r.lemma1Paper);
    j["lemma1_paper_note"] = "the paper's (13), 2 d-bar_1 ||(I - M)^{-1}||: not a bound for every bounded d_1 "
                             "(docs/paper-notes.md); lemma1_bound is";
    j["quantization_error_bound"] = r.quantizationErrorBound;
    j["theorem1_sum"] = r.theorem1.finite ? nlohmann::ordered_json(r.theorem1.sum) : nullptr;
    j["theorem1_bound"] = numberOrNull(r.theorem1Bound);
    j["theorem1_terms"] = r.theorem1.terms;
    if (r.theorem1.finite) j["theorem1_tail"] = r.theorem1.tailBound;
    j["theorem1_guaranteed"] = r.theorem1Guaranteed;
    if (!r.theorem1.finite) j["theorem1_reason"] = r.theorem1.reason;
    if (!r.theorem1Note.empty()) j["theorem1_note"] = r.theorem1Note;
    j["quantization_error_inf"] = finiteOrNull(r.quantizationErrorInf);
    j["theorem1_sharp"] = numberOrNull(r.theorem1Sharp);
    j["theorem1_sharp_sum"] =
        r.theorem1SharpSeries.finite ? nlohmann::ordered_json(r.theorem1SharpSeries.sum) : nullptr;
    j["theorem1_sharp_note"] = theorem1SharpNote(r);
    if (r.simulated) {
        j["performance_index"] = r.run.performanceIndex;
        j["saturated"] = r.run.saturated;
        j["min_distance"] = finiteOrNull(r.run.minDistance);
        j["final_formation_error"] = r.run.finalFormationError;
    }
    return j;
}

std::string reportToJson(const Report& r) { return reportObject(r).dump(1) + "\n"; }

std::string runFiguresToJson(const RunFigures& f) {
    nlohmann::ordered_json j;
    j["performance_index"] = f.performanceIndex;
    j["performance_index_time"] = f.performanceIndexTime;
    j["saturated"] = f.saturated;
    j["first_saturation_time"] = f.saturated ? nlohmann::ordered_json(f.firstSaturationTime) : nullptr;
    j["min_distance"] = finiteOrNull(f.minDistance);
    j["min_distance_time"] = f.minDistanceTime;
    j["min_distance_robots"] = {f.minDistancePair[0] + 1, f.minDistancePair[1] + 1};
    j["final_formation_error"] = f.finalFormationError;
    return j.dump(1) + "\n";
}

}  // namespace formation
