#pragma once

// The boundary between the plant model and whatever resolves a cutter crossing the
// stream: the geometric model here (plant_models/geometric_pass.h) or the Bullet particle
// stage (dem/). The plant describes the pass; the model says where the material went.

#include <cstdint>
#include <string>
#include <vector>

#include "plant_models/config.h"

namespace sampleline::plant {

enum class CutterKind { kVezinRotary, kPrimaryLinear };

/// Opening angle (rad) of a rotary cutter's radial sector: its aperture at the cutting
/// radius over that radius. The one definition, for the vezin station (vezin.h) and the
/// particle stage's cutter (dem/).
inline double SectorAngleRad(double aperture_m, double cutting_radius_m) {
  return aperture_m / cutting_radius_m;
}

/// Geometry of the cutter at the stream.
struct CutterGeometry {
  CutterKind kind = CutterKind::kVezinRotary;
  double aperture_m = 0.0;       // opening width along the path, where it meets the stream
  double edge_angle_rad = 0.0;   // gamma: blade edge angle
  double inclination_rad = 0.0;  // alpha: cutter inclination to the horizontal
  double blade_height_m = 0.0;
  double cutting_radius_m = 0.0;  // rotary cutter only: radius of the stream centre
  /// True when the cutter edges are radial (rotary) or parallel (linear): every part of
  /// the stream gets the same chance.
  bool edges_correct = true;

  /// Rotary cutter: the sector's opening angle (SectorAngleRad).
  double sector_angle_rad() const { return SectorAngleRad(aperture_m, cutting_radius_m); }
};

/// The cutter's motion through the pass window, as samples of its path coordinate
/// (m along the cutter path; arc length at the cutting radius for the rotor) and speed.
/// The path coordinate of the aperture's leading edge is `position_m`; the trailing edge
/// is at position_m - aperture_m. Samples are dense enough to interpolate linearly.
struct MotionSample {
  double t_s = 0.0;
  double position_m = 0.0;
  double speed_m_per_s = 0.0;
};

/// The falling stream over the window: a piecewise-constant per-class mass flow.
struct StreamSegment {
  double t0_s = 0.0;
  double t1_s = 0.0;
  PerClass flow_kg_per_s;  // per class
};

struct StreamDescription {
  /// The stream occupies [start_m, start_m + width_m] of the cutter path coordinate, with
  /// its mass spread uniformly across that width.
  double start_m = 0.0;
  double width_m = 0.0;
  /// Length of the stream footprint across the path (along the cutter's slot); the pass
  /// model may use it to size a representative slice.
  double depth_m = 0.0;
  double drop_height_m = 0.3;  // free fall from the feed chute to the cutter lip
  std::vector<StreamSegment> segments;
};

struct CutterPassRequest {
  int cycle = 0;
  int increment = 0;            // index of this pass within its cycle (0-based)
  std::uint64_t seed = 0;       // for stochastic pass models; derived from the run seed
  double window_start_s = 0.0;  // leading edge enters the stream
  double window_end_s = 0.0;    // trailing edge leaves the stream
  CutterGeometry geometry;
  std::vector<MotionSample> motion;
  StreamDescription stream;
  MaterialConfig material;
};

/// Where the pass's material went, per class. Invariant, per class:
///   fed = sample + reject + resting_delta + in_flight_delta
/// where fed is the stream mass that fell during the window (the integral of the
/// segments) and the deltas are the change of the model's retained material.
struct CutterPassResult {
  PerClass fed_kg;
  PerClass sample_kg;
  PerClass reject_kg;
  /// Mass held on the cutter (blade tops) after this pass, and still falling, in total.
  PerClass resting_kg;
  PerClass in_flight_kg;
  /// Particle counts where the model resolves particles (empty otherwise).
  std::vector<std::int64_t> sample_count;
  std::vector<std::int64_t> reject_count;
  std::string model;  // "geometric" or "dem"
  double wall_seconds = 0.0;
};

/// A model that resolves cutter passes. Implementations may keep state across passes
/// (material resting on blade tops); the plant calls Pass in time order.
class CutterPassModel {
 public:
  virtual ~CutterPassModel() = default;
  virtual std::string name() const = 0;
  /// @throws std::invalid_argument on an inconsistent request.
  virtual CutterPassResult Pass(const CutterPassRequest& request) = 0;
};

}  // namespace sampleline::plant
