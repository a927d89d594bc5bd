// Where a particle left at the end of a pass is (dem/pass_leftovers.h), on both cutters.

#include "dem/pass_leftovers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/rest_angle.h"
#include "plant_models/config.h"

namespace sampleline::dem {
namespace {

// The primary's cutter as compare-pass --primary builds it: A = 50 mm, H = 50 mm, 8 mm
// blade tops bevelled at 70 deg (they fall 8 tan 70 = 22.0 mm), lips 2 x 40 mm long.
plant::CutterGeometry Linear() {
  plant::CutterGeometry g;
  g.kind = plant::CutterKind::kPrimaryLinear;
  g.aperture_m = 0.050;
  g.edge_angle_rad = plant::DegToRad(70.0);
  g.inclination_rad = plant::DegToRad(70.0);
  g.blade_height_m = 0.05;
  g.lip_width_m = 0.008;
  return g;
}

btVector3 At(double x_mm, double y_mm, double z_mm) {
  return btVector3(static_cast<btScalar>(x_mm * 1e-3), static_cast<btScalar>(y_mm * 1e-3),
                   static_cast<btScalar>(z_mm * 1e-3));
}

TEST(PassLeftoversTest, PlacesOnTheLinearCutter) {
  const CutterModel c(Linear(), 0.040);
  const double r = 0.00125;  // a 2.5 mm sphere
  // Lip 0's knife edge is the line x = 0, z = 0; lip 1's x = -50 mm.
  EXPECT_EQ(PlaceOf(c, At(0.3, 0.0, 1.2), r), CutterPlace::kKnifeEdge);
  EXPECT_EQ(PlaceOf(c, At(-50.8, 37.0, 0.9), r), CutterPlace::kKnifeEdge);
  // On lip 0's bevel 6.2 mm ahead of the edge: its surface is at z = -6.2 tan 70 = -17.0 mm,
  // the centre r / sin 70 above it (LIGGGHTS' study-scale pass: (6.20, -31.59, -13.39)).
  EXPECT_EQ(PlaceOf(c, At(6.20, -31.59, -13.39), r), CutterPlace::kLip);
  EXPECT_EQ(PlaceOf(c, At(-54.3, 5.3, -8.1), r), CutterPlace::kLip);  // lip 1's
  EXPECT_EQ(PlaceOf(c, At(-25.0, 0.0, -30.0), r), CutterPlace::kThroat);
  EXPECT_EQ(PlaceOf(c, At(-25.0, 0.0, 10.0), r), CutterPlace::kAbove);
  EXPECT_EQ(PlaceOf(c, At(-34.8, -21.2, -98.1), r), CutterPlace::kChute);  // on its floor
  // Beyond the lips' ends, or ahead of a blade top's width.
  EXPECT_EQ(PlaceOf(c, At(-46.9, -40.8, -49.1), r), CutterPlace::kElsewhere);
  EXPECT_EQ(PlaceOf(c, At(20.0, 0.0, -30.0), r), CutterPlace::kElsewhere);
  EXPECT_EQ(PlaceOf(c, At(-25.0, 0.0, -60.0), 0.0), CutterPlace::kChute);
  EXPECT_EQ(PlaceOf(c, At(5.0, 0.0, -60.0), 0.0), CutterPlace::kElsewhere);
}

TEST(PassLeftoversTest, PlacesOnTheRotaryCutter) {
  plant::CutterGeometry g = Linear();
  g.kind = plant::CutterKind::kVezinRotary;
  g.aperture_m = 0.060;
  g.inner_radius_m = 0.06 / (2.0 * std::sin(std::numbers::pi / 10.0));  // beta = 36 deg
  g.centre_radius_m = g.inner_radius_m + 0.020;
  const CutterModel c(g, 0.040);
  const double r = 0.00125, rc = g.centre_radius_m, b = c.sector_rad();
  // Lip 0 on the ray at angle 0, its bevel ahead (y > 0); lip 1 on the ray at -beta, its
  // bevel behind it.
  EXPECT_EQ(PlaceOf(c, At(rc * 1e3, -0.05, 1.25), r), CutterPlace::kKnifeEdge);
  EXPECT_EQ(PlaceOf(c, At(rc * 1e3, 6.8, -15.1), r), CutterPlace::kLip);
  const double behind = 5e-3;  // 5 mm behind lip 1's knife edge, along -(sin b, cos b)
  const btVector3 on_lip1(static_cast<btScalar>(rc * std::cos(b) - behind * std::sin(b)),
                          static_cast<btScalar>(-rc * std::sin(b) - behind * std::cos(b)),
                          static_cast<btScalar>(-0.012));
  EXPECT_EQ(PlaceOf(c, on_lip1, r), CutterPlace::kLip);
  const btVector3 bisector(static_cast<btScalar>(rc * std::cos(0.5 * b)),
                           static_cast<btScalar>(-rc * std::sin(0.5 * b)), -0.02f);
  EXPECT_EQ(PlaceOf(c, bisector, r), CutterPlace::kThroat);
  // The diametrically opposite side of the rotor is nowhere near the lips.
  EXPECT_EQ(PlaceOf(c, At(-rc * 1e3, 1.0, 1.0), r), CutterPlace::kElsewhere);
}

// rest_angle.h against the study's figures: sliding on the sampler (mu 0.5) with the
// constant adhesion 0.58 m g: atan 0.5 + asin(0.29 / sqrt 1.25) = 26.57 + 15.03 deg; rolling
// (mu_r 0.69): 34.61 + 19.23 deg; Bullet's rolling arm 0.69 x 0.14: 5.52 + 3.20 deg.
TEST(PassLeftoversTest, RestAnglesOfTheStudyAndOfBulletsKnobs) {
  const double deg = 180.0 / std::numbers::pi;
  EXPECT_NEAR(RestAngleRad(0.5, 0.58) * deg, 41.60, 0.01);
  EXPECT_NEAR(RestAngleRad(0.69, 0.58) * deg, 53.84, 0.01);
  EXPECT_NEAR(RestAngleRad(0.69 * 0.14, 0.58) * deg, 8.71, 0.01);
  EXPECT_NEAR(RestAngleRad(0.5, 0.0), std::atan(0.5), 1e-15);
  // sin a <= c (cos a + b) at the angle, with equality.
  const double a = RestAngleRad(0.375, 0.58);
  EXPECT_NEAR(std::sin(a), 0.375 * (std::cos(a) + 0.58), 1e-12);
  EXPECT_EQ(RestAngleRad(2.0, 5.0), std::numbers::pi);  // held however it is turned
  EXPECT_THROW(RestAngleRad(-0.1, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::dem
