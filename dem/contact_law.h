#pragma once

// The contact-law seam of the particle stage (docs/dem.md, "Contact laws"). A contact law
// maps the study's soft-sphere DEM parameters (docs/dem.md, "Contact mapping") onto what Bullet's
// solver applies at a contact point (normal: restitution or stiffness and damping; tangential:
// sliding friction; rolling: a lever arm) and gives the adhesion force between two surfaces. It is
// a const function of an explicit record of the contact, so it is testable without a world
// (as Chrono's and MercuryDPM's contact models are). `ContactTable` and the world's pair
// loop consume only this interface: a second law is a new implementation, not a change to
// the world or the pass.

#include <cstdint>
#include <string>

#include "dem/dem_config.h"
#include "plant_models/config.h"

namespace sampleline::dem {

enum class SurfaceKind : std::uint8_t { kParticle, kSampler, kBelt };

/// One side of a contact. A wall (sampler, belt) has no radius and no mass (infinite).
struct ContactSide {
  SurfaceKind kind = SurfaceKind::kParticle;
  double radius_m = 0.0;
  double mass_kg = 0.0;
};

/// A contact (or near-contact) between two surfaces, as the law sees it.
struct ContactRecord {
  ContactSide a;
  ContactSide b;
  /// Surface separation along the contact normal (m); < 0 is an overlap.
  double gap_m = 0.0;
};

/// What Bullet's solver needs per contact point.
struct BulletContactParams {
  double friction = 0.0;            // tangential: Coulomb cap of the friction impulse
  double rolling_friction_m = 0.0;  // rolling: Bullet's rolling friction is a lever arm (m)
  double restitution = 0.0;         // normal, impulse contacts
  /// Normal, soft contacts: Bullet's per-point stiffness and damping replace restitution.
  bool soft = false;
  double stiffness_n_per_m = 0.0;
  double damping_n_s_per_m = 0.0;
};

class ContactLaw {
 public:
  virtual ~ContactLaw() = default;
  virtual std::string name() const = 0;
  /// Normal, tangential and rolling parameters for the solver at this contact.
  virtual BulletContactParams SolverParams(const ContactRecord& contact) const = 0;
  /// True when SolverParams depends on the gap (a nonlinear normal law): then it is
  /// evaluated per contact point and step; otherwise once per pair of surface types.
  virtual bool depends_on_overlap() const = 0;
  /// Attractive force between the two surfaces (N, >= 0), along the contact normal.
  virtual double AdhesionForce(const ContactRecord& contact) const = 0;
  /// Largest gap at which AdhesionForce can be non-zero (m): bodies closer than this must
  /// reach the world's pair loop.
  virtual double adhesion_range_m() const = 0;
  /// True when contacts are springs (stiffness and damping): the solver must then feed the
  /// overlap back through the velocity (no split impulse) and add no restitution impulse.
  virtual bool soft() const = 0;
  /// Largest time step that resolves a contact between these sides (s); infinite for an
  /// impulse law, whose contacts take no time.
  virtual double MaxTimeStep(const ContactSide& a, const ContactSide& b) const = 0;
};

/// Sliding friction of the study for the pair (particle-particle, -belt, -sampler).
/// @throws std::invalid_argument for a wall-wall pair (walls never touch in the stage).
double PairFriction(const DemMaterial& material, SurfaceKind a, SurfaceKind b);

/// Effective (reduced) quantity 1 / (1/x_a + 1/x_b), where 0 stands for infinity (walls).
double Reduced(double x_a, double x_b);

/// Effective modulus E* = 1 / ((1 - nu^2) / E_a + (1 - nu^2) / E_b) of the pair (Pa): the
/// particles' modulus for a particle, the boundaries' for a wall.
double EffectiveModulus(const DemMaterial& material, SurfaceKind a, SurfaceKind b);

/// What every law of the stage shares: the pair's Coulomb cap mu friction_scale (tangential)
/// and the rolling lever arm mu_r R* rolling_scale, each law with its own two scales
/// (ContactKnobs: rolling_scale and friction_scale for the impulse law, soft_rolling_scale and
/// soft_friction_scale for Hertz-Mindlin); the normal part left for the law.
BulletContactParams TangentialAndRolling(const DemMaterial& material, double rolling_scale,
                                         double friction_scale, const ContactSide& a,
                                         const ContactSide& b);

/// Damping ratio of a spring-dashpot whose rebound is e: -ln e / sqrt(pi^2 + ln^2 e) (e is
/// floored at 1e-6). Hertz-Mindlin's beta is its negative.
double DampingRatio(double restitution);

/// True for the sampler and the belt.
inline bool IsWall(SurfaceKind kind) { return kind != SurfaceKind::kParticle; }

using plant::kGravityMPerS2;

}  // namespace sampleline::dem
