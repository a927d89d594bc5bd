#pragma once

// A sweep's report.html (issue 27 item 4), a standalone page like a run's (Chart.js inlined,
// opens offline; the page is twin/sweep_page.html): the sweep's verdict first (the
// terminal's lines, twin/sweep_summary.h), a red FAIL badge on every failing point with the
// checks it failed; a one-parameter sweep plots each class's extraction and each timing
// check's failure rate (with its 95 % upper bound) against the parameter, a grid shows a
// heat map of the worst failure rate or a class's extraction over both parameters.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "twin/sweep_outcome.h"

namespace sampleline::twin {

/// "Vezin delay after the primary cut (s)" for "vezin.delay_s": the schema's meaning
/// (without its parenthesised notes) and unit, so an axis says what varied and in what unit.
std::string ParameterAxisTitle(const std::string& key);

/// The page titled `title` around `data` (its `kind`: "sweep", "grid" or "window").
std::string SweepPage(const std::string& title, const nlohmann::json& data);

void WriteSweepReport(const SweepOutcome& outcome, const std::filesystem::path& path);

}  // namespace sampleline::twin
