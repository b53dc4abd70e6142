#include "cli_common.h"

#include "formation/atomic_file.h"
#include "formation/error.h"
#include "formation/printable.h"
#include "formation/scenario.h"
#include "formation/version.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

namespace cli {

std::string oneLine(const std::string& s) { return formation::printableLine(s); }

formation::LoadedScenario loadWithWarnings(const std::string& file) {
    formation::LoadedScenario loaded = formation::loadScenarioFile(file);
    for (const std::string& w : loaded.warnings) std::cerr << "warning: " << oneLine(w) << "\n";
    return loaded;
}

int guarded(const std::string& where, const std::function<int()>& body, bool named) {
    std::string what;
    try {
        return body();
    } catch (const formation::InputError& e) {
        what = e.what();
        named = named || what.rfind(where, 0) == 0 || what.rfind("--", 0) == 0;
    } catch (const formation::NumericalError& e) {
        what = e.what();
    }
    std::cerr << "error: " << oneLine(named ? what : where + ": " + what) << "\n";
    return 2;
}

std::string readFile(const std::string& name) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(name, ec)) throw formation::InputError(name, "not a readable regular file");
    if (std::filesystem::file_size(name, ec) > static_cast<std::uintmax_t>(formation::Limits::kMaxFileBytes))
        throw formation::InputError(name, "larger than the file size limit");
    std::ifstream in(name, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (!in && !in.eof()) throw formation::InputError(name, "cannot be read");
    return s.str();
}

bool writeAtomically(const std::string& name, const std::string& text) {
    return formation::writeFileAtomically(name, text).empty();
}

namespace {

int threadsOf(int threads) { return threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()); }

}  // namespace

formation::Provenance provenance(const Args& in, const formation::Scenario& scenario, int threads,
                                 std::optional<std::uint64_t> seed) {
    return formation::makeProvenance(scenario, in.command, threadsOf(threads), seed);
}

formation::Provenance mergedProvenance(const Args& in, const std::vector<std::pair<std::string, std::string>>& named,
                                       int threads, std::optional<std::uint64_t> seed) {
    using formation::InputError;
    const std::string version(formation::toolVersion()), commit(formation::gitCommit());
    std::string first;
    formation::ProvenanceKey firstKey;
    for (const auto& [name, text] : named) {
        const std::optional<std::string> line = formation::provenanceOf(text);
        if (!line)
            throw InputError(name, "has no provenance (not written by this formation-cli); run that shard again");
        const formation::ProvenanceKey k = formation::provenanceKey(*line);
        if (k.version != version || k.commit != commit)
            throw InputError(name, "was written by formation-cli " + k.version + " (commit " + k.commit + "), not by " +
                                       version + " (commit " + commit + ") as this merge; run that shard again");
        if (first.empty()) {
            first = *line;
            firstKey = k;
        } else if (k.scenarioSha256 != firstKey.scenarioSha256) {
            throw InputError(name, "is a shard of another scenario (sha256 " + k.scenarioSha256.substr(0, 12) +
                                       "...) than " + named.front().first + " (sha256 " +
                                       firstKey.scenarioSha256.substr(0, 12) + "...)");
        }
    }
    formation::Provenance p =
        formation::makeProvenance(firstKey.scenarioName, firstKey.scenarioSha256, in.command, threadsOf(threads), seed);
    p.firstShardJson = first;
    return p;
}

}  // namespace cli
