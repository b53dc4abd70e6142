#pragma once
// Scenario format v1 (docs/scenario-format.md): JSON read/write.

#include "formation/scenario.h"

#include <string>
#include <vector>

namespace formation {

inline constexpr const char* kFormatTag = "formation-designer-scenario";
/// The newest format version this program reads and writes. Version 2 adds
/// controller.rotation_divisions; files whose m is the paper's 4 are still
/// written as version 1, so programs that know only version 1 read them.
inline constexpr int kFormatVersion = 2;

struct LoadedScenario {
    Scenario scenario;
    std::vector<std::string> warnings;  ///< e.g. "foo: unknown key (ignored)"
};

/// Parses scenario JSON text. Throws InputError naming the JSON path and what
/// is wrong (no file name; see loadScenarioFile). The result is validated.
LoadedScenario parseScenario(const std::string& jsonText);

/// Reads and parses a file. Errors are InputError whose path starts with the
/// file name ("file.json: robots[3].theta: ...").
LoadedScenario loadScenarioFile(const std::string& fileName);

/// Serialises to scenario format v1 (pretty-printed, exactly the v1 keys).
std::string toJson(const Scenario& scenario);

}  // namespace formation
