#pragma once

// `sampleline sweep FILE`: runs every point and replicate of a sweep or study file (resumable),
// writing sweep.json, sweep.csv and report.html per sweep under --out.

#include "twin/cli/command.h"

namespace sampleline::twin {

/// Adds `sweep` to `app`.
Command AddSweepCommand(CLI::App& app);

}  // namespace sampleline::twin
