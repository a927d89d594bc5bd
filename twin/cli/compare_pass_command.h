#pragma once

// `sampleline compare-pass` (issue 13, docs/dem.md "Bullet and LIGGGHTS, pass for pass"):
// the same cutter passes in both engines, with repeated draws of the stream, compared per
// size class with 95 % intervals and a test of agreement.
//
// A pass is the plant's vezin crossing its falling stream at constant speed (the scenario's
// cutter, stream and material; the stream's flow as the vezin feed gives it). The set: the
// reference pass of the scenario, and around it the study's levels A = D, 2D (4D is the
// reference's 60 mm), edge angle 20 deg (70 is the reference's), speed 105 cm/s (45 is the
// reference's). Draw i has seed ReplicateSeed(seed, i); both engines get the same request,
// so the same particles (stream_generator.h). Every pass starts on a clean cutter. With
// --primary, the set is the one primary cutter pass (PrimaryRequest) instead.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dem/pass_leftovers.h"
#include "plant_models/config.h"
#include "plant_models/cutter_pass.h"
#include "plant_models/statistics.h"
#include "scenarios/scenario.h"

namespace sampleline::twin {

struct ComparePassOptions {
  std::string scenario = "scenarios/cds_original.yaml";
  std::vector<std::string> sets;  // --set KEY=VALUE on the scenario
  std::string out_dir = "results/compare_pass";
  int draws = 3;
  std::uint64_t seed = 1;
  /// The vezin feed: a 2.25 kg primary increment discharging over ~10.5 s (the README's
  /// run of cds_original: 0.21 kg/s).
  double flow_kg_per_s = 0.21;
  bool reference_only = false;
  /// LIGGGHTS ranks (1: one core each, as the wall-time ratio wants).
  int liggghts_ranks = 1;
  /// LIGGGHTS' slice (s, LiggghtsConfig::slice_s): how often particles enter and the state
  /// is written; longer slices mean fewer `run` commands, which several ranks pay for.
  double liggghts_slice_s = 1e-3;
  /// Instead of the vezin set: the primary cutter's pass across the whole feed stream (the
  /// study-scale pass; see PrimaryRequest), simulated slice dem.primary_slice_depth_m.
  bool primary = false;
  /// Keep each LIGGGHTS pass's folder (script, meshes, dump, log) under out_dir/liggghts.
  bool keep_liggghts_files = false;
};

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

/// The reference pass and the study's levels around it (see above).
std::vector<PassVariant> ComparePassVariants(const plant::LineConfig& line, bool reference_only);

/// The plant's vezin with the variant's aperture, edge angle and speed.
plant::VezinConfig VariantVezin(const plant::LineConfig& line, const PassVariant& v);

/// The vezin's pass with the variant's cutter at constant speed, timed as the line times it:
/// the window from the leading lip's outer edge meeting the stream (t = 1 s) to the trailing
/// lip's leaving it.
plant::CutterPassRequest VariantRequest(const plant::LineConfig& line, const PassVariant& v,
                                        double flow_kg_per_s, std::uint64_t seed);

/// The primary cutter's pass (linear, the plant's aperture and speed, constant speed) across
/// the feed's falling stream: the plant's total feed rate over feed.stream_width_m along the
/// path and as deep across it (assumed: the plant gives only the width), falling from the
/// vezin's drop height. The plant gives the primary cutter no blade geometry: its lips are
/// the vezin's (edge angle, blade height, lip width, chute inclination). Timed as the vezin's
/// pass: the window opens when the leading lip's outer edge meets the stream (leading knife
/// edge at the stream at t = 1 s) and closes when the trailing lip's leaves it.
plant::CutterPassRequest PrimaryRequest(const plant::LineConfig& line, std::uint64_t seed);

/// A correct cutter's share of what falls in the variant's window.
double IdealShare(const plant::LineConfig& line, const PassVariant& v);

/// Two-sided p-value of Welch's t-test (nullopt with fewer than 2 values on a side).
std::optional<double> WelchPValue(const std::vector<double>& a, const std::vector<double>& b);

/// Runs every variant and draw in both engines (Bullet on one thread, LIGGGHTS on one rank).
/// `note` is told what runs (progress). @throws what the engines throw.
ComparePassResult RunComparePass(const scenarios::Scenario& scenario,
                                 const ComparePassOptions& options,
                                 const std::function<void(const std::string&)>& note = {});

/// The command: loads the scenario, runs, writes compare_pass.{json,md,svg} under out_dir,
/// prints the table. Returns the exit status (0; bad input and failures throw).
int ComparePassCommand(const ComparePassOptions& options);

}  // namespace sampleline::twin
