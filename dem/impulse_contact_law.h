#pragma once

// The stage's first contact law: the study's parameters mapped onto Bullet's impulse
// contacts (docs/dem.md, "Contact mapping"). Normal: restitution e * restitution_scale per
// impact (or, with soft_contacts, Hertz linearised at a reference impact speed); tangential:
// the study's sliding friction per pair type; rolling: a lever arm mu_r R* rolling_scale;
// adhesion: a constant fraction of the lighter particle's weight inside the adhesive
// distance (the study).

#include <limits>
#include <string>

#include "dem/contact_law.h"
#include "dem/dem_config.h"

namespace sampleline::dem {

class ImpulseContactLaw final : public ContactLaw {
 public:
  ImpulseContactLaw(const DemMaterial& material, const ContactKnobs& knobs)
      : material_(material), knobs_(knobs) {}

  std::string name() const override { return "impulse"; }
  /// Independent of the gap. With soft contacts: Hertz linearised at the reference impact
  /// speed v, the linear spring k that gives the same peak overlap as Hertz,
  /// k = m* v^2 / delta_max^2 with delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5); damping
  /// c = 2 zeta sqrt(m* k) with zeta = -ln e / sqrt(pi^2 + ln^2 e) (the linear
  /// spring-dashpot with restitution e).
  BulletContactParams SolverParams(const ContactRecord& contact) const override;
  bool depends_on_overlap() const override { return false; }
  /// fraction * weight of the lighter particle (of the particle, against a wall) while the
  /// gap is below the adhesive distance, else 0.
  double AdhesionForce(const ContactRecord& contact) const override;
  double adhesion_range_m() const override { return material_.adhesion_distance_m; }
  /// Impulse contacts are rigid, even with the soft_contacts experiment (a linear spring
  /// Bullet's split impulse overrides in part; docs/dem.md).
  bool soft() const override { return false; }
  double MaxTimeStep(const ContactSide&, const ContactSide&) const override {
    return std::numeric_limits<double>::infinity();
  }

 private:
  DemMaterial material_;
  ContactKnobs knobs_;
};

}  // namespace sampleline::dem
