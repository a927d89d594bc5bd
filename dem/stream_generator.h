#pragma once

// Turns the plant's per-class mass flow over a pass window into particles.
//
// Real particles (issue 12 item 2). For class j the window carries M_j = integral of the
// flow over [window_start, window_end]; with R_j, the part of a particle the previous pass
// of this cutter left over, the stream holds N_j = floor((M_j + R_j) / (k m_j)) whole
// particles (m_j: one sphere's mass), possibly none, and the new remainder
// R'_j = M_j + R_j - N_j k m_j (0 <= R'_j < k m_j) is carried to the next pass: the mass is
// exact over passes and every sphere weighs what a sphere of its class weighs. k is the
// slice multiplicity, stream depth / simulated slice depth: 1 (every particle simulated)
// unless a slice of the stream stands for all of it (the primary cutter's 300 mm deep
// stream), then each simulated sphere stands for k of the same mass. Given the counts, the
// crossing times are drawn with density proportional to the flow (the order statistics of
// a stream of independent arrivals); positions are uniform over the stream footprint (path
// coordinate across the stream width, offset across the path within the slice).

#include <cstdint>
#include <vector>

#include "plant_models/cutter_pass.h"
#include "twin/kernel/random.h"

namespace sampleline::dem {

struct StreamParticle {
  std::int64_t id = 0;
  int class_index = 0;
  double cross_time_s = 0.0;  // when its centre would cross the knife-edge plane
  double s_m = 0.0;           // path coordinate
  double q_m = 0.0;           // offset across the path (radial for the rotor)
};

struct GeneratedStream {
  std::vector<StreamParticle> particles;  // by cross time
  plant::PerClass fed_kg;                 // M_j
  std::vector<std::int64_t> count;        // N_j
  plant::PerClass remainder_kg;           // R'_j, carried to the next pass
  double slice_depth_m = 0.0;
  double multiplicity = 1.0;  // k: plant spheres per simulated sphere
};

/// Mass of one sphere of each class (kg).
std::vector<double> ParticleMasses(const plant::MaterialConfig& material);

/// Slice actually simulated (m): slice_depth_m clamped to the stream depth, 0 = all of it.
double SliceDepth(const plant::StreamDescription& stream, double slice_depth_m);

/// @param slice_depth_m depth simulated across the path (clamped to the stream depth).
/// @param carried_kg R_j, the remainders the previous pass left (empty: none).
/// @param first_id ids continue from here (ids are unique within a model).
/// @throws std::invalid_argument on an inconsistent stream (flow sizes, negative flows,
///         remainders of the wrong size or out of [0, k m_j)).
GeneratedStream GenerateStream(const plant::CutterPassRequest& request, double slice_depth_m,
                               const plant::PerClass& carried_kg, std::int64_t first_id,
                               kernel::RandomEngine& rng);

}  // namespace sampleline::dem
