#pragma once

// Where every particle of a LIGGGHTS pass went, from its dump (dump_reader.h), classified
// with the Bullet stage's classifier (CutterModel::InThroat; see liggghts_pass_model.h).

#include <cstdint>
#include <filesystem>
#include <vector>

#include "dem/cutter.h"
#include "dem/liggghts/entry_plan.h"
#include "dem/pass_leftovers.h"

namespace sampleline::dem::liggghts {

struct OutcomeInput {
  std::filesystem::path dump;
  const CutterModel* cutter = nullptr;
  std::vector<double> slice_position_m;  // cutter path coordinate at every slice boundary
  std::vector<int> class_of_pid;         // pid - 1 -> class
  std::vector<int> entry_slice_of_pid;   // pid - 1 -> slice it was created before
  std::vector<std::int64_t> id_of_pid;   // pid - 1 -> stream particle id (-1: held)
  std::size_t classes = 0;
  int steps_per_slice = 1;
  double t0_s = 0.0;
  double slice_s = 0.0;
  double lip_bottom_z_m = 0.0;
  /// A particle in the throat's footprint above this height is still in the sample chute
  /// (CutterModel::chute_exit_z_m less the largest radius, as the Bullet stage).
  double chute_exit_z_m = 0.0;
  double rest_speed_m_per_s = 0.0;
  int rest_slices = 1;
};

struct PassOutcome {
  std::vector<std::int64_t> sample_count;
  std::vector<std::int64_t> reject_count;
  std::vector<std::int64_t> flying_count;
  std::vector<HeldParticle> resting;  // cutter frame at the end
  /// Every particle in the domain at the last frame, resting or in flight (its place not
  /// set: PlaceLeftovers).
  std::vector<LeftParticle> left;
  std::int64_t frames = 0;
  std::int64_t particle_steps = 0;
  double end_s = 0.0;  // time of the last frame
};

/// @throws std::runtime_error on a malformed dump, or one that misses a particle that was
///         created or shows one with the wrong class.
PassOutcome ClassifyPass(const OutcomeInput& in);

}  // namespace sampleline::dem::liggghts
