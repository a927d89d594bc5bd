#pragma once

// The soft contact law (issue 12 item 4): Hertz normal contact with the study's E and
// Poisson's ratio, the damping of the Hertz-Mindlin model as EDEM writes it, Coulomb
// friction, rolling resistance and the study's adhesion. Bullet's solver applies a contact
// point's stiffness k and damping c as an implicit spring-dashpot (ERP = dt k / (dt k + c),
// CFM = 1 / (dt k + c)); the law gives, at the point's current overlap delta,
//   k = 4/3 E* sqrt(R* delta)            (secant: k delta is the Hertz force),
//   c = 2 sqrt(5/6) |beta| sqrt(S_n m*)  with S_n = 2 E* sqrt(R* delta) and
//       beta = ln e / sqrt(ln^2 e + pi^2),
// so the normal force follows Hertz through the contact instead of one impulse per impact.
// Tangential: the Coulomb cap mu soft_friction_scale of the pair (Bullet's friction
// impulse; Mindlin's tangential spring is not modelled: the friction is rigid-plastic).
// Rolling: the lever arm mu_r R* soft_rolling_scale, as the impulse law's with the soft
// law's own scale (ContactKnobs: not calibrated yet, the impulse law's values). The time step must
// resolve the contact: MaxTimeStep gives the Hertz contact time at the reference impact speed over
// kStepsPerContact.

#include <string>

#include "dem/contact_law.h"
#include "dem/dem_config.h"

namespace sampleline::dem {

class HertzMindlinContactLaw final : public ContactLaw {
 public:
  HertzMindlinContactLaw(const DemMaterial& material, const ContactKnobs& knobs)
      : material_(material), knobs_(knobs) {}

  std::string name() const override { return "hertz_mindlin"; }
  BulletContactParams SolverParams(const ContactRecord& contact) const override;
  bool depends_on_overlap() const override { return true; }
  bool soft() const override { return true; }
  double AdhesionForce(const ContactRecord& contact) const override;
  double adhesion_range_m() const override { return material_.adhesion_distance_m; }
  double MaxTimeStep(const ContactSide& a, const ContactSide& b) const override;

  /// Duration of an elastic Hertz impact at approach speed v (s):
  /// 2.868 (m*^2 / (R* E*^2 v))^(1/5) (Johnson, Contact Mechanics, eq. 11.24).
  double HertzContactTime(const ContactSide& a, const ContactSide& b, double v) const;

  static constexpr double kStepsPerContact = 20.0;

 private:
  DemMaterial material_;
  ContactKnobs knobs_;
};

}  // namespace sampleline::dem
