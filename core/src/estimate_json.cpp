// The JSON of `formation-cli estimate` (keys in docs/cli.md) and the reader
// of shard files for --merge.

#include "formation/estimate.h"

#include "formation/error.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace formation {

using nlohmann::ordered_json;

namespace {

constexpr const char* kShardFormat = "formation-estimate-shard";

ordered_json numberOrNull(const std::optional<double>& v) {
    if (!v || !std::isfinite(*v)) return nullptr;
    return *v;
}

ordered_json phaseJson(const EstimatePhase& p) {
    ordered_json j;
    j["samples"] = p.samples;
    j["valid"] = p.valid;
    j["saturated"] = p.saturated;
    j["failed"] = p.failed;
    j["violations"] = p.violations;
    j["max"] = numberOrNull(p.max);
    return j;
}

/// Reads shard files: every error names the JSON path.
const ordered_json& member(const ordered_json& obj, const std::string& path, const char* key) {
    if (!obj.is_object()) throw InputError(path, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) throw InputError(path.empty() ? key : path + "." + key, "missing");
    return *it;
}

std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }

long long count(const ordered_json& obj, const std::string& path, const char* key) {
    const ordered_json& v = member(obj, path, key);
    if (!v.is_number_integer() || v.get<long long>() < 0) throw InputError(join(path, key), "expected an integer >= 0");
    return v.get<long long>();
}

double number(const ordered_json& v, const std::string& path) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(path, "expected a finite number");
    return v.get<double>();
}

std::optional<double> numberOrNullOf(const ordered_json& obj, const std::string& path, const char* key) {
    const ordered_json& v = member(obj, path, key);
    if (v.is_null()) return std::nullopt;
    return number(v, join(path, key));
}

EstimatePhase readPhase(const ordered_json& obj, const std::string& path) {
    EstimatePhase p;
    p.samples = count(obj, path, "samples");
    p.valid = count(obj, path, "valid");
    p.saturated = count(obj, path, "saturated");
    p.failed = count(obj, path, "failed");
    p.violations = count(obj, path, "violations");
    p.max = numberOrNullOf(obj, path, "max");
    if (p.valid + p.saturated + p.failed != p.samples || p.violations > p.valid)
        throw InputError(path, "counts do not add up");
    return p;
}

}  // namespace

std::string estimateToJson(const EstimateResult& r) {
    ordered_json j;
    j["samples"] = r.samples();
    j["valid"] = r.valid();
    j["saturated"] = r.random.saturated + r.local.saturated;
    j["failed"] = r.random.failed + r.local.failed;
    j["e_estimate"] = numberOrNull(r.estimate);
    if (r.estimate) {
        ordered_json start = ordered_json::array();
        for (const RobotPose& p : r.start) start.push_back({{"x", p.x}, {"y", p.y}, {"theta", p.theta}});
        j["start"] = start;
    } else {
        j["start"] = nullptr;
    }
    j["theorem1_bound"] = numberOrNull(r.theorem1Bound);
    j["ratio"] = (r.theorem1Bound && r.estimate && *r.estimate > 0.0) ? numberOrNull(*r.theorem1Bound / *r.estimate)
                                                                      : ordered_json(nullptr);
    j["violation"] = r.violations() > 0;
    j["violations"] = r.violations();
    j["bound"] = numberOrNull(r.bound);
    j["bound_source"] = r.boundFromOption ? "--bound" : "theorem1";
    const EstimateHistogram h = estimateHistogram(r);
    j["histogram"] = {{"edges", h.edges}, {"counts", h.counts}, {"local_search_counts", h.localCounts}};
    j["seed"] = r.seed;
    j["spread"] = r.spread;
    j["budget"] = r.budget;
    if (r.estimate) {
        if (r.origin.local)
            j["worst_from"] = {{"phase", "local_search"}, {"chain", r.origin.chain + 1}, {"step", r.origin.index + 1}};
        else
            j["worst_from"] = {{"phase", "random"}, {"sample", r.origin.index + 1}};
    } else {
        j["worst_from"] = nullptr;
    }
    j["file_index"] = r.fileIndex;
    j["file_saturated"] = r.fileSaturated;
    j["quantization_error_bound"] = r.quantizationErrorBound;
    j["random_phase"] = phaseJson(r.random);
    ordered_json local = phaseJson(r.local);
    local["chains"] = r.chains;
    local["improvements"] = r.improvements;
    j["local_search"] = local;
    if (!r.complete) {
        ordered_json s;
        s["format"] = kShardFormat;
        s["version"] = 1;
        s["index"] = r.shardIndex + 1;
        s["count"] = r.shardCount;
        ordered_json top = ordered_json::array();
        for (const EstimateSample& e : r.top) top.push_back({e.index, e.score});
        s["top"] = top;
        s["fine_width"] = r.fineWidth;
        ordered_json fine = ordered_json::array();
        for (const auto& [bin, c] : r.fine) fine.push_back({bin, c});
        s["fine"] = fine;
        s["scenario"] = ordered_json::parse(r.scenarioJson);
        j["shard"] = s;
    }
    return j.dump(1) + "\n";
}

EstimateResult estimateFromJson(const std::string& text) {
    ordered_json j;
    try {
        j = ordered_json::parse(text);
    } catch (const ordered_json::exception& e) {
        throw InputError("", std::string("malformed JSON: ") + e.what());
    }
    if (!j.is_object()) throw InputError("", "expected an object (an estimate shard)");
    if (!j.contains("shard") && j.contains("e_estimate"))
        throw InputError("", "is a finished estimate, not a shard (--shard I/K)");
    if (!j.contains("shard"))
        throw InputError("",
                         std::string("not a shard of formation-cli estimate --shard (format ") + kShardFormat + ")");
    const ordered_json& s = member(j, "", "shard");
    if (!s.is_object() || !s.contains("format") || s["format"] != kShardFormat || !s.contains("version") ||
        s["version"] != 1)
        throw InputError("shard", "not a shard of formation-cli estimate --shard (format " + std::string(kShardFormat) +
                                      " version 1)");
    EstimateResult r;
    r.complete = false;
    r.shardIndex = static_cast<int>(count(s, "shard", "index")) - 1;
    r.shardCount = static_cast<int>(count(s, "shard", "count"));
    if (r.shardCount < 1 || r.shardIndex < 0 || r.shardIndex >= r.shardCount)
        throw InputError("shard.index", "must be in 1..shard.count");
    const ordered_json& seed = member(j, "", "seed");
    if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0))
        throw InputError("seed", "expected an integer >= 0");
    r.seed = seed.get<std::uint64_t>();
    r.spread = number(member(j, "", "spread"), "spread");
    r.budget = count(j, "", "budget");
    r.boundFromOption = member(j, "", "bound_source") == "--bound";
    if (r.boundFromOption) r.bound = numberOrNullOf(j, "", "bound");
    r.random = readPhase(member(j, "", "random_phase"), "random_phase");
    const ordered_json& top = member(s, "shard", "top");
    if (!top.is_array() || top.size() > static_cast<std::size_t>(kEstimateChains))
        throw InputError("shard.top", "expected an array of at most " + std::to_string(kEstimateChains) + " samples");
    for (std::size_t i = 0; i < top.size(); ++i) {
        const std::string path = "shard.top[" + std::to_string(i) + "]";
        if (!top[i].is_array() || top[i].size() != 2 || !top[i][0].is_number_integer() ||
            top[i][0].get<long long>() < 0)
            throw InputError(path, "expected [sample index, score]");
        r.top.push_back({top[i][0].get<long long>(), number(top[i][1], path + "[1]")});
    }
    r.fineWidth = number(member(s, "shard", "fine_width"), "shard.fine_width");
    const ordered_json& fine = member(s, "shard", "fine");
    if (!fine.is_array()) throw InputError("shard.fine", "expected an array of [bin, count]");
    long long total = 0;
    for (std::size_t i = 0; i < fine.size(); ++i) {
        const ordered_json& e = fine[i];
        if (!e.is_array() || e.size() != 2 || !e[0].is_number_integer() || !e[1].is_number_integer() ||
            e[0].get<long long>() < 0 || e[1].get<long long>() < 1)
            throw InputError("shard.fine[" + std::to_string(i) + "]", "expected [bin, count]");
        r.fine[e[0].get<long long>()] += e[1].get<long long>();
        total += e[1].get<long long>();
    }
    if (total != r.random.valid) throw InputError("shard.fine", "counts do not add up to random_phase.valid");
    const ordered_json& sc = member(s, "shard", "scenario");
    if (!sc.is_object()) throw InputError("shard.scenario", "expected an object");
    r.scenarioJson = sc.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
    return r;
}

}  // namespace formation
