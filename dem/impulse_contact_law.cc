#include "dem/impulse_contact_law.h"

#include <algorithm>
#include <cmath>

namespace sampleline::dem {

BulletContactParams ImpulseContactLaw::SolverParams(const ContactRecord& contact) const {
  const ContactSide& a = contact.a;
  const ContactSide& b = contact.b;
  BulletContactParams p =
      TangentialAndRolling(material_, knobs_.rolling_scale, knobs_.friction_scale, a, b);
  const double r_eff = Reduced(a.radius_m, b.radius_m);
  const double m_eff = Reduced(a.mass_kg, b.mass_kg);
  p.restitution = std::clamp(material_.restitution * knobs_.restitution_scale, 0.0, 1.0);
  p.soft = knobs_.soft_contacts;
  const double e_star = EffectiveModulus(material_, a.kind, b.kind);
  const double v = knobs_.reference_impact_speed_m_per_s;
  const double delta_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  p.stiffness_n_per_m = m_eff * v * v / (delta_max * delta_max);
  p.damping_n_s_per_m =
      2.0 * DampingRatio(material_.restitution) * std::sqrt(m_eff * p.stiffness_n_per_m);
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
  return material_.adhesion_fraction * knobs_.adhesion_scale * mass * kGravityMPerS2;
}

}  // namespace sampleline::dem
