#pragma once

// `sampleline describe`: every scenario parameter with its unit, default, range and meaning.

#include "twin/cli/command.h"

namespace sampleline::twin {

/// Adds `describe` to `app`.
Command AddDescribeCommand(CLI::App& app);

}  // namespace sampleline::twin
