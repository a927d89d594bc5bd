#pragma once

// Cutter geometry built from the plant's parameters, and its kinematic motion.
//
// Frame: z up, the knife edges of both lips lie in the plane z = 0, the lips reach down to
// z = -H (blade height). Rotary (vezin): the rotor axis is the z axis; in the cutter frame
// the leading knife edge lies on the ray at angle 0 and the trailing one on the ray at
// -beta (radial edges: every part of the stream gets the same chance); the cutter turns by
// theta = s / r_c for a path coordinate s (arc length at the stream centre r_c,
// CutterGeometry::centre_radius_m; the lips are centred there).
//
// The aperture A is the narrowest opening the stream meets (issue 12 item 1: the width
// that decides what can enter, as the theory-of-sampling rules use it). Between radial
// edges the opening grows with the radius: a sphere centred at radius r on the sector's
// bisector touches both edges when its radius is r sin(beta / 2), so the opening at r is
// 2 r sin(beta / 2), narrowest at the stream's inner edge r_in = r_c - (stream depth) / 2,
// the vezin's effective cutting radius (plant_models/config.h). Hence
// beta = 2 asin(A / (2 r_in)), and the edges open outward from there to A r / r_in.
// (Before: beta = A / r_c, the arc at the stream centre, which left the stream's inner
// part an opening narrower than A.) Linear: parallel edges, A everywhere. Linear
// (primary): the knife edges are parallel to y, the leading one at x = 0 and the trailing one at x
// = -A; the cutter translates by x = s.
//
// Each lip is a straight prism along its knife edge whose cross-section has the knife edge
// as its top corner, a vertical inner wall (facing the aperture) down to -H, and a top
// bevelled away from the aperture at the edge angle gamma over the lip width w (the blade
// top, loaded whenever it is under the stream). Below the aperture, between the inner
// walls, is the throat; below the throat the sample chute, a floor plate inclined at alpha
// along the slot (BuildChute). A particle whose centre passes below the lip bottom inside
// the throat is in the chute: it is sample once it leaves the resolved chute (below
// chute_exit_z_m, or out of the throat's footprint: the chute's walls carry it on), and it
// may come to rest on a floor flatter than its rolling or sliding angle. Below z = -H
// anywhere else it is reject.

#include <array>
#include <vector>

#include "LinearMath/btTransform.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::dem {

/// Linear interpolation of the plant's motion samples, extrapolated at constant speed.
class MotionPath {
 public:
  /// @throws std::invalid_argument if empty or times do not increase.
  explicit MotionPath(const std::vector<plant::MotionSample>& samples);
  double Position(double t_s) const;
  double Speed(double t_s) const;

 private:
  std::vector<plant::MotionSample> samples_;
};

class CutterModel {
 public:
  /// `slot_half_length_m`: half the lips' length along the slot (simulated half depth +
  /// margin). The width of the bevelled tops is the geometry's (geometry.lip_width_m, the
  /// one source: `vezin.lip_width_mm` for the vezin). Rotary: the sector is
  /// geometry.sector_angle_rad().
  /// @throws std::invalid_argument on a geometry that cannot be built (a lip width <= 0
  /// included).
  CutterModel(const plant::CutterGeometry& geometry, double slot_half_length_m);

  plant::CutterKind kind() const { return geometry_.kind; }
  double blade_height_m() const { return geometry_.blade_height_m; }
  /// The geometry it was built from.
  const plant::CutterGeometry& geometry() const { return geometry_; }
  /// Half the lips' length along the slot (the constructor's slot_half_length_m).
  double half_length_m() const { return half_length_m_; }
  /// Corner points of the two lips (0: leading, 1: trailing) in the cutter frame.
  const std::array<std::vector<btVector3>, 2>& lips() const { return lips_; }
  /// Pose of the cutter frame in the world at path coordinate s.
  btTransform Pose(double s_m) const;
  /// Velocity of the cutter frame at path speed v: of its origin (m/s) and angular (rad/s).
  void FrameVelocity(double v_m_per_s, btVector3* linear, btVector3* angular) const;
  /// Velocity of the cutter at a world point, at path speed v.
  btVector3 VelocityAt(const btVector3& world_point, double s_m, double v_m_per_s) const;
  /// True if a cutter-frame point lies in the throat's footprint (between the inner walls,
  /// within the lips' length).
  bool InThroat(const btVector3& local) const;
  /// Opening between the knife edges for a sphere centred at `offset_m` across the path
  /// from the stream centre (rotary: radial offset from r_c): A for parallel edges,
  /// 2 (r_c + offset) sin(beta / 2) for radial ones.
  double OpeningAt(double offset_m) const;
  /// Rotary: the sector angle beta (rad); linear: 0.
  double sector_rad() const { return beta_rad_; }
  /// Corner points of the sample chute's floor plate (cutter frame).
  const std::vector<btVector3>& chute() const { return chute_; }
  /// Below this height a particle that entered the throat has left the resolved chute.
  double chute_exit_z_m() const { return chute_exit_z_m_; }
  /// World point of the stream at path coordinate s, offset q across the path (radial for
  /// the rotor), height z.
  btVector3 StreamPoint(double s_m, double q_m, double z_m) const;

 private:
  plant::CutterGeometry geometry_;
  double half_length_m_;
  double beta_rad_ = 0.0;  // rotary: sector angle of the aperture
  std::array<std::vector<btVector3>, 2> lips_;
  std::vector<btVector3> chute_;
  double chute_exit_z_m_ = 0.0;

  void BuildChute(double lip_width_m);
};

}  // namespace sampleline::dem
