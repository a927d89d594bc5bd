#include "plant_models/vezin_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sampleline::plant {

double WrapAngle(double rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  double w = std::fmod(rad, two_pi);
  if (w < 0.0) w += two_pi;
  return w;
}

double StreamRadiusM(const VezinConfig& config, StreamRadius at, double radius_m) {
  switch (at) {
    case StreamRadius::kInner:
      return config.cutting_radius_m;
    case StreamRadius::kCentre:
      return config.cutting_radius_m + 0.5 * config.stream_depth_m;
    case StreamRadius::kOuter:
      return StreamOuterRadiusM(config);
    case StreamRadius::kRadius:
      return radius_m;
  }
  throw std::logic_error("StreamRadiusM: unknown StreamRadius");
}

double StreamOuterRadiusM(const VezinConfig& config) {
  return config.cutting_radius_m + config.stream_depth_m;
}

double ApertureRadiusM(const VezinConfig& config) {
  return StreamRadiusM(config, config.aperture_at, config.aperture_radius_m);
}

double CutterSpeedRadiusM(const VezinConfig& config) {
  return StreamRadiusM(config, config.cutter_speed_at, config.cutter_speed_radius_m);
}

// r / r_ref first: exactly 1 at the reference, so the stated figure comes back unchanged.
double VezinOpeningAtM(const VezinConfig& config, double radius_m) {
  return config.aperture_m * (radius_m / ApertureRadiusM(config));
}

double VezinSpeedAtMPerS(const VezinConfig& config, double radius_m) {
  return config.cutter_speed_m_per_s * (radius_m / CutterSpeedRadiusM(config));
}

VezinGeometry VezinGeometry::FromConfig(const VezinConfig& config) {
  VezinGeometry g;
  g.cutting_radius_m = config.cutting_radius_m;
  g.aperture_m = VezinOpeningAtM(config, config.cutting_radius_m);
  g.stream_angle_rad = config.stream_angle_rad;
  g.stream_width_m = config.stream_width_m;
  g.stream_depth_m = config.stream_depth_m;
  g.lip_width_m = config.lip_width_m;
  g.park_angle_rad = config.park_angle_rad;
  return g;
}

CutterGeometry VezinCutterGeometry(const VezinConfig& config) {
  const VezinGeometry v = VezinGeometry::FromConfig(config);
  CutterGeometry g;
  g.kind = CutterKind::kVezinRotary;
  g.aperture_m = v.aperture_m;
  g.edge_angle_rad = config.edge_angle_rad;
  g.inclination_rad = config.inclination_rad;
  g.blade_height_m = config.blade_height_m;
  g.centre_radius_m = v.centre_radius_m();
  g.inner_radius_m = v.inner_radius_m();
  g.lip_width_m = config.lip_width_m;
  g.edges_correct = config.radial_edges;
  return g;
}

double VezinCutterCapacityM3(const VezinConfig& config) {
  const double centre_m = StreamRadiusM(config, StreamRadius::kCentre, 0.0);
  return VezinOpeningAtM(config, centre_m) * config.blade_height_m * config.stream_depth_m;
}

double VezinGeometry::StreamCoverage(double theta_rad) const {
  const double two_pi = 2.0 * std::numbers::pi;
  const double s0 = stream_angle_rad - stream_half_rad();
  const double s1 = stream_angle_rad + stream_half_rad();
  // Sector [theta - phi, theta], compared with the stream at every relevant turn.
  const double lead = s0 + WrapAngle(theta_rad - s0);
  double overlap = 0.0;
  for (int k = -1; k <= 1; ++k) {
    const double a1 = lead + k * two_pi;
    const double a0 = a1 - sector_rad();
    overlap += std::max(0.0, std::min(a1, s1) - std::max(a0, s0));
  }
  return std::min(1.0, overlap / (s1 - s0));
}

RotorDynamics RotorDynamics::FromConfig(const VezinConfig& config) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("vezin: " + what);
  };
  require(config.cutting_radius_m > 0.0, "cutting_radius must be > 0");
  require(config.cutter_speed_m_per_s > 0.0, "cutter_speed must be > 0");
  require(CutterSpeedRadiusM(config) > 0.0, "cutter_speed_radius must be > 0");
  require(config.rotor_inertia_kg_m2 > 0.0, "rotor_inertia must be > 0");
  require(config.rotor_drag_n_m_s > 0.0, "rotor_drag must be > 0");
  require(config.drive_torque_n_m >= 0.0, "drive_torque must be >= 0");
  require(config.creep_speed_fraction > 0.0 && config.creep_speed_fraction <= 1.0,
          "creep_speed_fraction must be in (0, 1]");
  require(config.brake_torque_n_m > 0.0, "brake_torque must be > 0");
  RotorDynamics d;
  d.inertia_kg_m2 = config.rotor_inertia_kg_m2;
  d.drag_n_m_s = config.rotor_drag_n_m_s;
  // The cutter speed Vmax is quoted at cutter_speed_at, by default the effective cutting
  // radius (the study: 45 cm/s at 0.097 m is 0.74 turns/s).
  d.target_rad_per_s = config.cutter_speed_m_per_s / CutterSpeedRadiusM(config);
  d.full_drive_n_m =
      config.drive_torque_n_m > 0.0 ? config.drive_torque_n_m : d.drag_n_m_s * d.target_rad_per_s;
  d.creep_drive_n_m = config.creep_speed_fraction * d.drag_n_m_s * d.target_rad_per_s;
  d.brake_n_m = config.brake_torque_n_m;
  return d;
}

}  // namespace sampleline::plant
