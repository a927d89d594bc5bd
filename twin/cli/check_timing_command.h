#pragma once

// `sampleline check-timing [FILE] [--log LOG]`: the timing and sampling-rule verdicts of a
// scenario on the geometric pass model, or of a recorded LCM log (exit 1 when one fails).

#include "twin/cli/command.h"

namespace sampleline::twin {

/// Adds `check-timing` to `app`.
Command AddCheckTimingCommand(CLI::App& app);

}  // namespace sampleline::twin
