#pragma once

// A complete sweep's tables (twin/sweep_tables.cc).

#include <filesystem>

#include "twin/sweep_outcome.h"

namespace sampleline::twin {

/// sweep.json and sweep.csv: one row per point with its values, its verdict, the per-class
/// statistics, the rule verdicts and each timing check's failures and failure rate (no wall
/// times: they differ between runs; those go to timing.json).
void WriteSweepTables(const SweepOutcome& outcome, const std::filesystem::path& dir);

}  // namespace sampleline::twin
