#pragma once

// results.json: everything a run leaves behind in one document (docs/outputs.md), written
// a replicate's header and a cycle at a time so that a long run's memory stays flat, and
// read back for sweeps that resume.

#include <filesystem>

#include "twin/run_results.h"

namespace sampleline::twin {

void WriteResultsJson(const RunResults& results, const std::filesystem::path& path);

/// Reads back a results.json (for sweeps that resume): the header, the replicates'
/// composites and the rules; the statistics recomputed. @throws std::runtime_error.
RunResults ReadResultsJson(const std::filesystem::path& path);

}  // namespace sampleline::twin
