#pragma once

// The boundary between the plant model and whatever resolves a cutter crossing the
// stream: the geometric model here (plant_models/stations/geometric_pass.h) or the Bullet particle
// stage (dem/). The plant describes the pass; the model says where the material went.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "plant_models/config.h"

namespace sampleline::plant {

enum class CutterKind { kVezinRotary, kPrimaryLinear };

/// Sector angle (rad) of a rotary cutter whose aperture A is the narrowest opening the
/// stream meets (issue 12 item 1: the width that decides what can enter, as the
/// theory-of-sampling rules use it). Between radial edges a sphere centred on the bisector
/// at radius r touches both edges when its radius is r sin(beta / 2): the opening at r is
/// 2 r sin(beta / 2), narrowest at the stream's inner edge r_in. Hence
/// beta = 2 asin(A / (2 r_in)). The one definition, for the vezin station (vezin.h), the
/// geometric model and the particle stage's cutter (dem/). NaN unless 0 < A < 2 r_in.
inline double SectorAngleRad(double aperture_m, double inner_radius_m) {
  if (!(aperture_m > 0.0) || !(aperture_m < 2.0 * inner_radius_m)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return 2.0 * std::asin(aperture_m / (2.0 * inner_radius_m));
}

/// Geometry of the cutter at the stream.
struct CutterGeometry {
  CutterKind kind = CutterKind::kVezinRotary;
  double aperture_m = 0.0;       // the narrowest opening the stream meets (see SectorAngleRad)
  double edge_angle_rad = 0.0;   // gamma: blade edge angle (the bevel of the lip tops)
  double inclination_rad = 0.0;  // alpha: the sample chute's inclination to the horizontal
  double blade_height_m = 0.0;   // the lips' (and the throat's) height below the knife edges
  /// Rotary only: the radius of the stream's centre (its inner edge plus half its depth).
  /// The path coordinate (MotionSample) is arc length at this radius, where the stream's
  /// width is measured.
  double centre_radius_m = 0.0;
  /// Rotary only: the radius of the stream's inner edge, where the opening is the aperture:
  /// the vezin's effective cutting radius (config.h).
  double inner_radius_m = 0.0;
  /// Width of each lip's bevelled top (the blade top), from the knife edge outward.
  double lip_width_m = 0.0;
  /// True when the cutter edges are radial (rotary) or parallel (linear): every part of
  /// the stream gets the same chance.
  bool edges_correct = true;

  /// Rotary cutter: the sector's opening angle (SectorAngleRad at the inner radius).
  double sector_angle_rad() const { return SectorAngleRad(aperture_m, inner_radius_m); }
  /// Opening between the knife edges for a sphere centred at `radius_m` from the rotor axis
  /// (rotary: A r / r_in, the edges open outward); linear: the aperture everywhere.
  double OpeningAt(double radius_m) const {
    if (kind == CutterKind::kPrimaryLinear) return aperture_m;
    return aperture_m * radius_m / inner_radius_m;
  }
};

/// The cutter's motion through the pass window, as samples of its path coordinate
/// (m along the cutter path; arc length at the stream centre for the rotor,
/// CutterGeometry::centre_radius_m) and speed.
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
  /// The belt whose head pulley throws the stream (belt 2 for the vezin) as the line runs
  /// it at this pass: its speed and width. 0: not given (a lab or unit request), and a
  /// model that throws the stream off a pulley uses its own configured belt.
  double belt_speed_m_per_s = 0.0;
  double belt_width_m = 0.0;
  std::vector<StreamSegment> segments;
  /// The bed's make-up as it leaves the belt (issue 14 item 3), per segment:
  /// bed_layers_kg_per_s[i][k][j] is segment i's flow of class j from layer k of the pile's
  /// section (layer 0 on the belt; the segregation grid's layers, of equal area: their
  /// boundaries where the area below is k / layers of the section). Its sum over layers is
  /// the segment's flow, which alone carries the mass; this says where in the bed each
  /// class rides. Empty (or an empty entry): the bed is mixed.
  std::vector<std::vector<PerClass>> bed_layers_kg_per_s;

  /// The depth across the path; a missing depth falls back to the width.
  double depth_or_width_m() const { return depth_m > 0.0 ? depth_m : width_m; }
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

/// What a pass model holds when a cutter's cycle ends (the vezin parks), per class: what
/// drains now belongs to the ending cycle's sample or reject; what stays in the model
/// (resting on the blade tops of the parked cutter, the stream's part-particle remainder)
/// is carried over into the next cycle, reported, never charged silently.
/// Invariant: held before = sample + reject + carried.
struct CycleEndResult {
  PerClass sample_kg;
  PerClass reject_kg;
  PerClass carried_kg;
};

/// A model that resolves cutter passes. Implementations may keep state across passes
/// (material resting on blade tops); the plant calls Pass in time order, and EndCycle when
/// a cutter's cycle ends.
class CutterPassModel {
 public:
  virtual ~CutterPassModel() = default;
  virtual std::string name() const = 0;
  /// @throws std::invalid_argument on an inconsistent request.
  virtual CutterPassResult Pass(const CutterPassRequest& request) = 0;
  /// The cycle of `kind`'s cutter ends. A model that holds nothing between passes (the
  /// default) returns zeros for `class_count` classes.
  virtual CycleEndResult EndCycle(CutterKind /*kind*/, std::size_t class_count) {
    return {PerClass(class_count, 0.0), PerClass(class_count, 0.0), PerClass(class_count, 0.0)};
  }
};

}  // namespace sampleline::plant
