#pragma once

// Running a sweep: every point and replicate, points in parallel, resumable. Each point's
// results are written atomically under OUT/<sweep>/<parameter>=<value>/; a restarted sweep
// takes every point whose results.json is complete and carries the request's fingerprint
// (run_fingerprint.h) and runs only the others, so a killed sweep finishes with exactly the
// results of an uninterrupted one (runs are deterministic). Points of another configuration
// are refused unless --force; one sweep writes a folder at a time (output_lock.h).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "twin/run_results.h"
#include "twin/sweep_verdict.h"
#include "twin/twin.h"

namespace sampleline::twin {

struct SweepOptions {
  std::filesystem::path out_dir = "results";
  /// Points in parallel: threads for the geometric model, processes for the particle
  /// engines (sweep_shards.h). Under mpirun, the ranks share the points instead.
  int jobs = 1;
  std::string pass_model;  // "" : the sweep's
  bool progress = true;    // per point with an ETA on stderr, on a terminal only
  /// Run again the points whose results hold another configuration (else refused).
  bool force = false;
  /// When it is requested, the points running stop and keep what completed (their files
  /// marked partial: run_partial.h), no further point starts, and the sweep's tables are
  /// not written (a rerun resumes). Null: runs to the end.
  const StopRequest* stop = nullptr;
};

struct SweepOutcome {
  std::string name;
  std::filesystem::path dir;
  std::vector<RunResults> points;
  /// Per point: its folder's name, its values (value_2: a grid's second parameter) and its
  /// verdict (from its results.json). Set for a complete sweep.
  std::string parameter, parameter_2;  // parameter_2 "": one parameter
  std::vector<std::string> point_names;
  std::vector<double> values, values_2;
  std::vector<SweepPointVerdict> verdicts;
  int resumed = 0;  // points taken from an earlier, interrupted run
  int ran = 0;
  double wall_seconds = 0.0;
  /// Why the sweep stopped before every point was done ("" : it is complete), and the
  /// points it left to a rerun (stopped midway, or not run).
  std::string interrupted;
  std::vector<std::string> unfinished;

  int FailedPoints() const;
};

/// @throws scenarios::ScenarioError on bad input, std::runtime_error on run failures.
SweepOutcome RunSweep(const scenarios::SweepSpec& spec, const SweepOptions& options);

/// sweep.json and sweep.csv: one row per point with its values, its verdict, the per-class
/// statistics, the rule verdicts and each timing check's failures and failure rate (no wall
/// times: they differ between runs; those go to timing.json). twin/sweep_tables.cc.
void WriteSweepTables(const SweepOutcome& outcome, const std::filesystem::path& dir);

}  // namespace sampleline::twin
