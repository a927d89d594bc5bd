#pragma once

// increments.csv: one row per vezin increment of every replicate and cycle, with its
// sample mass and extraction per size class (docs/outputs.md).

#include <filesystem>

#include "twin/run_results.h"

namespace sampleline::twin {

void WriteIncrementsCsv(const RunResults& results, const std::filesystem::path& path);

}  // namespace sampleline::twin
