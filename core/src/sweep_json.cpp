// The sweep's outputs: the JSON of `formation-cli sweep`, its CSV, and the
// merge of shards (docs/cli.md, `sweep`).

#include "formation/error.h"
#include "formation/sweep.h"
#include "report_json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

namespace formation {

namespace {

using Json = nlohmann::ordered_json;

Json valuesObject(const std::vector<std::string>& keys, const std::vector<double>& values) {
    Json v = Json::object();
    for (std::size_t a = 0; a < keys.size(); ++a) {
        if (keys[a] == "rotation_divisions")
            v[keys[a]] = static_cast<long long>(values[a]);
        else
            v[keys[a]] = values[a];
    }
    return v;
}

/// `best` from the points' JSON: the rule of bestPoint() on the printed figures.
Json bestOf(const Json& points, const Json& maxSettling) {
    std::optional<std::size_t> best;
    double bestBound = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const Json& p = points[k];
        if (p.contains("error") || !p.value("c1", false) || !p.value("c2", false)) continue;
        if (!p.value("theorem1_guaranteed", false)) continue;  // the bound must be a guarantee there
        if (!p.contains("theorem1_bound") || !p["theorem1_bound"].is_number()) continue;
        if (maxSettling.is_number() &&
            !(p["settling_steps"].is_number() && p["settling_steps"].get<long long>() <= maxSettling.get<long long>()))
            continue;
        const double b = p["theorem1_bound"].get<double>();
        if (!best || b < bestBound) best = k, bestBound = b;
    }
    if (!best) return nullptr;
    Json out;
    out["among"] = "theorem1_guaranteed";
    out["by"] = "theorem1_bound";
    out["values"] = points[*best]["values"];
    out["theorem1_bound"] = bestBound;
    return out;
}

Json wholeJson(const Json& params, Json points, const Json& maxSettling, bool run) {
    Json j;
    j["params"] = params;
    j["run"] = run;
    if (maxSettling.is_number()) j["max_settling"] = maxSettling;
    const Json best = bestOf(points, maxSettling);
    j["points"] = std::move(points);
    j["best"] = best;
    if (best.is_null())
        j["best_note"] = "no point meets the criteria with Theorem 1 guaranteed (c1, c2, sat never acting"
                         " in the run, avoidance off" +
                         std::string(maxSettling.is_number() ? ", settling_steps <= max_settling" : "") + ")";
    return j;
}

std::string number(double v) {
    if (!std::isfinite(v)) return "";
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}
std::string number(std::optional<double> v) { return v ? number(*v) : ""; }

}  // namespace

std::string sweepToJson(const SweepResult& res) {
    std::vector<std::string> keys;
    for (const SweepParameter* p : res.parameters) keys.emplace_back(p->key);
    Json points = Json::array();
    const bool sharded = res.shardCount > 1;
    for (const SweepPoint& p : res.points) {
        Json point;
        if (sharded) point["point"] = p.index + 1;  // 1-based, for --merge
        point["values"] = valuesObject(keys, p.values);
        if (!p.error.empty()) {
            point["error"] = p.error;
        } else {
            const Json report = reportObject(p.report);
            for (const auto& [k, v] : report.items()) point[k] = v;
        }
        points.push_back(std::move(point));
    }
    const Json maxSettling = res.maxSettling ? Json(*res.maxSettling) : Json(nullptr);
    Json j = wholeJson(Json(keys), std::move(points), maxSettling, res.run);
    if (sharded) {
        long long total = 1;
        for (const auto& a : res.axes) total *= static_cast<long long>(a.size());
        j["shard"] = {{"index", res.shardIndex + 1}, {"count", res.shardCount}, {"total", total}};
        j["best"] = nullptr;  // only the merge knows
    }
    return j.dump(1) + "\n";
}

std::string sweepToCsv(const SweepResult& res) {
    std::string out = "point";
    for (const SweepParameter* p : res.parameters) out += std::string(",") + p->key;
    out +=
        ",error,c1,c2,kappa_max,rho_m,settling_steps,rate_steps,transient_peak,lemma1_bound,quantization_error_bound,theorem1_bound,"
        "theorem1_guaranteed,performance_index,final_formation_error,min_distance,saturated\n";
    for (const SweepPoint& p : res.points) {
        out += std::to_string(p.index + 1);
        for (double v : p.values) out += "," + number(v);
        const Report& r = p.report;
        if (!p.error.empty()) {
            std::string e = p.error;  // one CSV field: quoted, quotes doubled
            std::string q = "\"";
            for (char c : e) q += c == '"' ? std::string("\"\"") : std::string(1, c);
            out += "," + q + "\"" + std::string(16, ',') + "\n";
            continue;
        }
        const bool run = r.simulated;
        out += ",," + std::string(r.c1.holds ? "true" : "false") + "," + (r.c2.holds ? "true" : "false") + "," +
               number(r.c2.kappaMax) + "," + number(r.rhoM) + "," +
               (r.settlingSteps ? std::to_string(*r.settlingSteps) : "") + "," +
               (r.rateSteps ? std::to_string(*r.rateSteps) : "") + "," + number(r.transientPeak) + "," +
               number(r.lemma1Bound) + "," + number(r.quantizationErrorBound) + "," + number(r.theorem1Bound) + "," +
               (r.theorem1Guaranteed ? "true" : "false") + "," + (run ? number(r.run.performanceIndex) : "") + "," +
               (run ? number(r.run.finalFormationError) : "") + "," + (run ? number(r.run.minDistance) : "") + "," +
               (run ? (r.run.saturated ? "true" : "false") : "") + "\n";
    }
    return out;
}

std::string mergeSweepShards(const std::vector<std::pair<std::string, std::string>>& shards) {
    if (shards.empty()) throw InputError("--merge", "needs the shard files");
    Json params, maxSettling;
    bool run = true;
    long long count = 0, total = 0;
    std::set<long long> seen;
    std::vector<Json> points;
    for (const auto& [name, text] : shards) {
        Json j;
        try {
            j = Json::parse(text);
        } catch (const nlohmann::json::exception&) {
            throw InputError(name, "not a sweep shard (not JSON)");
        }
        if (!j.is_object() || !j.contains("shard") || !j["shard"].is_object() || !j.contains("points") ||
            !j["points"].is_array() || !j.contains("params"))
            throw InputError(name, "not a sweep shard (run sweep with --shard I/K)");
        const Json& s = j["shard"];
        const long long idx = s.value("index", -1LL), cnt = s.value("count", 0LL), tot = s.value("total", 0LL);
        const Json ms = j.contains("max_settling") ? j["max_settling"] : Json(nullptr);
        if (seen.empty()) {
            params = j["params"], count = cnt, total = tot, maxSettling = ms, run = j.value("run", true);
        } else if (j["params"] != params || cnt != count || tot != total || ms != maxSettling ||
                   j.value("run", true) != run) {
            throw InputError(name, "belongs to another sweep (params, --max-settling, --no-run or shard count differ)");
        }
        if (idx < 1 || idx > cnt || !seen.insert(idx).second)
            throw InputError(name, "shard " + std::to_string(idx) + "/" + std::to_string(cnt) +
                                       " given twice or out of range");
        for (const Json& p : j["points"]) points.push_back(p);
    }
    if (static_cast<long long>(seen.size()) != count)
        throw InputError("--merge", std::to_string(count - static_cast<long long>(seen.size())) + " of " +
                                        std::to_string(count) + " shards missing");
    std::sort(points.begin(), points.end(),
              [](const Json& a, const Json& b) { return a.value("point", 0LL) < b.value("point", 0LL); });
    if (static_cast<long long>(points.size()) != total)
        throw InputError("--merge",
                         "the shards hold " + std::to_string(points.size()) + " points, not " + std::to_string(total));
    Json all = Json::array();
    for (Json& p : points) {
        p.erase("point");
        all.push_back(std::move(p));
    }
    return wholeJson(params, std::move(all), maxSettling, run).dump(1) + "\n";
}

std::string sweepCsvFromJson(const std::string& json) {
    // The columns of sweepToCsv() from the printed figures: the JSON holds each double in its shortest
    // round-trip form, so number() prints the same text as from the SweepResult.
    const Json j = Json::parse(json);
    auto field = [](const Json& p, const char* key) -> std::string {
        if (!p.contains(key) || p[key].is_null()) return "";
        const Json& v = p[key];
        if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
        if (v.is_number_integer()) return std::to_string(v.get<long long>());
        return number(v.get<double>());
    };
    std::string out = "point";
    for (const Json& key : j["params"]) out += "," + key.get<std::string>();
    out +=
        ",error,c1,c2,kappa_max,rho_m,settling_steps,rate_steps,transient_peak,lemma1_bound,quantization_error_bound,theorem1_bound,"
        "theorem1_guaranteed,performance_index,final_formation_error,min_distance,saturated\n";
    long long index = 0;
    for (const Json& p : j["points"]) {
        out += std::to_string(++index);
        for (const Json& key : j["params"]) out += "," + number(p["values"][key.get<std::string>()].get<double>());
        if (p.contains("error")) {
            std::string q = "\"";
            for (char c : p["error"].get<std::string>()) q += c == '"' ? std::string("\"\"") : std::string(1, c);
            out += "," + q + "\"" + std::string(16, ',') + "\n";
            continue;
        }
        out += ",";
        for (const char* key : {"c1", "c2", "kappa_max", "rho_m", "settling_steps", "rate_steps", "transient_peak",
                                "lemma1_bound", "quantization_error_bound", "theorem1_bound", "theorem1_guaranteed",
                                "performance_index", "final_formation_error", "min_distance", "saturated"})
            out += "," + field(p, key);
        out += "\n";
    }
    return out;
}

}  // namespace formation
