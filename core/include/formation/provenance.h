#pragma once
// Where a result came from: the tool's version and commit, the scenario (its
// name and the SHA-256 of its canonical JSON, toJson of scenario_io.h), the
// command line, the threads, the seed and the date. Every output of
// formation-cli carries it (docs/cli.md, "Provenance"): a "provenance" member
// last in each JSON, a comment line before a CSV header, attributes in HDF5.

#include "formation/scenario.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace formation {

struct Provenance {
    std::string tool = "formation-cli";
    std::string version;  ///< toolVersion()
    std::string commit;  ///< gitCommit()
    std::string scenarioName;
    std::string scenarioSha256;  ///< hex SHA-256 of toJson(scenario)
    std::vector<std::string> command;  ///< argv as given
    int threads = 0;  ///< the threads asked for (0: every core)
    std::optional<std::uint64_t> seed;  ///< the random seed, when the output has one
    std::string date;  ///< UTC, ISO 8601 (2026-01-31T12:00:00Z)
    /// For a merge: the provenance of the first shard (as read from it), one line of JSON.
    std::string firstShardJson;
};

/// The provenance of a run of `scenario` now, with this build's version and commit.
Provenance makeProvenance(const Scenario& scenario, std::vector<std::string> command, int threads,
                          std::optional<std::uint64_t> seed);

/// The same for a scenario known by its name and SHA-256 only (a merge of shards).
Provenance makeProvenance(std::string scenarioName, std::string scenarioSha256, std::vector<std::string> command,
                          int threads, std::optional<std::uint64_t> seed);

/// Lowercase hex SHA-256 of `bytes` (OpenSSL).
std::string sha256Hex(const std::string& bytes);

/// The provenance as one line of JSON (the CSV comment, the HDF5 attribute).
std::string provenanceToJson(const Provenance& provenance);

/// `json` (one JSON object as the writers of formation-cli print it, dump(1))
/// with the member "provenance" appended, printed the same way: every other
/// byte unchanged, so removing that member gives the output without it.
std::string withProvenance(const std::string& json, const Provenance& provenance);

/// The "provenance" member of a JSON output (one line of JSON), or nullopt
/// when it has none; InputError when it is not JSON.
std::optional<std::string> provenanceOf(const std::string& json);

/// The fields of a provenance line that must agree for shards to merge:
/// version, commit and scenario SHA-256 ("" for each that is missing).
struct ProvenanceKey {
    std::string version, commit, scenarioSha256, scenarioName;
};
ProvenanceKey provenanceKey(const std::string& provenanceJson);

}  // namespace formation
