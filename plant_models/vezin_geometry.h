#pragma once

// The vezin cutter's geometry as the configuration gives it (docs/plant_model.md, "Vezin
// sampler"): the
// sector, the stream it crosses and the angles at which a pass opens and closes. The rotor
// (stations/vezin.h), the timing checks and the pass models all read it from here, with the
// rotor's dynamics (RotorDynamics: its inertia, drag, drive and brake).
//
// The cutter is a radial sector of angle beta = 2 asin(A / (2 r_e)) (SectorAngleRad: the
// aperture A is the narrowest opening the stream meets, at its inner edge, which lies at
// the effective cutting radius r_e, config.h) whose leading edge is at the rotor angle
// theta; it turns in +theta. The stream spans r_e .. r_e + depth radially; it falls at the
// stream angle with a footprint of width w along the cutter path at its centre
// r_c = r_e + depth / 2, i.e. the angles [theta_s - w / 2r_c, theta_s + w / 2r_c]. Each
// lip's top reaches atan(l / r_e) beyond its knife edge (l the lip width).

#include <cmath>

#include "plant_models/config.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::plant {

struct VezinGeometry {
  double cutting_radius_m = 0.0971;  // effective: the stream's inner edge (config.h)
  double aperture_m = 0.06;          // at the inner edge (FromConfig)
  double stream_angle_rad = 0.0;
  double stream_width_m = 0.04;
  double stream_depth_m = 0.04;
  double lip_width_m = 0.008;
  double park_angle_rad = 3.14159;

  /// aperture_m is the narrowest opening the stream meets, at its inner edge
  /// (VezinOpeningAtM there), whichever radius the configuration states the aperture at.
  static VezinGeometry FromConfig(const VezinConfig& config);
  /// The stream's inner edge, where the opening is narrowest (cutter_pass.h): the
  /// effective cutting radius itself.
  double inner_radius_m() const { return cutting_radius_m; }
  /// The stream's centre, where its width along the path is measured.
  double centre_radius_m() const { return cutting_radius_m + 0.5 * stream_depth_m; }
  double sector_rad() const { return SectorAngleRad(aperture_m, inner_radius_m()); }
  double stream_half_rad() const { return 0.5 * stream_width_m / centre_radius_m(); }
  /// Angle by which a lip's top reaches beyond its knife edge where the stream meets it
  /// first: the lip is w wide, so widest in angle at the stream's inner edge.
  double lip_rad() const { return std::atan2(lip_width_m, inner_radius_m()); }
  /// Leading-edge angle at which the leading lip's outer edge meets the stream (the pass
  /// window opens: the lips are loaded whenever they are under the stream).
  double enter_angle_rad() const { return stream_angle_rad - stream_half_rad() - lip_rad(); }
  /// Leading-edge angle at which the trailing lip's outer edge leaves the stream.
  double leave_angle_rad() const {
    return stream_angle_rad + stream_half_rad() + sector_rad() + lip_rad();
  }
  /// The sector's share of the pass window, sector / (leave - enter angle): what a pass takes
  /// of a stream that falls evenly while its window is open (expected_counts.h).
  double sector_share_of_window() const {
    return sector_rad() / (leave_angle_rad() - enter_angle_rad());
  }
  /// Fraction of the stream width the sector covers with its leading edge at `theta`.
  double StreamCoverage(double theta_rad) const;
};

// ---- Where the aperture and the speed are stated (VezinConfig::aperture_at, cutter_speed_at)
// The stream spans the effective cutting radius r_i .. r_o = r_i + stream depth. With radial
// edges the opening and the speed both grow in proportion to the radius, so a figure stated
// at a radius r_ref gives the whole cutter: opening A r / r_A, speed V r / r_V, rotor V / r_V,
// sector 2 asin(A / (2 r_A)).

/// The radius (m) that `at` names: the stream's inner edge, centre or outer edge, or
/// `radius_m` itself (StreamRadius::kRadius).
double StreamRadiusM(const VezinConfig& config, StreamRadius at, double radius_m);
/// The stream's outer edge, r_i + stream depth (m): the fastest point the cutter meets and
/// its widest opening there.
double StreamOuterRadiusM(const VezinConfig& config);
/// Where the configuration states the aperture and where the cutter speed (m).
double ApertureRadiusM(const VezinConfig& config);
double CutterSpeedRadiusM(const VezinConfig& config);
/// The cutter's opening at `radius_m` (m): A r / r_A (exactly A at r_A).
double VezinOpeningAtM(const VezinConfig& config, double radius_m);
/// The cutter's speed at `radius_m` (m/s): V r / r_V (exactly V at r_V).
double VezinSpeedAtMPerS(const VezinConfig& config, double radius_m);

/// The vezin's cutter as the pass models see it (one builder for both).
CutterGeometry VezinCutterGeometry(const VezinConfig& config);

/// Volume the cutter holds during one pass before it overflows (m3): the sector between the
/// stream's inner and outer edges, as deep as its blade (assumed: the cutter as deep as its
/// blade over the stream's footprint). The radial edges open in proportion to the radius, so
/// that is the opening at the stream's centre x blade height x stream depth:
/// 0.06 x 117.1 / 97.1 = 72.4 mm x 0.05 x 0.04 m = 0.145 L by default. Derived, not a key,
/// so that a wider or taller cutter is checked on its own volume (issues 26 and 30).
double VezinCutterCapacityM3(const VezinConfig& config);

/// Wraps an angle into [0, 2 pi).
double WrapAngle(double rad);

struct RotorDynamics {
  double inertia_kg_m2 = 0.5;
  double drag_n_m_s = 0.5;
  double full_drive_n_m = 0.0;   // steady speed = full_drive / drag = target speed
  double creep_drive_n_m = 0.0;  // after the stop command
  double brake_n_m = 20.0;
  double target_rad_per_s = 0.0;

  /// @throws std::invalid_argument on a non-positive inertia, drag, radius or speed.
  static RotorDynamics FromConfig(const VezinConfig& config);
  double time_constant_s() const { return inertia_kg_m2 / drag_n_m_s; }
};

}  // namespace sampleline::plant
