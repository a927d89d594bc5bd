#pragma once

// A run's fingerprint: what decides its results, as one value stored in its results.json
// (docs/outputs.md, "One configuration per folder"). It is the FNV-1a hash of every schema
// parameter of the scenario as it runs (scenarios/schema.cc's one table, the lists included,
// each number to its last bit; the pass model, seed, replicates and cycles are parameters
// too) but the free-text description, and of the results' schema version. A resumed sweep
// takes a point only when the fingerprints agree; a run or sweep refuses to replace results
// of another fingerprint unless --force.

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace sampleline::twin {

/// The layout and meaning of results.json; raised when older results can no longer stand
/// for a new run's (their points are then run again, their folders refused).
/// 2: an interrupted run's results.json has `partial`, its replicates `interrupted`, and
/// its verdict's overall is "partial" (run_partial.h).
/// 3: `cycle_check_rates` and `rule_counts` (twin/check_rates.h), the sampling rule
/// `min_increments_per_primary_taken`, and a tail that went by before the vezin started fails
/// increment_tail_before_vezin_stop (issue 27 items 2 and 5): older verdicts may differ.
inline constexpr int kResultsSchemaVersion = 3;

/// 16 hex digits. `ran`: the scenario as it runs (twin.h, ScenarioAsRun); `state_samples`:
/// whether the run sends station-state samples (state_sampling.h: `auto` decides by whether
/// the run is live, and the samples move results in the 11th digit).
std::string RunFingerprint(const scenarios::Scenario& ran, bool state_samples);

/// What an output folder's results.json says of the configuration that wrote it.
struct RecordedRun {
  bool present = false;     // a results.json that parses
  std::string fingerprint;  // "": written by a version without fingerprints
  std::vector<scenarios::ResolvedParameter> parameters;
  std::string overall;   // the verdict: "pass", "fail" or "partial" ("" if absent)
  bool partial = false;  // an interrupted run's (run_partial.h): never a result to keep
};

/// Reads the header of `results_json` (its replicates are skipped unread into memory, so a
/// long run's file costs no more than its header). Absent or unreadable: present = false.
RecordedRun ReadRecordedRun(const std::filesystem::path& results_json);

/// How `requested` (ResolveParameters of the scenario as it would run) differs from the
/// record: "vezin.delay_s: 120 -> 100, seed: 1 -> 2" (as results.json shows the values),
/// or, when no shown value differs, a sentence saying why the fingerprints do.
std::string DescribeDifference(const RecordedRun& recorded,
                               const std::vector<scenarios::ResolvedParameter>& requested);

/// Refuses (std::invalid_argument, exit 2) to write the run of `fingerprint` into `dir`
/// when its results.json holds another configuration, unless `force`; says which keys
/// differ and how to go on.
void RequireSameConfiguration(const std::filesystem::path& dir, const std::string& fingerprint,
                              const std::vector<scenarios::ResolvedParameter>& requested,
                              bool force);

}  // namespace sampleline::twin
