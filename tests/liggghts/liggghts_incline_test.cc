// Why LIGGGHTS keeps particles on the lips and in the chute where the Bullet stage keeps none
// (docs/dem.md, "Blade tops"): a 2.5 mm sphere set down at rest on a sampler plate tilted
// as the chute and the vezin's blade tops are (70 deg). The study's constant adhesion adds
// 0.58 m g to the contact's normal force, so by the friction-angle criterion
// (rest_angle.h) it slides above 41.6 deg. SJKR, mapped to the same pull-off force
// (contact_mapping.h), leaves the contact at rest carrying 27/4 of it and more, which
// LIGGGHTS' Coulomb and rolling caps see (SJKR's tangential_reduce is off): it stays at
// 70 deg. With `tangential_reduce on` the caps see the net load m g cos a instead: it
// slides at 70 deg and stays below atan 0.5 = 26.6 deg. That the same sphere on the same
// plate goes with the one switch is the mechanism.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "dem/contact_law.h"
#include "dem/liggghts/contact_mapping.h"
#include "dem/liggghts/dump_reader.h"
#include "dem/liggghts/launcher.h"
#include "dem/rest_angle.h"
#include "tests/liggghts/plate_script.h"

namespace sampleline::dem::liggghts {
namespace {

constexpr double kDiameter = 0.0025, kDensity = 2830.0, kRunS = 0.1;

// How far (m) the sphere's centre moves in kRunS from rest, touching the plate.
double Travel(double tilt_deg, const std::string& extra, const std::string& name) {
  const auto dir = testing::PlateDir("incline_" + name);
  const double a = tilt_deg * std::numbers::pi / 180.0;
  testing::WritePlate(dir, a);
  const DemConfig config;
  const PairTable table = MakePairTable(config.material, {kDiameter}, kDensity);
  const double dt = DefaultTimeStep(config, {kDiameter}, kDensity);
  const double r = 0.5 * kDiameter;
  const double x0 = r * std::sin(a), z0 = r * std::cos(a);  // on the plate's normal
  char at[96];
  std::snprintf(at, sizeof at, " single %.12g 0 %.12g units box\n", x0, z0);
  const auto x = testing::RunPlate(
      dir,
      testing::PlatePreamble(table, dt, extra) + "create_atoms " + std::to_string(ClassType(0)) +
          at + "set atom * diameter " + std::to_string(kDiameter) + " density " +
          std::to_string(kDensity) + " property/atom pid 1\nthermo_modify lost ignore\nrun " +
          std::to_string(std::lround(kRunS / dt)) + "\n",
      120.0, "incline test");
  const double travel = x ? std::hypot((*x)[0] - x0, (*x)[1], (*x)[2] - z0) : 1.0;  // 1: left
  return travel;
}

TEST(LiggghtsInclineTest, SjkrCohesionHoldsASphereOnTheChutesSlope) {
  const DemMaterial m;
  const double study_deg = std::min(RestAngleRad(m.friction_particle_sampler, m.adhesion_fraction),
                                    RestAngleRad(m.rolling_friction, m.adhesion_fraction)) *
                           180.0 / std::numbers::pi;
  ASSERT_LT(study_deg, 70.0);  // 41.6 deg: the study's adhesion would let it slide
  // Held: the Hertz overlap settles within microns; 0.1 mm is far from sliding, which moves
  // it centimetres (below).
  EXPECT_LT(Travel(70.0, "", "held"), 1e-4);
}

TEST(LiggghtsInclineTest, WithTheCohesionOutOfTheCapsItSlidesAtTheFrictionAngle) {
  const double mu = DemMaterial{}.friction_particle_sampler;
  const double slide_deg = std::atan(mu) * 180.0 / std::numbers::pi;  // 26.6 deg
  // At 70 deg the net load gives a cap mu m g cos a = 0.17 m g against m g sin a = 0.94 m g:
  // it accelerates down at g (sin a - mu cos a) = 7.5 m/s^2 sliding, or (5/7) g sin a
  // rolling, i.e. some 25-37 mm in 0.1 s (off the 20 mm half plate, then falling).
  EXPECT_GT(Travel(70.0, " tangential_reduce on", "reduced_steep"), 0.01);
  // Below atan mu (and the rolling angle atan 0.69 = 34.6 deg) it stays.
  EXPECT_LT(Travel(slide_deg - 6.6, " tangential_reduce on", "reduced_flat"), 1e-4);
}

}  // namespace
}  // namespace sampleline::dem::liggghts
