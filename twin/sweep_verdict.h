#pragma once

// A sweep point's verdict as the sweep reports it (issue 27 item 4): whether the point
// failed, and per timing check and sampling rule how many cycles (or, for a rule, the one
// configuration) it checked, failed and warned, with the failure rate's exact interval
// (plant_models/failure_rate.h). Read from the point's results.json, which every point has
// however it ran (here, in a --jobs child, on an mpirun rank, or resumed), so that the
// sweep's files are the same bytes whichever way it ran.
//
// Later (issue 27 item 2, branch h27rates): results.json's per-check aggregates replace the
// tally of `timing_checks` done here (TimingTallies in sweep_verdict.cc).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plant_models/failure_rate.h"

namespace sampleline::twin {

/// One check over a point: a timing check over every cycle of every replicate, or a
/// sampling rule of the configuration (checked once).
struct SweepCheckTally {
  std::string kind;  // "timing" or "rule"
  std::string rule;
  int checked = 0, failed = 0, warned = 0;
  plant::FailureRate rate;  // of failed over checked, 95 %
};

struct SweepPointVerdict {
  bool failed = false;
  std::string headline;                 // results.json's verdict headline
  std::vector<SweepCheckTally> timing;  // in the order the checks first appear
  std::vector<SweepCheckTally> rules;
  /// Failures other than a check (an alarm, a cycle without increment, a replicate's
  /// error), as "alarm belt_stop (2)", in the order of the verdict's failures.
  std::vector<std::string> other_failures;

  /// The timing checks and sampling rules that failed at least once.
  std::vector<const SweepCheckTally*> FailedChecks() const;
};

/// @throws nlohmann::json::exception when `results` is not a results.json's document.
SweepPointVerdict PointVerdictOf(const nlohmann::json& results);

/// @throws std::runtime_error when the file cannot be read or parsed.
SweepPointVerdict ReadPointVerdict(const std::filesystem::path& results_json);

}  // namespace sampleline::twin
