#include "dem/lab/incline.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/contact_laws.h"
#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"
#include "dem/rest_angle.h"

namespace sampleline::dem {
namespace {

// True when the sphere, set down at rest touching a plate tilted by `tilt_rad` about y,
// slides or rolls within the hold.
bool MovesAt(const DemConfig& config, const InclineOptions& o, double tilt_rad) {
  LabWorld lab(config, {o.diameter_m}, o.density_kg_per_m3, 1);
  ParticleWorld& world = lab.world;
  btTransform pose = IdentityPose();
  pose.setRotation(btQuaternion(btVector3(0, 1, 0), static_cast<btScalar>(tilt_rad)));
  world.AddWall(Box(-0.1, 0.1, -0.1, 0.1, -0.01, 0.0), o.surface, pose, false);
  const btVector3 start = pose(btVector3(0, 0, static_cast<btScalar>(0.5 * o.diameter_m)));
  const int slot = world.AddParticle(0, 0, start, btVector3(0, 0, 0));
  const auto steps = static_cast<int>(std::ceil(o.hold_s / config.time_step_s));
  for (int i = 0; i < steps; ++i) {
    world.Step();
    if (static_cast<double>((world.Position(slot) - start).length()) > o.diameter_m) return true;
  }
  return static_cast<double>(world.Velocity(slot).length()) > o.moving_speed_m_per_s;
}

}  // namespace

double MappedRestAngleRad(const DemConfig& config, const InclineOptions& o) {
  const auto law = MakeContactLaw(config);
  const double r = 0.5 * o.diameter_m;
  const double mass = o.density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  ContactRecord contact;
  contact.a = {SurfaceKind::kParticle, r, mass};
  contact.b = {o.surface, 0.0, 0.0};
  const BulletContactParams p = law->SolverParams(contact);
  const double boost = law->AdhesionForce(contact) / (mass * kGravityMPerS2);
  // On a wall R* = R, so the rolling arm over R is the rolling coefficient (rest_angle.h).
  return std::min(RestAngleRad(p.friction, boost), RestAngleRad(p.rolling_friction_m / r, boost));
}

double StudyRestAngleRad(const DemMaterial& m, SurfaceKind surface) {
  const double mu = PairFriction(m, SurfaceKind::kParticle, surface);
  return std::min(RestAngleRad(mu, m.adhesion_fraction),
                  RestAngleRad(m.rolling_friction, m.adhesion_fraction));
}

InclineTestResult RunInclineTest(const DemConfig& config, const InclineOptions& o) {
  InclineTestResult out;
  out.mapped_rad = MappedRestAngleRad(config, o);
  out.study_rad = StudyRestAngleRad(config.material, o.surface);
  double stays = 0.0;
  double moves = 0.5 * std::numbers::pi;
  if (!MovesAt(config, o, moves)) {
    out.rest_angle_rad = moves;
    out.moves_at_rad = moves;
    out.tilts_tried = 1;
    return out;
  }
  out.tilts_tried = 1;
  while (moves - stays > o.resolution_rad) {
    const double mid = 0.5 * (stays + moves);
    (MovesAt(config, o, mid) ? moves : stays) = mid;
    ++out.tilts_tried;
  }
  out.rest_angle_rad = stays;
  out.moves_at_rad = moves;
  return out;
}

}  // namespace sampleline::dem
