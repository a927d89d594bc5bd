#pragma once

// What a run leaves behind, as records: per replicate the plant model's results, the
// digest of its cycles (and, when they were streamed, the spool that holds their detail),
// its composite extraction; over the replicates, the statistics per size class. The
// writers are results_json.h, increments_csv.h, summary_table.h and report.h.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plant_models/cutter_at_stream.h"
#include "plant_models/stations/line.h"
#include "plant_models/statistics.h"
#include "scenarios/scenario.h"
#include "twin/cycle_digest.h"
#include "twin/cycle_ranges.h"
#include "twin/cycle_spool.h"

namespace sampleline::twin {

struct ReplicateRecord {
  int index = 0;
  std::uint64_t seed = 0;
  /// Everything the plant model recorded; its cycles and timing checks are empty when
  /// they were streamed to `spool` as they retired.
  plant::LineResults line;
  CycleDigest digest;                 // of every cycle, kept or streamed
  std::shared_ptr<CycleSpool> spool;  // the streamed cycles (null: in line.cycles)
  plant::Extraction composite_pct;    // over all cycles of the replicate
  double wall_seconds = 0.0;
  std::uint64_t bus_messages = 0;
  std::string log_file;  // the LCM log of this replicate, if written
  std::string error;     // set when the run failed midway (partial results kept)
  /// Stopped by a stop request (twin/interrupt.h): `error` says when; the cycles it had not
  /// completed are left out of every file (run_partial.h). Not a failure of the plant.
  bool interrupted = false;
  CycleRanges completed_cycles;  // the cycles in its records (0-based)
};

struct ClassStats {
  std::optional<plant::ReplicateStats> stats;  // absent when no replicate had an extraction
  /// Particles of the class a replicate's composite is expected to hold (mean over the
  /// replicates) and a cycle's; unresolved when the composite's is under kResolvedCount
  /// (plant_models/expected_counts.h), with the cycles a replicate (or the replicates, each
  /// as long as these) that would expect that many (0: none expected at all).
  double expected_count = 0.0;
  double expected_count_per_cycle = 0.0;
  bool unresolved = false;
  std::size_t cycles_to_resolve = 0;
  std::size_t replicates_to_resolve = 0;
};

struct RunResults {
  std::string scenario;  // name
  std::string source;    // file
  std::string pass_model;
  std::string version;          // of the program that ran it (twin/version.h)
  std::uint64_t base_seed = 0;  // replicate seeds derive from it
  int cycles = 0;               // per replicate
  /// The scenario as it ran (command-line overrides applied): every parameter, its
  /// value and whether it is the default.
  std::vector<scenarios::ResolvedParameter> parameters;
  std::string fingerprint;  // of the scenario as it ran (run_fingerprint.h)
  std::vector<double> class_sizes_mm;
  std::vector<double> class_feed_pct;  // the feed's size make-up (material.classes)
  std::vector<ReplicateRecord> replicates;
  std::vector<ClassStats> class_stats;    // composite extraction over replicates
  std::vector<plant::CheckResult> rules;  // sampling rules of the configuration
  /// The primary and the vezin where they meet the stream, and the same as text lines
  /// (plant_models/cutter_at_stream.h).
  std::vector<plant::CutterAtStream> cutters;
  std::vector<std::string> cutter_lines;
  /// Why the run stopped before every replicate and cycle completed ("interrupted by
  /// SIGINT"); "": it is complete (run_partial.h).
  std::string interrupted;
  int replicates_planned = 0;   // asked for (0: as many as ran)
  std::string sweep_parameter;  // set for a sweep point
  double sweep_value = 0.0;
};

/// A replicate from what the line recorded; computes its composite over all cycles.
/// With a spool the cycles were streamed and `digest` is theirs; without, the digest is
/// made from line.cycles.
ReplicateRecord MakeReplicate(int index, plant::LineResults line, CycleDigest digest = {},
                              std::shared_ptr<CycleSpool> spool = nullptr);

/// Fills class_stats from the replicates' composites.
void ComputeStatistics(RunResults* results);

}  // namespace sampleline::twin
