#include "dem/lab/pour_inlet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dem/lab/lab_world.h"

namespace sampleline::dem {
namespace {

btVector3 At(double x, double y, double z) {
  return btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z));
}

// Two 10 mm spheres at the inlet: a candidate inside either (or touching one closer than the
// clearance) is refused, the first one clear of both is taken, none: the pour waits.
TEST(PourInletTest, EntersOnlyWhereItOverlapsNothing) {
  const DemConfig config;
  LabWorld lab(config, {0.010}, 2830.0, 1);
  lab.world.AddParticle(0, 0, At(0.0, 0.0, 0.1), btVector3(0, 0, 0));
  lab.world.AddParticle(0, 1, At(0.012, 0.0, 0.1), btVector3(0, 0, 0));
  const double r = 0.005;
  // 8 mm from the first centre: 2 mm deep; 10.0005 mm from the second: touching it with a
  // gap of 0.5 um, inside the 1 um clearance; 25 mm from both: clear.
  const std::vector<btVector3> inside = {At(-0.008, 0.0, 0.1), At(0.0220005, 0.0, 0.1)};
  EXPECT_FALSE(FirstFreePoint(lab.world, inside, r, kInletClearanceM).has_value());
  std::vector<btVector3> some = inside;
  some.push_back(At(0.0, 0.025, 0.1));
  some.push_back(At(0.0, -0.025, 0.1));
  const auto free = FirstFreePoint(lab.world, some, r, kInletClearanceM);
  ASSERT_TRUE(free.has_value());
  EXPECT_FLOAT_EQ(free->y(), 0.025f);  // the first clear candidate, not a later one
  EXPECT_EQ(DeepestOverlap(lab.world, *free, r), 0.0);
  // The brute-force count agrees on the refused ones: 2 mm deep (sum of radii 10 mm).
  EXPECT_NEAR(DeepestOverlap(lab.world, inside[0], r), 0.002, 1e-6);
  // A candidate far below the inlet plane's neighbours is still checked against them:
  // a particle 5 mm under the plane is within reach of a 5 mm sphere at the plane.
  lab.world.AddParticle(0, 2, At(0.0, 0.025, 0.095), btVector3(0, 0, 0));
  EXPECT_FALSE(FirstFreePoint(lab.world, {At(0.0, 0.025, 0.1)}, r, kInletClearanceM));
}

// A disk's candidates lie in it; a rectangle's keep the sphere inside the rectangle.
TEST(PourInletTest, CandidatesLieInTheirShape) {
  std::mt19937_64 rng(3);
  InletShape disk;
  disk.x = 0.01;
  disk.y = -0.02;
  disk.z = 0.3;
  disk.radius_m = 0.011;
  for (const auto& c : InletCandidates(disk, 0.005, 200, rng)) {
    EXPECT_LE(std::hypot(static_cast<double>(c.x()) - 0.01, static_cast<double>(c.y()) + 0.02),
              0.011 + 1e-6);
    EXPECT_FLOAT_EQ(c.z(), 0.3f);
  }
  InletShape box;
  box.kind = InletShape::Kind::kRectangle;
  box.half_x_m = 0.05;
  box.half_y_m = 0.02;
  for (const auto& c : InletCandidates(box, 0.005, 200, rng)) {
    EXPECT_LE(std::fabs(static_cast<double>(c.x())), 0.045 + 1e-6);
    EXPECT_LE(std::fabs(static_cast<double>(c.y())), 0.015 + 1e-6);
  }
}

}  // namespace
}  // namespace sampleline::dem
