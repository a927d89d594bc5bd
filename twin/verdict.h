#pragma once

// The overall verdict of a run, which decides `run`'s exit status and heads the report.
// A run fails when
//   - a sampling rule of the configuration fails,
//   - a timing check or a per-cycle rule check (cutter overflow) fails in any cycle,
//   - an alarm of error severity (alarm or critical) fired,
//   - a cycle with a primary cut took no vezin increment (nothing was sampled), or
//   - a replicate stopped on an error.
// Warn verdicts, info and warning alarms, and replicates that cannot differ are warnings:
// they are reported, never a failure.

#include <string>
#include <vector>

#include "twin/check_rates.h"
#include "twin/run_results.h"

namespace sampleline::twin {

// Finding: twin/cycle_digest.h (a replicate's digest gathers its cycles' findings).

struct RunVerdict {
  std::vector<Finding> failures;
  std::vector<Finding> warnings;
  /// The checks of every cycle, counted once (check_rates.h): the headline's figures.
  CheckRates cycle_checks;
  bool failed() const { return !failures.empty(); }
  /// "fail" or "pass" (warnings do not change it).
  const char* overall() const { return failed() ? "fail" : "pass"; }
  /// One line: "FAIL: 1 sampling rule failed, 7 of 5400 cycle checks failed, in 7 of 600
  /// cycles: 1.17 % (95 % CI 0.47-2.39 %); worst increment_head_after_vezin_start, replicate 2,
  /// cycle 103: margin -1.506 s, 0.31 g lost (0.0137 % of the increment), 2 alarms" or "pass:
  /// every sampling rule and timing check passed, no alarm (1 warning)". The cycle checks are
  /// counted from cycle_checks, so a cycle without an increment's count check is in them.
  std::string Headline() const;
};

RunVerdict JudgeRun(const RunResults& results);

/// Why every replicate gave the same extraction, when they did (n >= 2), else "".
/// The geometric model is deterministic; with a steady feed nothing else varies.
std::string IdenticalReplicatesReason(const RunResults& results);

}  // namespace sampleline::twin
