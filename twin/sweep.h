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
#include "twin/sweep_outcome.h"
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

/// @throws scenarios::ScenarioError on bad input, std::runtime_error on run failures.
SweepOutcome RunSweep(const scenarios::SweepSpec& spec, const SweepOptions& options);

}  // namespace sampleline::twin
