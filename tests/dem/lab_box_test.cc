// The box tests' shared parts (dem/lab/lab_box.h): the flank fit and the bed's level.

#include "dem/lab/lab_box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"

namespace sampleline::dem {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A wall at 60 deg from the foot up to the undisturbed level (1 m here), then flat: the level
// is the far third's (1 m), the fit takes only the bins between 15 % and 85 % of it and reads
// the wall's own slope, exactly (a straight line), and the flat top ends it inside the box,
// short of the far third: not bounded.
TEST(LabBoxTest, FlankFitReadsTheWallBetween15And85PercentOfTheLevel) {
  const double bin = 0.01;
  std::vector<double> surface;
  for (int b = 0; b < 200; ++b) {
    const double x = (b + 0.5) * bin;
    surface.push_back(std::min(1.0, x * std::tan(60.0 * kDeg)));
  }
  const Flank f = FitFlank(surface, bin);
  EXPECT_DOUBLE_EQ(f.level_m, 1.0);
  EXPECT_NEAR(f.angle_rad / kDeg, 60.0, 1e-9);
  // 0.15 / tan 60 = 0.0866 m to 0.85 / tan 60 = 0.4907 m: the bins centred there, 9 to 48.
  EXPECT_EQ(f.bins, 40);
  EXPECT_FALSE(f.bounded_by_wall);
}

// The same wall at 20 deg all the way to the far wall (a box too short for it): the far
// third's median (bin 100 of 0-149, 0.37 m) is no level, the band reaches into the far third,
// so the wall ends the flank: bounded, the angle a lower bound.
TEST(LabBoxTest, AFlankStillRisingAtTheWallIsBounded) {
  const double bin = 0.01;
  std::vector<double> surface;
  for (int b = 0; b < 150; ++b) surface.push_back((b + 0.5) * bin * std::tan(20.0 * kDeg));
  const Flank f = FitFlank(surface, bin);
  EXPECT_NEAR(f.angle_rad / kDeg, 20.0, 1e-9);
  EXPECT_TRUE(f.bounded_by_wall);
  EXPECT_LT(FitFlank({0.5}, bin).bins, 2);  // one bin is its own level: no flank
  EXPECT_EQ(FitFlank({0.5}, bin).angle_rad, 0.0);
}

// A bed that compacted to 0.8 m while it drained, with its wall at 60 deg: read against the
// level before (1 m) the whole compacted top would lie in the band (under 0.85 m) and the fit
// would be nearly flat; against the far third's 0.8 m it is the wall's 60 deg.
TEST(LabBoxTest, ACompactedBedIsReadAgainstTheLevelItStillStandsAt) {
  const double bin = 0.01;
  std::vector<double> surface;
  for (int b = 0; b < 200; ++b) {
    surface.push_back(std::min(0.8, (b + 0.5) * bin * std::tan(60.0 * kDeg)));
  }
  const Flank f = FitFlank(surface, bin);
  EXPECT_DOUBLE_EQ(f.level_m, 0.8);
  EXPECT_NEAR(f.angle_rad / kDeg, 60.0, 1e-9);
  EXPECT_FALSE(f.bounded_by_wall);
}

// A flat layer of 5 mm spheres on a floor, one 15 mm sphere resting on it: the level is the
// layer's top (5 mm), not the coarse sphere's (20 mm), which lifts only its own bin or two.
TEST(LabBoxTest, BedLevelIsTheLayersTopNotTheProudSpheres) {
  DemConfig config;
  config.time_step_s = 4e-4;
  LabWorld lab(config, {0.005, 0.015}, 2830.0, 1);
  ParticleWorld& world = lab.world;
  world.AddWall(Box(-0.1, 0.1, -0.01, 0.01, -0.01, 0.0), SurfaceKind::kSampler, IdentityPose(),
                false);
  int id = 0;
  for (int i = 0; i < 20; ++i) {
    const double x = -0.05 + 0.005 * (i + 0.5);
    world.AddParticle(0, id++, btVector3(static_cast<btScalar>(x), 0, 0.0025f), btVector3(0, 0, 0));
  }
  world.AddParticle(1, id, btVector3(0, 0, 0.0125f), btVector3(0, 0, 0));
  // Bins of 5 mm over the 100 mm the layer covers: 20 bins, two lifted by the coarse sphere.
  EXPECT_NEAR(BedLevel(world, 0.1, 0.005), 0.005, 1e-6);
}

}  // namespace
}  // namespace sampleline::dem
