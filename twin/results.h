#pragma once

// What a run leaves behind: per replicate and cycle, the primary increment, each vezin
// increment, the composite and the mass balance; replicate statistics; rule and timing
// verdicts. Collected from line events by ResultsRecorder, written as results.json,
// increments.csv and a summary table in the study's layout.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "plant_models/stations/line.h"
#include "plant_models/statistics.h"
#include "scenarios/scenario.h"
#include "twin/cycle_digest.h"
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
};

struct ClassStats {
  std::optional<plant::ReplicateStats> stats;  // absent when no replicate had an extraction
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
  std::vector<double> class_sizes_mm;
  std::vector<double> class_feed_pct;  // the feed's size make-up (material.classes)
  std::vector<ReplicateRecord> replicates;
  std::vector<ClassStats> class_stats;    // composite extraction over replicates
  std::vector<plant::CheckResult> rules;  // sampling rules of the configuration
  std::string sweep_parameter;            // set for a sweep point
  double sweep_value = 0.0;
};

/// A replicate from what the line recorded; computes its composite over all cycles.
/// With a spool the cycles were streamed and `digest` is theirs; without, the digest is
/// made from line.cycles.
ReplicateRecord MakeReplicate(int index, plant::LineResults line, CycleDigest digest = {},
                              std::shared_ptr<CycleSpool> spool = nullptr);

/// One cycle of results.json's "cycles" array; one check of its check arrays.
nlohmann::json ResultsCycleJson(const plant::CycleRecord& cycle);
nlohmann::json ResultsCheckJson(const plant::CheckResult& check);
/// The increments.csv rows of one cycle.
void WriteIncrementRows(std::ostream& out, int replicate, const plant::CycleRecord& cycle);

/// Fills class_stats from the replicates' composites.
void ComputeStatistics(RunResults* results);

/// The study's table: one row per replicate, then target, mean, 95 % half-width, limits,
/// standard deviation and variance; one column per size class.
void PrintSummaryTable(const RunResults& results, std::ostream& out);

void WriteResultsJson(const RunResults& results, const std::filesystem::path& path);
void WriteIncrementsCsv(const RunResults& results, const std::filesystem::path& path);
/// Reads back a results.json (for sweeps that resume). @throws std::runtime_error.
RunResults ReadResultsJson(const std::filesystem::path& path);

/// Writes `text` to `path` atomically (temporary file + rename): a killed run never
/// leaves a half-written file that a resumed sweep would take as finished.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace sampleline::twin
