#pragma once

// The report of `sampleline calibrate` (docs/calibration.md shows one): calibration.md with
// the design, every run, the analysis of variance and response surface of each response,
// the chosen knobs with their verification and residuals, the soft law's damping and heap;
// runs.csv (one row per lab run); chosen.yaml (the chosen knobs as scenario keys);
// main_effects.svg and responses.svg (the plots).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dem/lab/calibration.h"
#include "dem/lab/calibration_design.h"

namespace sampleline::dem {

struct CalibrationRecord {
  DemConfig base;
  DesignOptions options;
  DesignResult design;
  std::optional<DampingCalibration> soft_damping;
  std::optional<HeapTestResult> soft_heap;  // the soft law at the chosen knobs
  ContactKnobs soft_knobs;
  double soft_time_step_s = 0.0;
  PairTable pairs;  // at the chosen knobs
};

/// The report as markdown (what calibration.md holds).
std::string CalibrationMarkdown(const CalibrationRecord& record);

/// One header line and one row per lab run.
std::string CalibrationCsv(const CalibrationRecord& record);

/// The chosen knobs as a scenario (`name:` and the design's factors under `dem.contact`, with
/// `dem.contact_law: hertz_mindlin` and its dashpot for the soft law): what ships them.
std::string ChosenKnobsYaml(const CalibrationRecord& record);

/// A settled heap's particles, one row each: x, y, z (centre), radius (mm, the heap's axis
/// not subtracted).
std::string HeapGrainsCsv(const HeapTestResult& heap);

/// A settled heap's surface profile, one row per ring: radius, the ring's surface (median
/// over sectors), whether the ring is fitted, then each sector's cell (mm; empty cell: -1).
std::string HeapProfileCsv(const HeapTestResult& heap);

/// Writes `stem`_grains.csv and `stem`_profile.csv into `dir` (created); returns them.
std::vector<std::filesystem::path> WriteHeapDump(const std::filesystem::path& dir,
                                                 const std::string& stem,
                                                 const HeapTestResult& heap);

/// Writes calibration.md, runs.csv, chosen.yaml, main_effects.svg and responses.svg into
/// `dir` (created).
/// Returns the files written. @throws std::runtime_error when a file cannot be written.
std::vector<std::filesystem::path> WriteCalibrationReport(const std::filesystem::path& dir,
                                                          const CalibrationRecord& record);

}  // namespace sampleline::dem
