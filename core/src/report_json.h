#pragma once
// The JSON object of one Report (the keys of `formation-cli analyze`,
// docs/cli.md), shared by reportToJson and the sweeps' points.

#include "formation/analysis.h"

#include <nlohmann/json.hpp>

namespace formation {

nlohmann::ordered_json reportObject(const Report& report);

}  // namespace formation
