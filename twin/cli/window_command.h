#pragma once

// `sampleline window SCENARIO --key K [--range A:B] [--cycles N] [--max-failure-rate P]`: the
// range of a setting inside which every timing check and sampling rule holds (twin/window.h),
// written as window.json and report.html under --out/<scenario>_window_<key>/.

#include "twin/cli/command.h"

namespace sampleline::twin {

/// Adds `window` to `app`.
Command AddWindowCommand(CLI::App& app);

}  // namespace sampleline::twin
