// The burden's body on belt 2 as the timing geometry predicts it
// (plant_models/pile/belt_2_burden.h).

#include "plant_models/pile/belt_2_burden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plant_models/pile/pile_shape.h"

namespace sampleline::plant {
namespace {

// One 2.5 mm class, a symmetric Laplace kernel of sd 0.2 m (tail scale b = 0.2 / sqrt 2),
// no shift, a fine grid (400 columns) so that the columns do not blur the ends.
LineConfig OneClassThrown() {
  LineConfig c;
  c.material.classes = {{0.0025, 1.0}};
  c.material.top_size_m = 0.0025;
  SegregationConfig& s = c.belts.segregation;
  s.grid_cells = 400;
  s.landing_laplace = true;
  s.landing_asymmetry = 1.0;
  s.landing_spread_m = 0.2;
  return c;
}

BurdenShape ShapeOf(const LineConfig& c, double kg) {
  return ShapeBurden(kg / c.material.bulk_density_kg_per_m3, c.material.repose_angle_rad,
                     c.belts.belt_1.speed_m_per_s, c.primary.discharge_duration_s,
                     c.belts.belt_1.width_m, c.belts.segregation.grid_cells);
}

TEST(Belt2Burden, TheRigidStreamIsTheBurdenStretched) {
  LineConfig c;  // no kernel
  const BurdenShape shape = ShapeOf(c, 2.25);
  const Belt2Burden b = PredictBelt2Burden(c, shape, 2.25);
  const double stretch = c.belts.belt_2.speed_m_per_s / c.belts.belt_1.speed_m_per_s;
  EXPECT_DOUBLE_EQ(b.body_length_m, shape.length_m * stretch);
  EXPECT_DOUBLE_EQ(b.landed_length_m, shape.length_m * stretch);
  EXPECT_EQ(b.body_front_behind_rigid_m, 0.0);
  EXPECT_EQ(b.landed_front_behind_rigid_m, 0.0);
  // Without the segregation field the line has no kernel either (PileSegregation::Transfer).
  c = OneClassThrown();
  c.belts.segregation.enabled = false;
  EXPECT_DOUBLE_EQ(PredictBelt2Burden(c, shape, 2.25).body_length_m, shape.length_m * stretch);
}

// Beyond the burden's ends the landed density is the kernel's tail, N / (2 b) e^(-x / b)
// times a factor of the burden's shape, so the density at which the body ends
// (pile_body_front.h: ln 2 gaps of 3 cm expected ahead of it, in the dense core none) is
// reached b ln k farther out when the burden holds k times the particles on the same shape.
// Here 2000 and 10000 particles (k = 5): the ends lie about 4.2 b and 5.8 b beyond the
// burden, inside the kernel's 7 b reach.
TEST(Belt2Burden, AHeavierBurdenReachesFartherByTheTailScaleTimesLnOfTheMassRatio) {
  const LineConfig c = OneClassThrown();
  const double particle_kg = ClassParticleMasses(c.material)[0];
  const double light_kg = 2000 * particle_kg, heavy_kg = 5 * light_kg;
  const BurdenShape shape = ShapeOf(c, light_kg);
  const Belt2Burden light = PredictBelt2Burden(c, shape, light_kg);
  const Belt2Burden heavy = PredictBelt2Burden(c, shape, heavy_kg);
  const double b = 0.2 / std::numbers::sqrt2;
  const double column_m = light.landed_length_m / 400.0;
  // Symmetric kernel: the body reaches as far ahead as behind.
  const double stretched_m =
      shape.length_m * c.belts.belt_2.speed_m_per_s / c.belts.belt_1.speed_m_per_s;
  EXPECT_NEAR(-light.body_front_behind_rigid_m, 0.5 * (light.body_length_m - stretched_m),
              2 * column_m);
  EXPECT_NEAR(light.body_front_behind_rigid_m - heavy.body_front_behind_rigid_m, b * std::log(5.0),
              2 * column_m);
  EXPECT_NEAR(heavy.body_length_m - light.body_length_m, 2 * b * std::log(5.0), 4 * column_m);
  // The landed pile is the same: the kernel's reach does not depend on the mass.
  EXPECT_DOUBLE_EQ(heavy.landed_length_m, light.landed_length_m);
  EXPECT_GT(light.body_length_m, stretched_m);
  EXPECT_LT(heavy.body_length_m, heavy.landed_length_m);
}

// A kernel with no spread moves the stream whole: the body is the rigid stream shifted.
TEST(Belt2Burden, AShiftAloneMovesTheBodyWhole) {
  LineConfig c = OneClassThrown();
  c.belts.segregation.landing_spread_m = 0.0;
  c.belts.segregation.landing_shift_m = -0.05;  // 5 cm towards belt 2's tail
  const BurdenShape shape = ShapeOf(c, 2.25);
  const Belt2Burden b = PredictBelt2Burden(c, shape, 2.25);
  const double stretched_m =
      shape.length_m * c.belts.belt_2.speed_m_per_s / c.belts.belt_1.speed_m_per_s;
  const double column_m = b.landed_length_m / 400.0;
  EXPECT_NEAR(b.body_front_behind_rigid_m, 0.05, column_m);
  EXPECT_NEAR(b.body_length_m, stretched_m, 2 * column_m);
}

}  // namespace
}  // namespace sampleline::plant
