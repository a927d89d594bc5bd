#include "dem/hertz_mindlin_contact_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/impulse_contact_law.h"

namespace sampleline::dem {

double HertzMindlinContactLaw::EffectiveModulus(const ContactSide& a, const ContactSide& b) const {
  const double nu2 = material_.poisson_ratio * material_.poisson_ratio;
  const auto young = [&](const ContactSide& s) {
    return IsWall(s.kind) ? material_.young_boundary_pa : material_.young_particle_pa;
  };
  return 1.0 / ((1.0 - nu2) / young(a) + (1.0 - nu2) / young(b));
}

BulletContactParams HertzMindlinContactLaw::SolverParams(const ContactRecord& contact) const {
  const ContactSide& a = contact.a;
  const ContactSide& b = contact.b;
  BulletContactParams p;
  p.friction = PairFriction(material_, a.kind, b.kind);
  const double r_eff = Reduced(a.radius_m, b.radius_m);
  const double m_eff = Reduced(a.mass_kg, b.mass_kg);
  p.rolling_friction_m = material_.rolling_friction * r_eff * knobs_.rolling_scale;
  p.restitution = 0.0;  // the dashpot dissipates; no impulse on top
  p.soft = true;
  const double overlap = std::max(0.0, -contact.gap_m);
  const double e_star = EffectiveModulus(a, b);
  const double root = std::sqrt(r_eff * overlap);
  p.stiffness_n_per_m = 4.0 / 3.0 * e_star * root;
  const double ln_e = std::log(std::max(material_.restitution, 1e-6));
  const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  const double s_n = 2.0 * e_star * root;
  p.damping_n_s_per_m = 2.0 * std::sqrt(5.0 / 6.0) * std::fabs(beta) * std::sqrt(s_n * m_eff);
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
  const double e_star = EffectiveModulus(a, b);
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
}

double HertzMindlinContactLaw::MaxTimeStep(const ContactSide& a, const ContactSide& b) const {
  return HertzContactTime(a, b, knobs_.reference_impact_speed_m_per_s) / kStepsPerContact;
}

}  // namespace sampleline::dem
