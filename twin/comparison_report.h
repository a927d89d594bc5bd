#pragma once

// compare.html: a what-if beside its baseline on the report page (twin/report_page.html,
// kind "compare"): first what the what-if fails that the baseline passes, then the
// per-class table of paired differences with their 95 % intervals, significance and
// replicates needed, a plot of the differences per class (mean and interval, and each
// replicate's), both runs' extraction side by side against the 100 % target, the
// per-cycle figures, timing checks, sampling rules and verdicts of both.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "twin/run_results.h"

namespace sampleline::twin {

/// `comparison`: compare.json's object (comparison_json.h).
void WriteComparisonReport(const nlohmann::json& comparison, const RunResults& base,
                           const RunResults& whatif, const std::filesystem::path& path);

}  // namespace sampleline::twin
