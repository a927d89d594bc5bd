#pragma once

// A subcommand as main sees it: each twin/cli/<name>_command.h registers one on the
// program's CLI::App and returns it; main runs the one that was parsed. The header needs no
// CLI11 (it stays private to twin/cli's sources and main).

#include <functional>

namespace CLI {
class App;
}  // namespace CLI

namespace sampleline::twin {

struct Command {
  CLI::App* app = nullptr;  // the subcommand; parsed() tells main it was given
  /// Runs it and returns the exit status (command_support.h); bad input throws
  /// std::invalid_argument or scenarios::ScenarioError, which main turns into exit 2.
  std::function<int()> run;
};

}  // namespace sampleline::twin
