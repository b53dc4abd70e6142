#pragma once
// The version of Formation Designer (the CMake project version) and the git
// commit it was built from (captured at build time; "unknown" outside a git
// checkout), for --version and the provenance of every output.

#include <string_view>

namespace formation {

/// "0.1.0" (project(FormationDesigner VERSION ...) in CMakeLists.txt).
std::string_view toolVersion();
/// The commit's 12-digit hash, with "-dirty" when the work tree had changes; or "unknown".
std::string_view gitCommit();

}  // namespace formation
