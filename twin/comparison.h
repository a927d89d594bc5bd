#pragma once

// A what-if beside its baseline (issue 27 item 1): both runs' extraction per size class and
// their paired difference replicate by replicate (plant_models/paired_difference.h), with
// the 95 % interval, the significance at 5 % and the replicates needed to resolve a given
// difference; beside them each run's increments and sample per cycle, timing margins,
// failed checks, sampling rules and verdict; what the what-if fails that the baseline
// passes; and whether the runs drew the same upstream of the change (common random
// numbers). The writers are comparison_table.h (terminal), comparison_json.h (compare.json)
// and comparison_report.h (compare.html).

#include <optional>
#include <string>
#include <vector>

#include "plant_models/paired_difference.h"
#include "plant_models/statistics.h"
#include "twin/cycle_figures.h"
#include "twin/run_results.h"
#include "twin/verdict.h"

namespace sampleline::twin {

/// The power and level the replicates needed are computed for.
inline constexpr double kComparePower = 0.8, kCompareAlpha = 0.05;

struct ClassComparison {
  std::string label;  // "2.5 mm"
  std::optional<plant::ReplicateStats> base, whatif;
  /// Per replicate, whatif - base; absent where either had no extraction of the class.
  std::vector<std::optional<double>> differences;
  plant::PairedDifference difference;  // over the replicates where both had one
  plant::ReplicatesNeeded needed;      // to resolve the compare's `resolve_points`
};

/// Over every cycle of every replicate; absent where no cycle had the figure.
struct Spread {
  std::optional<double> min, mean, max;
};

/// One timing rule's cycles: passed, warned and failed of those checked.
struct RuleCount {
  std::string rule;
  int passed = 0, warned = 0, failed = 0, checked = 0;
};

/// One run's figures, shown beside the other's.
struct RunSide {
  std::string scenario, source, pass_model, fingerprint;
  int replicates = 0, cycles = 0;  // cycles: summarised, over all replicates
  Spread increments, sample_kg, head_margin_s, tail_margin_s;
  std::vector<RuleCount> timing;  // by rule, over all replicates
  int timing_failed = 0;          // cycle checks that failed
  std::vector<plant::CheckResult> rules;
  int rules_failed = 0;
  RunVerdict verdict;
};

/// Something the what-if fails that the baseline does not: a failure kind (verdict.h's
/// "rule", "timing", "increments", "alarm", "error") and rule, how often, and the first
/// finding's words.
struct NewFailure {
  std::string kind, rule;
  int count = 0;
  std::string first_text;
};

/// Whether the two runs drew the same upstream of the change, cycle by cycle over the
/// replicates both completed: the primary increment (its time and every class's mass, to
/// the bit: the feed's fluctuation) and the burden's head and tail into the vezin feed (the
/// pile's draw). A what-if that changes only the vezin matches in every cycle.
struct UpstreamMatch {
  int cycles = 0;             // compared
  int primary_identical = 0;  // of them
  int pile_identical = 0;
};

struct Comparison {
  double resolve_points = 5.0;
  std::uint64_t base_seed = 0;  // both runs'
  std::vector<ClassComparison> classes;
  RunSide base, whatif;
  std::vector<NewFailure> new_failures;
  UpstreamMatch upstream;
  /// What the command set to pair the runs ("the what-if's seed 7 replaced by the
  /// baseline's 1"), for the reader.
  std::vector<std::string> notes;
  bool failed() const { return base.verdict.failed() || whatif.verdict.failed(); }
};

/// Whether two runs' size classes (mm) are the same, to a nanometre.
bool SameClassSizes(const std::vector<double>& a_mm, const std::vector<double>& b_mm);

/// The comparison of `whatif` with `base` (the same size classes and replicate count;
/// `*_cycles`: what CycleFigureRecorder recorded of each run).
/// @throws std::invalid_argument when the runs' size classes differ.
Comparison CompareRuns(const RunResults& base, const CycleFigureRecorder& base_cycles,
                       const RunResults& whatif, const CycleFigureRecorder& whatif_cycles,
                       double resolve_points);

}  // namespace sampleline::twin
