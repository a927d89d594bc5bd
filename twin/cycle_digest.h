#pragma once

// What the verdict, the terminal summary and the composite need of a replicate's cycles,
// gathered a cycle at a time as the cycles retire (plant_models/stations/cycle_book.h): running
// sums, per-rule tallies, the findings of the cycles that did not pass, and the rows of a
// short run. Its size does not grow with the cycles that pass, so a month's run keeps no
// per-cycle record to the end; the per-cycle detail goes to disk (twin/cycle_spool.h).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "plant_models/checks/checks.h"
#include "plant_models/per_class.h"
#include "plant_models/stations/cycle_book.h"

namespace sampleline::twin {

struct Finding {
  std::string kind;    // "rule", "timing", "alarm", "increments", "error", "replicates"
  std::string rule;    // the check's or alarm's rule name
  int replicate = -1;  // 0-based; -1: the configuration
  int cycle = -1;      // 0-based; -1: not one cycle
  double time_s = -1;  // alarms: simulated time
  std::string text;    // for a person, with the figures behind it
};

/// A finding of one cycle (replicate not yet set) and whether it fails the run.
struct CycleFinding {
  bool fail = false;
  Finding finding;
};

/// One row of a short run's cycle table.
struct CycleRow {
  int cycle = 0;
  std::size_t increments = 0;
  double sample_kg = 0.0, lot_kg = 0.0;
  plant::Verdict timing = plant::Verdict::kPass;  // the worst timing verdict of the cycle
  bool cut = false;
  double cut_s = 0.0;     // the primary cut's command, when cut
  bool finished = false;  // complete and not cut short
};

/// One check of every cycle (a timing check, or a per-cycle rule check: cutter overflow)
/// over the cycles: how many passed, warned and failed of how many were checked, the
/// margin of each (plant_models/checks/check_margin.h), the worst failure, and the first
/// few that did not pass. The margins are one number a cycle: a month's run (4320 cycles)
/// keeps ~35 kB of them per rule.
struct RuleTally {
  struct Bad {
    int cycle = -1;
    plant::Verdict verdict = plant::Verdict::kPass;
    std::string text;
  };
  /// A failed cycle: its margin (if the rule has one) and the material the cycle lost (it
  /// reached the vezin while it stood) against its primary increment.
  struct Failure {
    int cycle = -1;
    std::optional<double> margin;
    double lost_kg = 0.0, lot_kg = 0.0;
  };
  std::string rule;
  int passed = 0, warned = 0, failed = 0, total = 0;  // passed + warned + failed = total
  plant::Verdict worst = plant::Verdict::kPass;
  std::vector<Bad> first_bad;  // at most kKeptBad
  int bad() const { return warned + failed; }
  std::vector<double> margins;           // of every checked cycle that had one, in order
  std::optional<Failure> worst_failure;  // the most material lost, then the lowest margin
  static constexpr std::size_t kKeptBad = 3;
};

/// Whether a failure that lost `lost_a` kg with margin `margin_a` is worse than one that lost
/// `lost_b` with `margin_b`: more material lost, then the lower margin (none counts as 0).
bool IsWorseFailure(double lost_a, std::optional<double> margin_a, double lost_b,
                    std::optional<double> margin_b);

class CycleDigest {
 public:
  /// Rows are kept for the first `max_rows` cycles only (a short run's table).
  static constexpr std::size_t kMaxRows = 12;

  /// Adds a retired cycle and its timing checks (in cycle order).
  void Add(const plant::CycleRecord& cycle, const std::vector<plant::CheckResult>& timing);

  int cycles() const { return cycles_; }
  /// Complete and not cut short by the run's end.
  int finished() const { return finished_; }
  /// Over complete cycles, per class: the lot (primary increments) and the sample.
  const plant::PerClass& lot_kg() const { return lot_kg_; }
  const plant::PerClass& sample_kg() const { return sample_kg_; }
  /// Over complete cycles, per class: the particles the composite is expected to hold
  /// (plant_models/expected_counts.h).
  const plant::PerClass& expected_count() const { return expected_count_; }
  /// Over every cycle.
  std::size_t increments() const { return increments_; }
  double total_sample_kg() const { return total_sample_kg_; }
  double total_lot_kg() const { return total_lot_kg_; }
  double increments_min() const { return inc_min_; }
  double increments_max() const { return inc_max_; }
  double increments_sum() const { return inc_sum_; }
  double sample_kg_min() const { return kg_min_; }
  double sample_kg_max() const { return kg_max_; }
  double sample_kg_sum() const { return kg_sum_; }
  int cycles_failing_timing() const { return timing_failed_; }
  const std::vector<CycleRow>& rows() const { return rows_; }
  /// The checks of every cycle by rule, in the order they first came: the timing checks,
  /// then the per-cycle rule checks (cutter overflow).
  const std::vector<RuleTally>& timing_by_rule() const { return tallies_; }
  /// The first cycle (0-based) that took increments_min() increments.
  int fewest_increments_cycle() const { return fewest_cycle_; }
  /// The timing checks that did not pass, in order (a cycle without an increment's
  /// increment-count check left out: its "no_increment" finding says it).
  const std::vector<CycleFinding>& timing_findings() const { return timing_findings_; }
  /// Per-cycle rule checks that did not pass and cycles that took no increment.
  const std::vector<CycleFinding>& cycle_findings() const { return cycle_findings_; }

 private:
  int cycles_ = 0, finished_ = 0;
  plant::PerClass lot_kg_, sample_kg_, expected_count_;
  std::size_t increments_ = 0;
  double total_sample_kg_ = 0.0, total_lot_kg_ = 0.0;
  double inc_min_ = 1e300, inc_max_ = 0, inc_sum_ = 0, kg_min_ = 1e300, kg_max_ = 0, kg_sum_ = 0;
  int timing_failed_ = 0, fewest_cycle_ = -1;
  std::vector<CycleRow> rows_;
  std::vector<RuleTally> tallies_;
  std::vector<CycleFinding> timing_findings_, cycle_findings_;

  RuleTally& TallyOf(const std::string& rule);
  void Count(const plant::CheckResult& check, const plant::CycleRecord& cycle);
};

/// The digest of cycles kept whole, with their timing checks (in cycle order, as
/// CheckTiming gives them).
CycleDigest DigestOf(const std::vector<plant::CycleRecord>& cycles,
                     const std::vector<plant::CheckResult>& timing_checks);

}  // namespace sampleline::twin
