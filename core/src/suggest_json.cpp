// The JSON of `formation-cli suggest` (docs/cli.md): robots 1-based as in files.

#include "formation/suggest.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace formation {

namespace {

using Json = nlohmann::ordered_json;

Json orNull(std::optional<double> v) { return v && std::isfinite(*v) ? Json(*v) : Json(nullptr); }
Json orNull(std::optional<int> v) { return v ? Json(*v) : Json(nullptr); }
Json edgeJson(const Edge& e) { return Json::array({e.from + 1, e.to + 1}); }

Json effects(const std::vector<EdgeEffect>& list) {
    Json out = Json::array();
    for (const EdgeEffect& e : list) {
        Json j;
        j["edge"] = edgeJson(e.edge);
        j["theorem1_bound"] = orNull(e.theorem1Bound);
        j["kappa_max"] = orNull(e.kappaMax);
        j["settling_steps"] = orNull(e.settlingSteps);
        j["theorem1_guaranteed"] = e.guaranteed;
        if (!e.guaranteed && !e.note.empty()) j["theorem1_note"] = e.note;
        out.push_back(std::move(j));
    }
    return out;
}

}  // namespace

std::string suggestionsToJson(const Scenario&, const std::vector<Edge>& repair, const EdgeRanking& ranking,
                              const std::optional<KappaAdvice>& kappa) {
    Json j;
    Json rep = Json::array();
    for (const Edge& e : repair) rep.push_back(edgeJson(e));
    j["c1_repair"] = rep;
    j["theorem1_bound"] = orNull(ranking.theorem1Bound);
    j["improve"] = ranking.computed ? effects(ranking.additions) : Json(nullptr);
    j["remove"] = ranking.computed ? effects(ranking.removals) : Json(nullptr);
    j["candidates"] = ranking.candidates;
    if (!ranking.computed) j["improve_note"] = ranking.note;
    if (!kappa || !kappa->best) {
        j["kappa"] = nullptr;
        if (kappa && !kappa->note.empty()) j["kappa_note"] = kappa->note;
    } else {
        Json k;
        k["best"] = *kappa->best;
        k["theorem1_bound"] = orNull(kappa->theorem1Bound);
        k["settling_steps"] = orNull(kappa->settlingSteps);
        k["rate_steps"] = orNull(kappa->rateSteps);
        k["transient_peak"] = orNull(kappa->transientPeak);
        k["theorem1_guaranteed"] = kappa->guaranteed;
        if (!kappa->note.empty()) k["note"] = kappa->note;
        k["rho_m"] = orNull(kappa->rho);
        k["kappa_max"] = orNull(kappa->kappaMax);
        k["current"] = kappa->current;
        k["current_theorem1_bound"] = orNull(kappa->currentBound);
        k["current_settling_steps"] = orNull(kappa->currentSettling);
        k["current_rate_steps"] = orNull(kappa->currentRate);
        j["kappa"] = std::move(k);
    }
    return j.dump(1) + "\n";
}

}  // namespace formation
