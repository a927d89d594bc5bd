#pragma once

// report.html: a standalone page (Chart.js inlined, opens offline) an engineer can hand on.
// A run's page: the verdict banner first (rules, timing, alarms, and why it failed), the
// increments and sample mass of every cycle, the alarms with their times, the extraction
// table and the composite against the 100 % target with 95 % intervals, the size make-up
// of feed, primary increments and sample, one chosen replicate and cycle in detail
// (increments, cut timeline, timing checks), the sampling rules, and the scenario as it
// ran (every parameter, its value, whether it is the default; seed, version, pass model).
// A sweep's page: the extraction of each class against the swept parameter on a numeric
// axis titled with the parameter's meaning and unit. The page itself is
// twin/report_page.html.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "twin/run_results.h"

namespace sampleline::twin {

void WriteReport(const RunResults& results, const std::filesystem::path& path);

/// A run's data as the page reads it, without its cycles (`replicates[].cycles` null):
/// identity, statistics, rules, verdict, parameters, per replicate its composite, timing
/// checks and alarms (a comparison's page shows two runs with it, comparison_report.h).
nlohmann::json ReportRunJson(const RunResults& results);

/// The report page titled `title` around `data` (its `kind` chooses what the page shows).
std::string ReportPage(const std::string& title, const nlohmann::json& data);

/// The page template `asset` (report_assets.h: "report_page.html", "sweep_page.html")
/// titled `title` (HTML-escaped) around `data`, with Chart.js filled in after the data.
std::string PageFromTemplate(const std::string& asset, const std::string& title,
                             const nlohmann::json& data);

}  // namespace sampleline::twin
