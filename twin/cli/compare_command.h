#pragma once

// `sampleline compare BASE.yaml WHATIF.yaml` (and `run WHATIF.yaml --baseline BASE.yaml`):
// runs both with common random numbers (the baseline's seed, replicates and cycles for
// both, so replicate i of each draws from the same seed and the same named streams), each
// into its own folder with `run`'s writer (DIR/base, DIR/whatif: lock, fingerprint,
// staging), then prints and writes the comparison (twin/comparison.h): DIR/compare.json
// and DIR/compare.html. Exit status: 0 when both runs pass, 1 when either fails (the last
// line says which), 2 for bad input. Not to be confused with `compare-pass`, which compares
// two pass models pass for pass.

#include <optional>
#include <string>

#include "twin/cli/command.h"
#include "twin/cli/run_command.h"

namespace sampleline::twin {

struct CompareCommandOptions {
  std::string base_file, whatif_file;
  /// "": results/<base stem>_vs_<whatif stem>.
  std::string out_dir;
  double resolve_points = 5.0;  // percentage points
  /// The flags both runs share (replicates, seed, cycles, pass model, --set, caps, --force,
  /// the LCM URL); its `file`, `out_dir` and `baseline` are not used.
  RunCommandOptions run;
};

/// Runs the comparison; returns the exit status.
/// @throws std::invalid_argument, scenarios::ScenarioError on bad input.
int RunComparison(const CompareCommandOptions& o);

/// `run FILE --baseline BASE`: the comparison of FILE with BASE in
/// --out/<base stem>_vs_<file stem>, with the run's flags.
int CompareWithBaseline(const RunCommandOptions& o);

/// Adds `compare` to `app`.
Command AddCompareCommand(CLI::App& app);

}  // namespace sampleline::twin
