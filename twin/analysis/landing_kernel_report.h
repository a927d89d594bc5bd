#pragma once

// The landing kernel's section of `calibrate segregation`'s report (docs/segregation.md,
// "The transfer's landing spread"): per class, the laws with their intervals, per file.

#include <string>
#include <utility>
#include <vector>

#include "plant_models/config.h"
#include "plant_models/fits/landing_kernel_fit.h"

namespace sampleline::twin {

/// Markdown: with no kernels measured, the configuration's landing_* values; otherwise the
/// first entry's per-class table and laws, then one row per entry (its name first).
std::string LandingKernelReport(
    const std::vector<std::pair<std::string, plant::LandingKernelFit>>& kernels,
    const plant::SegregationConfig& config);

}  // namespace sampleline::twin
