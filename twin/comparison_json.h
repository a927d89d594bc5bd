#pragma once

// compare.json: the comparison of a what-if with its baseline as data (docs/outputs.md,
// "compare.json"): the per-class paired statistics, both runs' figures side by side, what
// the what-if newly fails, and the common random numbers' check upstream of the change.
// The report page (comparison_report.h) carries the same object.

#include <nlohmann/json.hpp>

#include "twin/comparison.h"

namespace sampleline::twin {

/// Replicate numbers count from 1 (the differences are listed in replicate order).
nlohmann::json ComparisonJson(const Comparison& c);

}  // namespace sampleline::twin
