// sampleline: the command-line program. Each subcommand is registered by its own file
// (twin/cli/<name>_command.h); main parses, runs the one given and maps what it throws to
// the exit status.
//
// Exit status (all subcommands): 0 success; 1 the run or the checks failed (check-timing:
// at least one verdict is "fail"); 2 bad input (scenario, sweep or log file, or flags);
// 3 an internal error. A full disk is 1 with "no space left on device".

#include <CLI/CLI.hpp>
#include <cerrno>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "scenarios/scenario.h"
#include "twin/cli/calibrate_command.h"
#include "twin/cli/check_timing_command.h"
#include "twin/cli/command.h"
#include "twin/cli/command_support.h"
#include "twin/cli/compare_command.h"
#include "twin/cli/compare_pass_command.h"
#include "twin/cli/dashboard_command.h"
#include "twin/cli/describe_command.h"
#include "twin/cli/replay_command.h"
#include "twin/cli/run_command.h"
#include "twin/cli/sweep_command.h"
#include "twin/cli/validate_command.h"
#include "twin/cli/window_command.h"
#include "twin/version.h"

namespace {

using namespace sampleline;  // NOLINT(google-build-using-namespace): a program's main file

// The parsed subcommand's exit status; what it throws becomes exit 2 (bad input) or 3.
int RunParsed(const std::vector<twin::Command>& commands) {
  try {
    for (const twin::Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const scenarios::ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return twin::kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return twin::kExitBadInput;
  } catch (const std::system_error& e) {
    // A full disk is the run failing, said plainly (what it was writing, errno's words);
    // the outputs of the run are not left half-written (docs/outputs.md).
    if (e.code() == std::errc::no_space_on_device || e.code().value() == EDQUOT) {
      std::cerr << "error: no space left on device: " << e.what()
                << "; free some space or choose another folder with --out DIR\n";
      return twin::kExitFailed;
    }
    std::cerr << "error: " << e.what() << "\n";
    return twin::kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return twin::kExitInternal;
  }
  return twin::kExitInternal;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sampleline: digital twin of a mining plant's feed sampling line"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("sampleline ") + twin::ProgramVersion());
  app.footer("Exit status: 0 success, 1 run or checks failed, 2 bad input, 3 internal error.");
  // In the order `--help` lists them.
  const std::vector<twin::Command> commands = {twin::AddRunCommand(app, twin::CompareWithBaseline),
                                               twin::AddCompareCommand(app),
                                               twin::AddSweepCommand(app),
                                               twin::AddWindowCommand(app),
                                               twin::AddCheckTimingCommand(app),
                                               twin::AddValidateCommand(app),
                                               twin::AddDescribeCommand(app),
                                               twin::AddReplayCommand(app),
                                               twin::AddComparePassCommand(app),
                                               twin::AddDashboardCommand(app),
                                               twin::AddCalibrateCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? twin::kExitOk : twin::kExitBadInput;
  }
  return RunParsed(commands);
}
