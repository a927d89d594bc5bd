#pragma once

// One set of counts for the checks of a run (issue 27 items 2 and 5): per rule, over every
// cycle of every replicate, how many passed, warned and failed of how many were checked,
// the failure rate with its exact 95 % interval (plant_models/failure_rate.h), the
// distribution of the margin (plant_models/checks/check_margin.h) and the worst failure
// (the material it lost); over all rules, the same counts and the cycles that failed.
// The terminal (run_summary.h), results.json (`cycle_check_rates`), the report, the
// verdict's headline, compare and the sweeps count from here; the dashboard counts the
// cycle messages' checks the same way (web/dashboard/check_counts.js).

#include <optional>
#include <string>
#include <vector>

#include "plant_models/failure_rate.h"
#include "plant_models/line_events.h"
#include "twin/run_results.h"

namespace sampleline::twin {

/// Pass, warn and fail of how many checked.
struct CheckCounts {
  int checked = 0, passed = 0, warned = 0, failed = 0;
  void Add(plant::Verdict verdict);
  /// The worst verdict counted (pass when none).
  plant::Verdict worst() const;
};

/// "593 pass, 0 warn, 7 fail of 600 checked".
std::string CountsText(const CheckCounts& counts);

/// The counts of a list of verdicts (the sampling rules).
CheckCounts CountVerdicts(const std::vector<plant::CheckResult>& checks);

/// The failure that lost the most material (then had the lowest margin), replicate and
/// cycle 0-based.
struct WorstFailure {
  int replicate = -1, cycle = -1;
  std::optional<double> margin;
  double lost_kg = 0.0, lot_kg = 0.0;
  /// lost_kg as % of the cycle's primary increment (0 without one).
  double lost_pct() const { return lot_kg > 0.0 ? 100.0 * lost_kg / lot_kg : 0.0; }
};

/// A cycle that did not pass, for the terminal's first few lines (0-based indices).
struct CheckExample {
  int replicate = -1, cycle = -1;
  plant::Verdict verdict = plant::Verdict::kPass;
  std::string text;
};

struct CheckRate {
  std::string rule;
  std::string unit;  // of the margin ("" : the rule has none)
  CheckCounts counts;
  plant::FailureRate rate;  // counts.failed of counts.checked
  /// Over the checked cycles that had one: the smallest, the 5th percentile and the median
  /// (nearest rank: the value at index floor(q n) of the sorted margins).
  std::optional<double> margin_min, margin_p5, margin_median;
  std::optional<WorstFailure> worst_failure;
  std::vector<CheckExample> first_bad;  // at most RuleTally::kKeptBad per replicate
};

struct CheckRates {
  std::vector<CheckRate> by_rule;  // in the order the rules first came
  CheckCounts total;               // over every rule
  int cycles = 0;                  // checked, all replicates
  int cycles_failed = 0;           // with at least one failed check
  plant::FailureRate cycle_rate;   // cycles_failed of cycles
};

/// The checks of every cycle of every replicate of `results`, from their digests.
CheckRates CycleCheckRates(const RunResults& results);

/// "1.17 % (95 % CI 0.47-2.39 %)".
std::string RateText(const plant::FailureRate& rate);

/// "replicate 2, cycle 103: margin -1.506 s, 0.31 g lost (0.014 % of the increment)".
std::string WorstFailureText(const CheckRate& rate);

}  // namespace sampleline::twin
