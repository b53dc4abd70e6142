#pragma once
// The straightforward Theorem 1 sum (21)-(22), kept as the reference for the
// tests and the baseline of the benchmarks (tests/support, not in the
// production library). Same contract as theorem1Sum().

#include "formation/analysis.h"

namespace formation {

Theorem1Result theorem1SumReference(const Scenario& scenario, const Theorem1Options& options = {});

/// The column-blocked version (tests/support/theorem1_columns.cpp) theorem1Sum() used
/// before it worked on rows: the baseline of the scale benchmarks.
Theorem1Result theorem1SumColumns(const Scenario& scenario, const Theorem1Options& options = {});

}  // namespace formation
