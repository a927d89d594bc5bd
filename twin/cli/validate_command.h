#pragma once

// `sampleline validate FILE`: checks a scenario or sweep file against the schema and the
// run caps, without running it.

#include "twin/cli/command.h"

namespace sampleline::twin {

/// Adds `validate` to `app`.
Command AddValidateCommand(CLI::App& app);

}  // namespace sampleline::twin
