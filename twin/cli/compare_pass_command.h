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

#include "plant_models/config.h"
#include "plant_models/cutter_pass.h"
#include "scenarios/scenario.h"
#include "twin/cli/command.h"
#include "twin/cli/compare_pass_result.h"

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

/// Adds `compare-pass` to `app`; it runs ComparePassCommand.
Command AddComparePassCommand(CLI::App& app);

}  // namespace sampleline::twin
