#pragma once

// What compare-pass writes: a machine-readable record, a Markdown table (for people and for
// docs/dem.md) and an SVG plot of the per-class extraction of both engines with their 95 %
// intervals (twin/cli/compare_pass_command.h).

#include <filesystem>
#include <string>

#include "twin/cli/compare_pass_result.h"

namespace sampleline::twin {

void WriteComparePassJson(const ComparePassResult& result, const std::filesystem::path& file);
std::string ComparePassMarkdown(const ComparePassResult& result);
void WriteComparePassSvg(const ComparePassResult& result, const std::filesystem::path& file);

}  // namespace sampleline::twin
