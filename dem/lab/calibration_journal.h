#pragma once

// The designed experiment's journal of completed lab runs (`calibrate --resume`,
// docs/calibration.md "Resuming a design"). A design's lab runs are independent, and a soft
// heap of 2000 particles costs half an hour of CPU, so a design may be interrupted or spread
// over several sessions. Every lab run is appended to the journal (OUT/lab_runs.csv, one CSV
// row, flushed and synced) the moment it finishes; a design started again on the same
// journal reuses each run whose key matches and runs only the missing ones.
//
// The key is everything that determines a run: the law, every contact knob, the seed, the
// particle counts of the heap and of the draw-down test, and a fingerprint (FNV-1a, 64 bits)
// of the rest of the set-up (the plant material's classes and densities, the DEM material,
// the solver iterations, the drop test's sphere and height, the heap's and the draw-down
// box's options). A run depends only on its key (calibration_jobs.h: the same results in one
// process or in several), so a reused run is the run the design would make. Doubles are
// written with 17 significant digits, which read back to the same double: a resumed design
// gives the same results, analysis and report as one that ran without a stop (tested; only
// the wall and CPU times of the runs made in each session differ).
//
// What a row holds of a run: the drop test, the draw-down test and the heap's scalars and
// measured surface (heap_surface.h); not the settled grains (they are in the session's
// heaps/ dumps): a resumed run has no grains. A last line cut by an interruption (or any row
// that does not parse) is skipped and counted, never reused.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "dem/lab/calibration_lab_run.h"

namespace sampleline::dem {

/// The key of the run of `knobs` and `seed` in the design of `base` (its law, material and
/// solver) and `options` (material, lab tests): the journal's key columns, joined by commas.
std::string LabRunKey(const DemConfig& base, const DesignOptions& options,
                      const ContactKnobs& knobs, std::uint64_t seed);

class LabJournal {
 public:
  static constexpr const char* kFileName = "lab_runs.csv";

  /// Reads the journal at `path` if it exists (rows of another set-up are kept in the file
  /// but not reused), and appends to it from now on (creating it with its header).
  /// @throws std::runtime_error when the file has another header or cannot be written.
  LabJournal(std::filesystem::path path, const DemConfig& base, const DesignOptions& options);

  /// The completed run of this plan's knobs and seed, or nullptr. Its role and coded point
  /// are those it was run with; the caller gives it the plan's.
  const LabRun* Find(const LabPlan& plan) const;

  /// Appends `run` (knobs and seed as the key) as one row, flushed to the disk before it
  /// returns, and makes it findable.
  void Append(const LabRun& run);

  const std::filesystem::path& path() const { return path_; }
  int reusable() const { return static_cast<int>(runs_.size()); }
  int other_setup() const { return other_setup_; }
  int unreadable() const { return unreadable_; }

 private:
  std::filesystem::path path_;
  DemConfig base_;
  DesignOptions options_;
  std::map<std::string, LabRun> runs_;
  int other_setup_ = 0;
  int unreadable_ = 0;
};

/// The journal's header line and one run's row (without the newline).
std::string LabJournalHeader();
std::string LabJournalRow(const std::string& key, const LabRun& run);

/// Parses a row: the key (the first key columns, joined) and the run (knobs and seed from the
/// key, role and coded empty). False when the row does not have every column or a value does
/// not parse.
bool ParseLabJournalRow(const std::string& row, std::string& key, LabRun& run);

}  // namespace sampleline::dem
