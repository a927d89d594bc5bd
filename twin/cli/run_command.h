#pragma once

// `sampleline run FILE`: runs a scenario's replicates, writes results.json, increments.csv,
// report.html and the LCM logs under --out/<name>/, and prints the per-class summary and
// the overall verdict (exit 1 when it fails).

#include <optional>
#include <string>
#include <vector>

#include "twin/cli/command.h"
#include "twin/cli/command_support.h"
#include "twin/run_budget.h"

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
};

/// Adds `run` to `app`.
Command AddRunCommand(CLI::App& app);

}  // namespace sampleline::twin
