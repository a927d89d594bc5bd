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
//
// Stream models (DemConfig::stream_model). Uniform footprint: positions as above, vertical
// free fall from the drop height. Head pulley (issue 12 item 3, the vezin's stream): each
// particle's crossing point and velocity come from its trajectory off belt 2's head pulley
// (head_pulley_discharge.h), drawn in the bed the flow at its crossing time makes (in
// its class's layer of the bed when the segment carries the bed's layering,
// StreamDescription::bed_layers_kg_per_s: coarse riding on top leave earlier and land
// farther; uniform over the section when it does not); the
// distribution inside the feed chute's outlet (the plant's stream footprint) follows from
// the belt speed, pulley radius, bed and drop height: along the belt the bed's thickness
// thrown off the pulley (top layers farther), across it the bed funnelled into the outlet.
// The whole stream is simulated (no slice).

#include <cstdint>
#include <vector>

#include "dem/dem_config.h"
#include "kernel/random.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::dem {

struct StreamParticle {
  std::int64_t id = 0;
  int class_index = 0;
  double cross_time_s = 0.0;  // when its centre would cross the knife-edge plane
  double s_m = 0.0;           // path coordinate
  double q_m = 0.0;           // offset across the path (radial for the rotor)
  /// Velocity as it crosses the knife plane (m/s): along the path, across it, up (< 0).
  double v_s_m_per_s = 0.0;
  double v_q_m_per_s = 0.0;
  double v_z_m_per_s = 0.0;
};

/// Where a stream particle is, and how fast, `height_m` above the knife plane on its way
/// down, and how long before its crossing (ballistic). A particle whose apex is lower is
/// put at its apex.
struct InjectionState {
  double s_m = 0.0;
  double q_m = 0.0;
  double z_m = 0.0;
  double v_s_m_per_s = 0.0;
  double v_q_m_per_s = 0.0;
  double v_z_m_per_s = 0.0;
  double lead_s = 0.0;
};
InjectionState StateAbove(const StreamParticle& particle, double height_m);

struct StreamOptions {
  StreamModel model = StreamModel::kUniformFootprint;
  DischargeConfig discharge;
  double restitution = 0.30;  // off the feed chute's walls (the study's e)
};

struct GeneratedStream {
  std::vector<StreamParticle> particles;  // by cross time
  plant::PerClass fed_kg;                 // M_j
  std::vector<std::int64_t> count;        // N_j
  plant::PerClass remainder_kg;           // R'_j, carried to the next pass
  double slice_depth_m = 0.0;
  double multiplicity = 1.0;  // k: plant spheres per simulated sphere
};

/// Slice actually simulated (m): slice_depth_m clamped to the stream depth, 0 = all of it.
double SliceDepth(const plant::StreamDescription& stream, double slice_depth_m);

/// @param slice_depth_m depth simulated across the path (clamped to the stream depth).
/// @param carried_kg R_j, the remainders the previous pass left (empty: none).
/// @param first_id ids continue from here (ids are unique within a model).
/// @throws std::invalid_argument on an inconsistent stream (flow sizes, negative flows,
///         remainders of the wrong size or out of [0, k m_j)).
/// @param options the stream model (the uniform footprint when omitted); the head pulley
///        applies to the vezin (rotary) cutter, and needs the whole stream simulated.
GeneratedStream GenerateStream(const plant::CutterPassRequest& request, double slice_depth_m,
                               const plant::PerClass& carried_kg, std::int64_t first_id,
                               kernel::RandomEngine& rng, const StreamOptions& options = {});

}  // namespace sampleline::dem
