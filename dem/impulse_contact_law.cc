#include "dem/impulse_contact_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sampleline::dem {
namespace {

double YoungOf(const DemMaterial& material, SurfaceKind kind) {
  return IsWall(kind) ? material.young_boundary_pa : material.young_particle_pa;
}

}  // namespace

BulletContactParams ImpulseContactLaw::SolverParams(const ContactRecord& contact) const {
  const ContactSide& a = contact.a;
  const ContactSide& b = contact.b;
  BulletContactParams p;
  p.friction = PairFriction(material_, a.kind, b.kind);
  const double r_eff = Reduced(a.radius_m, b.radius_m);
  const double m_eff = Reduced(a.mass_kg, b.mass_kg);
  p.rolling_friction_m = material_.rolling_friction * r_eff * knobs_.rolling_scale;
  p.restitution = std::clamp(material_.restitution * knobs_.restitution_scale, 0.0, 1.0);
  p.soft = knobs_.soft_contacts;
  const double nu2 = material_.poisson_ratio * material_.poisson_ratio;
  const double e_star =
      1.0 / ((1.0 - nu2) / YoungOf(material_, a.kind) + (1.0 - nu2) / YoungOf(material_, b.kind));
  const double v = knobs_.reference_impact_speed_m_per_s;
  const double delta_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  p.stiffness_n_per_m = m_eff * v * v / (delta_max * delta_max);
  const double ln_e = std::log(std::max(material_.restitution, 1e-6));
  const double zeta = -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
  p.damping_n_s_per_m = 2.0 * zeta * std::sqrt(m_eff * p.stiffness_n_per_m);
  return p;
}

double ImpulseContactLaw::AdhesionForce(const ContactRecord& contact) const {
  if (contact.gap_m >= material_.adhesion_distance_m) return 0.0;
  const ContactSide& a = contact.a;
  const ContactSide& b = contact.b;
  double mass = 0.0;
  if (!IsWall(a.kind) && !IsWall(b.kind)) {
    mass = std::min(a.mass_kg, b.mass_kg);
  } else {
    mass = IsWall(a.kind) ? b.mass_kg : a.mass_kg;
  }
  return material_.adhesion_fraction * mass * kGravityMPerS2;
}

}  // namespace sampleline::dem
