#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/lab/lab_world.h"
#include "dem/rest_angle.h"

namespace sampleline::dem {
namespace {

std::vector<btVector3> Slab(double half_m, double thickness_m) {
  std::vector<btVector3> pts;
  for (double x : {-half_m, half_m}) {
    for (double y : {-half_m, half_m}) {
      for (double z : {-thickness_m, 0.0}) {
        pts.emplace_back(static_cast<btScalar>(x), static_cast<btScalar>(y),
                         static_cast<btScalar>(z));
      }
    }
  }
  return pts;
}

btTransform Identity() {
  btTransform t;
  t.setIdentity();
  return t;
}

TEST(ParticleWorldTest, BroadphasePairsStayLocalAtMillimetreScale) {
  // 8 x 8 x 8 spheres of 2.5 mm on a 3.5 mm lattice (1 mm gaps, inside the 1.25 mm adhesive
  // distance). Boxes grow by 1.25 mm plus the 0.5 mm leaf margin, so only lattice neighbours
  // (offset one spacing in each axis) can pair: at most the 5068 pairs of the 26-neighbourhood
  // of an 8^3 lattice (13 directions: 3 x 7*8*8 + 6 x 7*7*8 + 4 x 7^3), and at least the 1344
  // face neighbours, which adhesion needs. Bullet's metre defaults (boxes grown by 20 mm and
  // 50 mm) would pair all 512 * 511 / 2 = 130816.
  const DemConfig config;
  LabWorld lab(config, {0.0025}, 2830.0, 1);
  ParticleWorld& world = lab.world;
  int id = 0;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      for (int k = 0; k < 8; ++k) {
        world.AddParticle(
            0, id++,
            btVector3(0.0035f * static_cast<btScalar>(i), 0.0035f * static_cast<btScalar>(j),
                      0.0035f * static_cast<btScalar>(k)),
            btVector3(0, 0, 0));
      }
    }
  }
  world.bullet().performDiscreteCollisionDetection();
  const int pairs = world.BroadphasePairCount();
  EXPECT_GE(pairs, 1344);
  EXPECT_LE(pairs, 5068);
  EXPECT_EQ(world.ContactPointCount(), 0);  // 1 mm gaps: nothing touches
}

TEST(ParticleWorldTest, SphereComesToRestOnAPlateWithOneContact) {
  const DemConfig config;
  LabWorld lab(config, {0.0063}, 2830.0, 1);
  ParticleWorld& world = lab.world;
  world.AddWall(Slab(0.05, 0.01), SurfaceKind::kSampler, Identity(), false);
  const int slot = world.AddParticle(0, 0, btVector3(0, 0, 0.01f), btVector3(0, 0, 0));
  for (int i = 0; i < static_cast<int>(0.5 / config.time_step_s); ++i) world.Step();
  // At rest on the plate: centre one radius above it (to 0.05 mm), still, one contact.
  EXPECT_NEAR(world.Position(slot).z(), 0.00315f, 5e-5f);
  EXPECT_LT(world.Velocity(slot).length(), 1e-3f);
  EXPECT_EQ(world.ContactPointCount(), 1);
  // A face: 4 mm above the plate, less the 10 um margin Bullet grows the hull by.
  EXPECT_NEAR(world.WallDistance(0, btVector3(0.01f, 0.02f, 0.004f)), 0.004 - 1e-5, 1e-7);
}

// Sphere on a sampler plate tilted by gamma: with the constant adhesion f m g pressing it on,
// the normal force is m g (cos gamma + f). It slides when sin gamma > mu (cos gamma + f) and
// rolls when sin gamma > (a / R) (cos gamma + f), a = mu_r R rolling_scale being Bullet's
// rolling lever arm; it stays below the smaller of the two critical angles (rest_angle.h).
double CriticalAngle(double coefficient, double f) { return RestAngleRad(coefficient, f); }

double SlopeDisplacement(const DemConfig& config, double gamma_rad) {
  const double d = 0.0063;
  LabWorld lab(config, {d}, 2830.0, 1);
  ParticleWorld& world = lab.world;
  btTransform pose = Identity();
  pose.setRotation(btQuaternion(btVector3(0, 1, 0), static_cast<btScalar>(gamma_rad)));
  world.AddWall(Slab(0.1, 0.01), SurfaceKind::kSampler, pose, false);
  const btVector3 start = pose(btVector3(0, 0, static_cast<btScalar>(0.5 * d)));
  const int slot = world.AddParticle(0, 0, start, btVector3(0, 0, 0));
  for (int i = 0; i < static_cast<int>(0.3 / config.time_step_s); ++i) world.Step();
  return static_cast<double>((world.Position(slot) - start).length());
}

TEST(ParticleWorldTest, SphereOnAnInclineStaysBelowTheCriticalAngleAndMovesAbove) {
  const DemConfig config;
  const DemMaterial& m = config.material;
  const double slide =
      CriticalAngle(m.friction_particle_sampler * config.knobs.friction_scale, m.adhesion_fraction);
  const double roll =
      CriticalAngle(m.rolling_friction * config.knobs.rolling_scale, m.adhesion_fraction);
  const double critical = std::min(slide, roll);
  const double margin = 5.0 * std::numbers::pi / 180.0;
  // Below: it settles within a millimetre (the first contacts' creep). Above: it accelerates down
  // the slope at about (5/7) g (0.087 rad)(cos + k sin) > 0.3 m/s^2, so > 10 mm in 0.3 s.
  EXPECT_LT(SlopeDisplacement(config, critical - margin), 1e-3);
  EXPECT_GT(SlopeDisplacement(config, critical + margin), 0.01);
}

}  // namespace
}  // namespace sampleline::dem
