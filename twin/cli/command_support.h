#pragma once

// What several subcommands share: the exit status, the `--set` and cap flags, the output
// folder check and the scenario overrides of the run's own flags.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "twin/run_budget.h"

namespace CLI {
class App;
}  // namespace CLI

namespace sampleline::twin {

/// Exit status of every subcommand (main.cc's header says what each means).
inline constexpr int kExitOk = 0, kExitFailed = 1, kExitBadInput = 2, kExitInternal = 3;

/// The help of every `--set` flag.
inline constexpr const char* kSetHelp =
    "Set a scenario key over the file, validated like the file (repeatable): "
    "--set vezin.aperture_mm=45";

/// $LCM_DEFAULT_URL, else "" (no publishing).
std::string DefaultLcmUrl();

/// The output folder must be writable before a run starts (a user mistake, exit 2, not a
/// failure after minutes of simulation). @throws std::invalid_argument saying what to do.
void RequireWritableFolder(const std::filesystem::path& dir, const std::string& flag,
                           const std::string& value);

/// The `--set` flags, then the run's own flags that the cross-field checks depend on, as
/// overrides: validated exactly like the file.
std::vector<scenarios::Override> Overrides(const std::vector<std::string>& sets, int cycles,
                                           const std::string& pass_model,
                                           const std::optional<std::string>& seed = {});

/// The caps of docs/reliability.md, on every command that runs or validates a scenario.
void AddCapOptions(CLI::App* command, RunCaps* caps);

}  // namespace sampleline::twin
