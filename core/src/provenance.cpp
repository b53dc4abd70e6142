// Provenance of the outputs (formation/provenance.h, docs/cli.md "Provenance").

#include "formation/provenance.h"

#include "formation/error.h"
#include "formation/scenario_io.h"
#include "formation/version.h"

#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include <ctime>
#include <stdexcept>

namespace formation {

namespace {

using Json = nlohmann::ordered_json;

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

Json provenanceObject(const Provenance& p) {
    Json j;
    j["tool"] = p.tool;
    j["version"] = p.version;
    j["commit"] = p.commit;
    j["scenario"] = {{"name", p.scenarioName}, {"sha256", p.scenarioSha256}};
    j["command"] = p.command;
    j["threads"] = p.threads;
    j["seed"] = p.seed ? Json(*p.seed) : Json(nullptr);
    j["date"] = p.date;
    if (!p.firstShardJson.empty()) j["first_shard"] = Json::parse(p.firstShardJson);
    return j;
}

std::string dumpLine(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

}  // namespace

Provenance makeProvenance(const Scenario& scenario, std::vector<std::string> command, int threads,
                          std::optional<std::uint64_t> seed) {
    return makeProvenance(scenario.name, sha256Hex(toJson(scenario)), std::move(command), threads, seed);
}

Provenance makeProvenance(std::string scenarioName, std::string scenarioSha256, std::vector<std::string> command,
                          int threads, std::optional<std::uint64_t> seed) {
    Provenance p;
    p.version = std::string(toolVersion());
    p.commit = std::string(gitCommit());
    p.scenarioName = std::move(scenarioName);
    p.scenarioSha256 = std::move(scenarioSha256);
    p.command = std::move(command);
    p.threads = threads;
    p.seed = seed;
    p.date = utcNow();
    return p;
}

std::string sha256Hex(const std::string& bytes) {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int size = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("SHA-256 failed (OpenSSL)");
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < size; ++i) {
        out += hex[digest[i] >> 4];
        out += hex[digest[i] & 15];
    }
    return out;
}

std::string provenanceToJson(const Provenance& p) { return dumpLine(provenanceObject(p)); }

std::string withProvenance(const std::string& json, const Provenance& p) {
    Json j = Json::parse(json);
    j["provenance"] = provenanceObject(p);
    return j.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::optional<std::string> provenanceOf(const std::string& json) {
    Json j;
    try {
        j = Json::parse(json);
    } catch (const Json::exception& e) {
        throw InputError("", std::string("malformed JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("provenance")) return std::nullopt;
    return dumpLine(j["provenance"]);
}

ProvenanceKey provenanceKey(const std::string& line) {
    const Json j = Json::parse(line);
    ProvenanceKey k;
    if (!j.is_object()) return k;
    auto text = [](const Json& o, const char* key) {
        return o.is_object() && o.contains(key) && o[key].is_string() ? o[key].get<std::string>() : std::string();
    };
    k.version = text(j, "version");
    k.commit = text(j, "commit");
    if (j.contains("scenario")) {
        k.scenarioSha256 = text(j["scenario"], "sha256");
        k.scenarioName = text(j["scenario"], "name");
    }
    return k;
}

}  // namespace formation
