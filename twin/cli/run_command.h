#pragma once

// `sampleline run FILE`: runs a scenario's replicates, writes results.json, increments.csv,
// report.html and the LCM logs under --out/<name>/, and prints the per-class summary and
// the overall verdict (exit 1 when it fails). With --baseline BASE it is `compare BASE FILE`
// (twin/cli/compare_command.h).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "twin/cli/command.h"
#include "twin/cli/command_support.h"
#include "twin/run_budget.h"
#include "twin/twin.h"

namespace sampleline::twin {

/// Every flag of `run`, with its default.
struct RunCommandOptions {
  std::string file;
  int replicates = 0;               // 0: the scenario's
  std::optional<std::string> seed;  // the scenario's seed, as an override
  std::string out_dir = "results";
  std::string pass_model;  // "": the scenario's
  double realtime = 0.0;   // 0: as fast as possible
  int cycles = 0;          // 0: the scenario's
  std::string lcm_url = DefaultLcmUrl();
  std::string channel_prefix = "SAMPLELINE_";
  double lcm_rate_hz = 1000.0;
  std::vector<std::string> sets;
  std::string vtk_dir;
  bool force = false;   // replace results of another configuration in the output folder
  bool resume = false;  // keep the folder's results when they are this configuration's
  RunCaps caps;
  std::string baseline;         // "": a plain run; else compared with this scenario file
  double resolve_points = 5.0;  // with a baseline: the difference to resolve (points)
};

/// What a caller adds to a run: told of every replicate's line events (observers must
/// outlive the run) and of every finished replicate.
struct RunAdditions {
  std::vector<plant::LineObserver*> observers;
  ReplicateCallback on_replicate;
};

/// A run written into its folder, or why nothing ran.
struct FolderRun {
  /// Absent: nothing ran (resumed, or no disk space). Its cycles are in the folder's files
  /// only (the spools are released): the digests, composites and statistics remain.
  std::optional<RunResults> results;
  int status = kExitOk;  // the exit status when nothing ran
};

/// Runs `sc` (loaded with `o`'s overrides) as `run` does into `dir`: the budget and folder
/// checks, the folder's lock and fingerprint (another configuration's results refused
/// unless --force), --resume, the free disk, the staging folder; writes results.json,
/// increments.csv, report.html and the logs and moves them into `dir`. Prints progress
/// only (and the line of a resume or of a full disk).
/// @throws std::invalid_argument, scenarios::ScenarioError on bad input.
FolderRun RunIntoFolder(const RunCommandOptions& o, const scenarios::Scenario& sc,
                        const std::filesystem::path& dir, const RunAdditions& additions = {});

/// `run FILE --baseline BASE`: given the run's options, returns the exit status.
using BaselineComparison = std::function<int(const RunCommandOptions&)>;

/// Adds `run` to `app`; `compare` runs it with --baseline (main passes compare's, so that
/// this file does not include compare_command.h, which includes this one).
Command AddRunCommand(CLI::App& app, BaselineComparison compare);

}  // namespace sampleline::twin
