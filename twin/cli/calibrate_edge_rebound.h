#pragma once

// `sampleline calibrate edge-rebound`: measures the geometric pass model's
// `geometric.edge_rebound_fraction` on the particle stage (plant_models/fits/edge_rebound_fit.h;
// docs/plant_model.md, "Edge rebound").
//   sampleline calibrate edge-rebound [--scenario FILE] [--draws N] [--seed S]
//       [--aperture-mm A]... [--flow-kg-per-s F] [--blocks B] [--out DIR]
// The passes: the scenario's vezin crossing its falling stream at constant speed (as
// `compare-pass` builds them, twin/cli/compare_pass_command.h), at each aperture (default the
// study's levels 1, 1.5, 2, 3 and 4 top sizes), N draws of the stream each (draw i: seed
// ReplicateSeed(S, i)), one after the other on one Bullet cutter per aperture (each pass
// carries its part-particle remainder to the next, as a cycle's passes do); the geometric
// model answers the same requests. f is fitted on all draws, and again on each of B
// consecutive blocks of them alone: the blocks' spread (batch means) is the error that
// holds whatever the correlations, and the report gives both. The draws are not quite independent
// (a pass after one that fed an extra sphere feeds fewer); that negative correlation makes the
// jackknife's error, which assumes independence, larger, not smaller. Output in DIR:
// edge_rebound.md (per aperture and class: both models' extraction, the fit, its interval and
// p-value), runs.csv (every draw's fed and sample mass per class) and profile.csv (chi2 against f).
// Exit status: 0 the fitted f describes every aperture and class (the fit's p >= 0.05), 1 no f does
// (p < 0.05: the report says where they differ), 2 bad input.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "plant_models/fits/edge_rebound_fit.h"
#include "scenarios/scenario.h"

namespace CLI {
class App;
}  // namespace CLI

namespace sampleline::twin {

struct EdgeReboundOptions {
  int draws = 40;
  std::uint64_t seed = 1;
  std::vector<double> apertures_m;  // empty: the study's 1, 1.5, 2, 3, 4 top sizes
  double flow_kg_per_s = 0.21;      // the vezin feed, as compare-pass (0.21 kg/s)
  /// Consecutive blocks of draws fitted alone (batch means, edge_rebound_fit.h); 1: none.
  int blocks = 3;
};

struct EdgeReboundCalibration {
  std::vector<plant::ApertureRuns> runs;
  std::vector<std::uint64_t> seeds;  // per draw
  plant::EdgeReboundFit fit;
  std::optional<plant::EdgeReboundBlocks> blocks;
  std::vector<double> class_sizes_mm;
  double cpu_s = 0.0;  // the particle passes
};

/// Runs the passes in both models and fits f. `note` (may be empty) hears each aperture.
/// @throws std::invalid_argument on bad options (a non-positive aperture, draws < 2).
EdgeReboundCalibration RunEdgeReboundCalibration(
    const scenarios::Scenario& scenario, const EdgeReboundOptions& options,
    const std::function<void(const std::string&)>& note = {});

/// The Markdown report of a calibration.
std::string EdgeReboundMarkdown(const EdgeReboundCalibration& calibration,
                                const std::string& scenario_name);

class CalibrateEdgeReboundCommand {
 public:
  /// Adds the `edge-rebound` subcommand to `calibrate`.
  explicit CalibrateEdgeReboundCommand(CLI::App& calibrate);
  bool parsed() const;
  /// @throws std::invalid_argument on bad input (exit 2 in main).
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::string scenario_;
  EdgeReboundOptions options_;
  std::vector<double> apertures_mm_;
  std::string out_dir_ = "results/calibration_edge_rebound";
};

}  // namespace sampleline::twin
