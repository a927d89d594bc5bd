#pragma once

// What `compare-pass` measures (twin/cli/compare_pass_command.h): per pass variant and
// engine, every draw and its summary, and the engines' comparison; the report
// (compare_pass_report.h) writes it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/pass_leftovers.h"
#include "plant_models/config.h"
#include "plant_models/statistics.h"

namespace sampleline::twin {

struct PassVariant {
  std::string label;
  bool primary = false;  // the primary (linear) cutter, else the vezin
  double aperture_m = 0.0;
  double edge_angle_rad = 0.0;
  double speed_m_per_s = 0.0;
};

/// One pass in one engine.
struct EngineDraw {
  plant::PerClass fed_kg, sample_kg, resting_kg;
  std::int64_t particles = 0;
  double wall_s = 0.0;  // the whole pass as the plant waits for it
  /// CPU seconds of the pass (Bullet: this process; LIGGGHTS: its processes, all ranks):
  /// the engine's cost on a machine shared with other work, where wall time is its share.
  double cpu_s = 0.0;
  double particle_steps = 0.0;
  double simulated_s = 0.0;
  double time_step_s = 0.0;
  /// The particles still simulated at the end of the pass (dem/pass_leftovers.h): where
  /// the resting ("blade-top") mass is, and what is still moving.
  std::vector<dem::LeftParticle> left;
};

struct EngineSummary {
  std::vector<EngineDraw> draws;
  std::vector<std::optional<plant::ReplicateStats>> extraction;  // per class, percent
  plant::ReplicateStats sample_share;                            // sample / fed, total mass
  plant::ReplicateStats blade_top_kg;                            // held on the lips after the pass
  plant::ReplicateStats wall_s;
  plant::ReplicateStats cpu_s;
  plant::ReplicateStats particle_steps_per_s;
  plant::ReplicateStats simulated_s_per_wall_s;
};

struct VariantComparison {
  PassVariant variant;
  double ideal_share =
      0.0;  // sector / window angle: a correct cutter's share of what falls in the window
  EngineSummary bullet, liggghts;
  /// Welch's two-sample t-test of the engines' per-class extractions (nullopt: not enough
  /// draws with an extraction); the draws are paired (same particles), Welch ignores that,
  /// which only makes it more cautious.
  std::vector<std::optional<double>> p_value;
  /// Bullet wall time over LIGGGHTS wall time, median over draws (one core each).
  double wall_ratio = 0.0;
  /// Bullet CPU time over LIGGGHTS CPU time, median over draws.
  double cpu_ratio = 0.0;
};

struct ComparePassResult {
  std::string scenario;
  std::vector<double> class_sizes_mm;
  int draws = 0;
  std::uint64_t seed = 0;
  std::vector<VariantComparison> variants;
};

}  // namespace sampleline::twin
