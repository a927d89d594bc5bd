#pragma once

// `sampleline dashboard`: serves the live page (127.0.0.1 by default) until interrupted.

#include "twin/cli/command.h"

namespace sampleline::twin {

/// Adds `dashboard` to `app`.
Command AddDashboardCommand(CLI::App& app);

}  // namespace sampleline::twin
