#pragma once

// The stream as it leaves belt 2 (issue 12 item 3): particles thrown off the head pulley,
// in ballistic flight to the cutter.
//
// Bed: the belt carries the feed as a bed moving rigidly with it, its cross-section the
// flow's volume per metre of belt, A = Q / (rho_bulk v), heaped on the flat belt at the
// material's angle of repose (the surcharge angle; CEMA takes it 5-15 deg under the repose
// angle for a moving belt: assumed equal here, which makes the bed as thick as it can be):
// a triangle of half-width w = sqrt(A / tan phi), clipped to a trapezoid at the belt's
// width. A particle's place in the cross-section is uniform by area, its centre at least
// its radius above the belt: over the whole section when the bed is mixed, within its
// layer's band when the stream carries the bed's layering (issue 14 item 3: the pile's
// segregated layers, coarse on top, from the segregation model).
// Discharge: on the pulley (radius R, angular speed omega = v / R, the bed rotating rigidly
// with it) a particle at radius rho = R + zeta from the axis, angle theta past the top,
// needs the centripetal force m omega^2 rho; the normal force m (g cos theta - omega^2 rho)
// vanishes, and it leaves, at cos theta = omega^2 rho / g (at the top, theta = 0, when
// omega^2 rho >= g), with speed omega rho along the tangent. Particles higher in the bed
// (larger rho) leave earlier and faster: what is on top flies farther. Adhesion to the bed
// and the feed chute's walls are not modelled (the trajectories pass through the chute).
// Flight: a parabola from the release point to the knife-edge plane, `drop_height_m` below
// the pulley's axis.
//
// Frames: belt frame x along the belt's travel (from the pulley's axis), y across it, z up
// (from the axis). The cutter frame's path coordinate s and offset q (stream_generator.h)
// are x and y turned by DischargeConfig::belt_heading_rad, the footprint's centre (the
// trajectory of the bed's centroid) on the plant's stream centre.

#include <random>

#include "dem/dem_config.h"
#include "plant_models/config.h"

namespace sampleline::dem {

struct BedSection {
  double area_m2 = 0.0;
  double half_width_m = 0.0;   // of the bed on the belt
  double edge_height_m = 0.0;  // > 0 when the bed fills the belt's width (trapezoid)
  double peak_height_m = 0.0;  // on the centreline
  /// Bed thickness at lateral offset y (m).
  double HeightAt(double y_m) const;
  /// Height of the section's centroid above the belt (m).
  double CentroidHeight() const;
  /// Height below which the section holds `fraction` (0..1) of its area (m): the bed's
  /// layer boundaries (the segregation grid's layers hold equal areas of the section).
  double HeightBelowArea(double fraction) const;
  /// Half the section's width at height z above the belt (m).
  double HalfChord(double z_m) const;
};

/// Where a particle crosses the knife-edge plane, in the belt frame.
struct DischargePoint {
  double x_m = 0.0;  // along the belt, from the pulley axis
  double y_m = 0.0;  // across the belt
  double vx_m_per_s = 0.0;
  double vy_m_per_s = 0.0;
  double vz_m_per_s = 0.0;         // < 0: falling
  double release_angle_rad = 0.0;  // theta past the top
  double release_speed_m_per_s = 0.0;
  double flight_s = 0.0;  // release to the knife plane
};

class HeadPulleyDischarge {
 public:
  /// @throws std::invalid_argument on a non-positive belt speed, pulley radius, belt width
  ///         or bulk density, or a negative drop height.
  HeadPulleyDischarge(const DischargeConfig& config, const plant::MaterialConfig& material,
                      double drop_height_m);

  BedSection Bed(double mass_flow_kg_per_s) const;
  /// Release angle past the top for a particle `zeta_m` above the belt (rad).
  double ReleaseAngle(double zeta_m) const;
  /// The trajectory of a particle at height zeta (its centre) and lateral offset y in the
  /// bed, to the knife plane.
  DischargePoint Trajectory(double zeta_m, double y_m) const;
  /// A particle of radius r drawn uniformly over the bed's cross-section, on its way to the
  /// knife plane. A bed thinner than the particle carries it with its centre r up.
  DischargePoint Draw(double mass_flow_kg_per_s, double radius_m, std::mt19937_64& rng) const;
  /// The same, drawn uniformly by area within the band of the section between the area
  /// fractions `below` and `above` (0 <= below < above <= 1, from the belt up): a particle
  /// of a bed layer (issue 14 item 3). The height z so drawn is mapped as in Draw,
  /// zeta = r + (z / h(y)) max(0, h(y) - 2 r), so the band [0, 1] is Draw's distribution.
  DischargePoint DrawInBand(double mass_flow_kg_per_s, double radius_m, double below, double above,
                            std::mt19937_64& rng) const;
  /// The footprint's centre along the belt (m): where the bed's centroid lands.
  double CentreX(double mass_flow_kg_per_s) const;

  const DischargeConfig& config() const { return config_; }

 private:
  DischargeConfig config_;
  double bulk_density_kg_per_m3_ = 0.0;
  double tan_surcharge_ = 0.0;
  double drop_height_m_ = 0.0;
};

}  // namespace sampleline::dem
