#include "dem/lab/incline.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/contact_laws.h"
#include "dem/contact_table.h"
#include "dem/lab/calibration.h"
#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"
#include "dem/rest_angle.h"

namespace sampleline::dem {
namespace {

// True when the sphere, set down at rest touching a plate tilted by `tilt_rad` about y (or
// the fixed sphere, its line of centres tilted so), slides or rolls within the hold.
bool MovesAt(const DemConfig& config, const InclineOptions& o, double tilt_rad) {
  LabWorld lab(config, {o.diameter_m}, o.density_kg_per_m3, 1);
  ParticleWorld& world = lab.world;
  btTransform pose = IdentityPose();
  pose.setRotation(btQuaternion(btVector3(0, 1, 0), static_cast<btScalar>(tilt_rad)));
  btVector3 start;
  if (o.surface == SurfaceKind::kParticle) {
    const int fixed = world.AddParticle(0, 1, btVector3(0, 0, 0), btVector3(0, 0, 0));
    world.Carry(fixed, btVector3(0, 0, 0));
    start = pose(btVector3(0, 0, static_cast<btScalar>(o.diameter_m)));  // touching it
  } else {
    const int wall = world.AddWall(Box(-0.1, 0.1, -0.1, 0.1, -0.01, 0.0), o.surface, pose, false);
    // Touching the surface Bullet collides with, which is the box grown by the wall margin
    // (WallDistance sees it): set down one margin too deep, a soft contact pushed the
    // sphere off at 2.5 cm/s and it slid a diameter before it settled.
    const btVector3 normal = pose.getBasis() * btVector3(0, 0, 1);
    start = pose(btVector3(0, 0, static_cast<btScalar>(0.5 * o.diameter_m)));
    start += normal * static_cast<btScalar>(0.5 * o.diameter_m - world.WallDistance(wall, start));
  }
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
  contact.b = IsWall(o.surface) ? ContactSide{o.surface, 0.0, 0.0}
                                : ContactSide{SurfaceKind::kParticle, r, mass};
  const BulletContactParams p = law->SolverParams(contact);
  const double boost = law->AdhesionForce(contact) / (mass * kGravityMPerS2);
  // The rolling arm (mu_r R* times the scale) over R is the rolling coefficient of
  // rest_angle.h: on a wall R* = R, on the sphere of the same size R* = R / 2.
  return std::min(RestAngleRad(p.friction, boost), RestAngleRad(p.rolling_friction_m / r, boost));
}

double StudyRestAngleRad(const DemMaterial& m, SurfaceKind surface) {
  const double mu = PairFriction(m, SurfaceKind::kParticle, surface);
  const double arm_over_radius = IsWall(surface) ? 1.0 : 0.5;  // R* / R
  return std::min(RestAngleRad(mu, m.adhesion_fraction),
                  RestAngleRad(m.rolling_friction * arm_over_radius, m.adhesion_fraction));
}

double SingleParticleTimeStep(const DemConfig& config, double diameter_m,
                              double density_kg_per_m3) {
  const auto law = MakeContactLaw(config);
  if (!law->soft()) return kLabTimeStepS;
  const ContactTable table(*law, {diameter_m}, density_kg_per_m3);
  return std::min(kLabTimeStepS, table.max_time_step_s());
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
