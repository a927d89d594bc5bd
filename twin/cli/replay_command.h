#pragma once

// `sampleline replay LOG`: republishes a recorded LCM log (refuses what is not a recording;
// exit 1 when the recording is incomplete).

#include "twin/cli/command.h"

namespace sampleline::twin {

/// Adds `replay` to `app`.
Command AddReplayCommand(CLI::App& app);

}  // namespace sampleline::twin
