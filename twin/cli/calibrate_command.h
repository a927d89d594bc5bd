#pragma once

// `sampleline calibrate`: the designed experiment that calibrates the particle stage's
// contact knobs (dem/lab/calibration_design.h, docs/calibration.md) and its report.
//   sampleline calibrate [FILE] [--law impulse|hertz_mindlin] [--out DIR]
//       [--heap-particles N] [--draw-down-particles N] [--replicates N] [--centre-points N]
//       [--verify-seeds N] [--seed S] [--factor NAME=LOW:HIGH]... [--soft-heap-particles N]
//       [--jobs N] [--resume]
//   sampleline calibrate [FILE] --heap-only [--law L] [--heap-particles N] [--seed S]
//       pours one heap at FILE's knobs, prints its angle and writes its particles and
//       surface profile into --out (no design; exit 0).
//   sampleline calibrate [FILE] --draw-down-only [--law L] [--draw-down-particles N] [--seed S]
//       runs one draw-down test at FILE's knobs and prints its flanks (no design; exit 0,
//       1 when no crater formed).
// FILE (optional) gives the material and the `dem:` settings the design starts from. Every
// lab run is appended to DIR/lab_runs.csv as it ends (dem/lab/calibration_journal.h); --resume
// reuses the runs it holds and makes only the missing ones (without --resume a DIR that
// holds runs is refused: exit 2).
// Exit status: 0 the chosen knobs meet every target within its tolerance (angle of repose
// 29 +- 3 deg, ...), 1 the design ran but a verified response misses its target, 2 bad
// input, 3 internal error.
// `sampleline calibrate segregation ...` fits the belt segregation model instead
// (twin/cli/calibrate_segregation.h); `sampleline calibrate segregation-experiment ...` runs the
// particle runs it fits (twin/cli/calibrate_segregation_experiment.h); `sampleline calibrate
// edge-rebound ...` measures the geometric model's edge rebound on the particle stage
// (twin/cli/calibrate_edge_rebound.h).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/dem_config.h"
#include "dem/lab/calibration_report.h"
#include "plant_models/config.h"
#include "twin/cli/calibrate_edge_rebound.h"
#include "twin/cli/calibrate_segregation.h"
#include "twin/cli/calibrate_segregation_experiment.h"
#include "twin/cli/command.h"

namespace CLI {
class App;
}  // namespace CLI

namespace sampleline::twin {

class CalibrateCommand {
 public:
  /// Adds the `calibrate` subcommand and its options to `app`.
  explicit CalibrateCommand(CLI::App& app);
  // The options are bound to the members: the command stays where it was made.
  CalibrateCommand(const CalibrateCommand&) = delete;
  CalibrateCommand& operator=(const CalibrateCommand&) = delete;
  CLI::App* app() const { return command_; }
  bool parsed() const;
  /// Runs the design and writes the report; returns the exit status.
  /// @throws std::invalid_argument on bad input (exit 2 in main).
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::string file_;
  std::string law_ = "impulse";
  std::string out_dir_ = "results/calibration";
  int heap_particles_ = 2000;
  int draw_down_particles_ = 0;
  int box_flow_particles_ = 0;
  double lab_time_step_s_ = 0.0;
  double drain_max_s_ = 0.0;
  int replicates_ = 1;
  int centre_points_ = 2;
  int verify_seeds_ = 3;
  std::uint64_t seed_ = 29;
  std::vector<std::string> factors_;
  int soft_heap_particles_ = 0;
  int threads_ = 1;
  int jobs_ = 1;
  bool heap_only_ = false;
  bool draw_down_only_ = false;
  bool box_flow_only_ = false;
  bool incline_only_ = false;
  bool resume_ = false;
  /// The design's record before any lab run: the base config and the design's options.
  dem::CalibrationRecord MakeRecord() const;
  int RunHeapOnly(const dem::DemConfig& base, const dem::DesignOptions& options) const;
  int RunDrawDownOnly(const dem::DemConfig& base, const dem::DesignOptions& options) const;
  int RunBoxFlowOnly(const dem::DemConfig& base, const dem::DesignOptions& options) const;
  int RunInclineOnly(const dem::DemConfig& base, const dem::DesignOptions& options) const;
  std::optional<CalibrateSegregationCommand> segregation_;
  std::optional<CalibrateSegregationExperimentCommand> experiment_;
  std::optional<CalibrateEdgeReboundCommand> edge_rebound_;
};

/// Adds `calibrate` and its subcommands to `app`.
Command AddCalibrateCommand(CLI::App& app);

}  // namespace sampleline::twin
