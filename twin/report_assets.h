#pragma once

// report.html's embedded files: the page (twin/report_page.html) and Chart.js, built into
// the program (messaging/dashboard/embed_assets.cmake) so that a report opens offline.

#include <span>
#include <string_view>

#include "messaging/dashboard/assets.h"

namespace sampleline::twin {

/// Every embedded file (generated at build time).
std::span<const messaging::dashboard::Asset> ReportAssets();

/// The embedded file `name` ("report_page.html", "chart.umd.js").
/// @throws std::logic_error when the build embedded no such file.
std::string_view ReportAsset(std::string_view name);

}  // namespace sampleline::twin
