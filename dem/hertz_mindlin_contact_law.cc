#include "dem/hertz_mindlin_contact_law.h"

#include <algorithm>
#include <cmath>

#include "dem/impulse_contact_law.h"

namespace sampleline::dem {

BulletContactParams HertzMindlinContactLaw::SolverParams(const ContactRecord& contact) const {
  const double overlap = std::max(0.0, -contact.gap_m);
  const double e_star = EffectiveModulus(material_, contact.a.kind, contact.b.kind);
  const double root = std::sqrt(Reduced(contact.a.radius_m, contact.b.radius_m) * overlap);
  BulletContactParams p = TangentialAndRolling(material_, knobs_.soft_rolling_scale,
                                               knobs_.soft_friction_scale, contact.a, contact.b);
  p.soft = true;
  p.restitution = 0.0;  // the dashpot dissipates; no impulse on top
  p.stiffness_n_per_m = 4.0 / 3.0 * e_star * root;
  const double s_n = 2.0 * e_star * root;
  p.damping_n_s_per_m = 2.0 * std::sqrt(5.0 / 6.0) *
                        DampingRatio(material_.restitution * knobs_.soft_restitution_scale) *
                        std::sqrt(s_n * Reduced(contact.a.mass_kg, contact.b.mass_kg));
  return p;
}

double HertzMindlinContactLaw::AdhesionForce(const ContactRecord& contact) const {
  // The study's adhesion is the same whatever the normal law.
  return ImpulseContactLaw(material_, knobs_).AdhesionForce(contact);
}

double HertzMindlinContactLaw::HertzContactTime(const ContactSide& a, const ContactSide& b,
                                                double v) const {
  const double m_eff = Reduced(a.mass_kg, b.mass_kg);
  const double r_eff = Reduced(a.radius_m, b.radius_m);
  const double e_star = EffectiveModulus(material_, a.kind, b.kind);
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
}

double HertzMindlinContactLaw::MaxTimeStep(const ContactSide& a, const ContactSide& b) const {
  return HertzContactTime(a, b, knobs_.reference_impact_speed_m_per_s) / kStepsPerContact;
}

}  // namespace sampleline::dem
