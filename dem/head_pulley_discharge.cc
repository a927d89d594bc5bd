#include "dem/head_pulley_discharge.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem/contact_law.h"

namespace sampleline::dem {

double BedSection::HeightAt(double y_m) const {
  const double ay = std::fabs(y_m);
  if (ay > half_width_m) return 0.0;
  // Linear from the peak to the edge (the edge height is 0 for a triangle).
  return edge_height_m + (peak_height_m - edge_height_m) * (1.0 - ay / half_width_m);
}

double BedSection::CentroidHeight() const {
  // Rectangle (edge height) plus triangle (the rest) over the same width.
  const double w2 = 2.0 * half_width_m;
  const double rect = w2 * edge_height_m;
  const double tri = 0.5 * w2 * (peak_height_m - edge_height_m);
  if (rect + tri <= 0.0) return 0.0;
  return (rect * 0.5 * edge_height_m +
          tri * (edge_height_m + (peak_height_m - edge_height_m) / 3.0)) /
         (rect + tri);
}

double BedSection::HeightBelowArea(double fraction) const {
  const double u = std::clamp(fraction, 0.0, 1.0);
  const double rect = 2.0 * half_width_m * edge_height_m;
  if (u * area_m2 <= rect && edge_height_m > 0.0) return u * area_m2 / (2.0 * half_width_m);
  // Above the edge height the section is a triangle whose area above z is
  // w (h - z)^2 / (h - e).
  const double rise = peak_height_m - edge_height_m;
  if (!(half_width_m > 0.0 && rise > 0.0)) return 0.0;
  const double z =
      peak_height_m - std::sqrt(std::max(0.0, (1.0 - u) * area_m2 * rise / half_width_m));
  return std::clamp(z, 0.0, peak_height_m);  // round-off at the ends
}

double BedSection::HalfChord(double z_m) const {
  if (z_m < 0.0 || z_m > peak_height_m) return 0.0;
  if (z_m <= edge_height_m) return half_width_m;
  return half_width_m * (peak_height_m - z_m) / (peak_height_m - edge_height_m);
}

HeadPulleyDischarge::HeadPulleyDischarge(const DischargeConfig& config,
                                         const plant::MaterialConfig& material,
                                         double drop_height_m)
    : config_(config),
      bulk_density_kg_per_m3_(material.bulk_density_kg_per_m3),
      tan_surcharge_(std::tan(material.repose_angle_rad)),
      drop_height_m_(drop_height_m) {
  if (!(config.belt_speed_m_per_s > 0.0 && config.pulley_radius_m > 0.0 &&
        config.belt_width_m > 0.0 && bulk_density_kg_per_m3_ > 0.0 && tan_surcharge_ > 0.0 &&
        drop_height_m >= 0.0)) {
    throw std::invalid_argument("head pulley discharge: belt speed " +
                                std::to_string(config.belt_speed_m_per_s) + " m/s, pulley radius " +
                                std::to_string(config.pulley_radius_m) + " m, belt width " +
                                std::to_string(config.belt_width_m) + " m, bulk density " +
                                std::to_string(bulk_density_kg_per_m3_) +
                                " kg/m3 and repose angle must be > 0, drop "
                                "height " +
                                std::to_string(drop_height_m) + " m >= 0");
  }
}

BedSection HeadPulleyDischarge::Bed(double mass_flow_kg_per_s) const {
  BedSection b;
  b.area_m2 =
      std::max(0.0, mass_flow_kg_per_s) / (bulk_density_kg_per_m3_ * config_.belt_speed_m_per_s);
  const double half_belt = 0.5 * config_.belt_width_m;
  const double w = std::sqrt(b.area_m2 / tan_surcharge_);
  if (w <= half_belt) {
    b.half_width_m = w;
    b.peak_height_m = w * tan_surcharge_;
  } else {
    // Fills the belt: a trapezoid of the belt's width.
    b.half_width_m = half_belt;
    b.edge_height_m = (b.area_m2 - half_belt * half_belt * tan_surcharge_) / config_.belt_width_m;
    b.peak_height_m = b.edge_height_m + half_belt * tan_surcharge_;
  }
  return b;
}

double HeadPulleyDischarge::ReleaseAngle(double zeta_m) const {
  const double omega = config_.belt_speed_m_per_s / config_.pulley_radius_m;
  const double c = omega * omega * (config_.pulley_radius_m + zeta_m) / kGravityMPerS2;
  return c >= 1.0 ? 0.0 : std::acos(c);
}

DischargePoint HeadPulleyDischarge::Trajectory(double zeta_m, double y_m) const {
  const double g = kGravityMPerS2;
  const double omega = config_.belt_speed_m_per_s / config_.pulley_radius_m;
  const double rho = config_.pulley_radius_m + zeta_m;
  DischargePoint p;
  p.release_angle_rad = ReleaseAngle(zeta_m);
  p.release_speed_m_per_s = omega * rho;
  const double th = p.release_angle_rad;
  const double x0 = rho * std::sin(th);
  const double z0 = rho * std::cos(th);
  const double vx = p.release_speed_m_per_s * std::cos(th);
  const double vz0 = -p.release_speed_m_per_s * std::sin(th);
  // z0 + vz0 t - g t^2 / 2 = -H: the positive root.
  const double fall = z0 + drop_height_m_;
  p.flight_s = (vz0 + std::sqrt(vz0 * vz0 + 2.0 * g * fall)) / g;
  p.x_m = x0 + vx * p.flight_s;
  p.y_m = y_m;
  p.vx_m_per_s = vx;
  p.vy_m_per_s = 0.0;
  p.vz_m_per_s = vz0 - g * p.flight_s;
  return p;
}

DischargePoint HeadPulleyDischarge::Draw(double mass_flow_kg_per_s, double radius_m,
                                         std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const BedSection b = Bed(mass_flow_kg_per_s);
  // Uniform by area: y by rejection against the section's height profile, then zeta
  // uniform over the thickness there, kept a radius off the belt and off the surface.
  double y = 0.0;
  for (int attempt = 0; attempt < 64; ++attempt) {
    y = (2.0 * unit(rng) - 1.0) * b.half_width_m;
    if (b.peak_height_m <= 0.0 || unit(rng) * b.peak_height_m <= b.HeightAt(y)) break;
  }
  const double h = b.HeightAt(y);
  const double zeta = radius_m + unit(rng) * std::max(0.0, h - 2.0 * radius_m);
  return Trajectory(zeta, y);
}

DischargePoint HeadPulleyDischarge::DrawInBand(double mass_flow_kg_per_s, double radius_m,
                                               double below, double above,
                                               std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const BedSection b = Bed(mass_flow_kg_per_s);
  // Uniform by area in the band: the area fraction below the point uniform in the band
  // gives its height, then its place across the chord there.
  const double z = b.HeightBelowArea(below + unit(rng) * (above - below));
  const double y = (2.0 * unit(rng) - 1.0) * b.HalfChord(z);
  const double h = b.HeightAt(y);
  const double zeta =
      radius_m + (h > 0.0 ? std::min(1.0, z / h) : 0.0) * std::max(0.0, h - 2.0 * radius_m);
  return Trajectory(zeta, y);
}

double HeadPulleyDischarge::CentreX(double mass_flow_kg_per_s) const {
  return Trajectory(Bed(mass_flow_kg_per_s).CentroidHeight(), 0.0).x_m;
}

}  // namespace sampleline::dem
