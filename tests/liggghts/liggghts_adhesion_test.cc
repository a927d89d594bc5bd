// The adhesion LIGGGHTS really applies (contact_mapping.h): a 10 mm sphere resting on a
// sampler plate is pulled up by a slowly rising force. The study's constant-force model
// holds it until the pull exceeds its weight plus 0.58 of its weight; SJKR with the mapped
// energy density must do the same: attached at 0.9 of the adhesion on top of the weight,
// detached at 1.1.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "dem/contact_law.h"
#include "dem/liggghts/contact_mapping.h"
#include "dem/liggghts/convex_mesh.h"
#include "dem/liggghts/dump_reader.h"
#include "dem/liggghts/launcher.h"
#include "tests/liggghts/plate_script.h"

namespace sampleline::dem::liggghts {
namespace {

constexpr double kDiameter = 0.010, kDensity = 2830.0;

// Height of the sphere's centre after the pull (m), with the given contact options.
double FinalHeight(double pull_fraction, const std::string& name,
                   const ContactOptions& options = {}) {
  const auto dir = testing::PlateDir("adhesion_" + name);
  testing::WritePlate(dir, 0.0);
  const DemConfig config;
  const PairTable table = MakePairTable(config.material, {kDiameter}, kDensity, options);
  const double dt = DefaultTimeStep(config, {kDiameter}, kDensity);
  const double r = 0.5 * kDiameter;
  const double weight = kDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r * kGravityMPerS2;
  const double target = weight + pull_fraction * config.material.adhesion_fraction * weight;
  const long settle = std::lround(0.05 / dt), ramp = std::lround(0.10 / dt),
             hold = std::lround(0.05 / dt);
  char pull[256];
  std::snprintf(pull, sizeof pull,
                "variable pull equal \"%.12g*((step-%ld)/%ld*(step<%ld)+(step>=%ld))\"\n", target,
                settle, ramp, settle + ramp, settle + ramp);
  const auto x = testing::RunPlate(
      dir,
      testing::PlatePreamble(table, dt) + "create_atoms " + std::to_string(ClassType(0)) +
          " single 0 0 " + std::to_string(r) + " units box\nset atom * diameter " +
          std::to_string(kDiameter) + " density " + std::to_string(kDensity) +
          " property/atom pid 1\nrun " + std::to_string(settle) + "\n" + pull +
          "fix up all addforce 0 0 v_pull\nrun " + std::to_string(ramp + hold) + "\n",
      60.0, "adhesion test");
  const double z = x ? (*x)[2] : 1.0;  // left the box: pulled far off
  return z;
}

TEST(LiggghtsAdhesionTest, PullOffForceIsTheStudysAdhesion) {
  const double r = 0.5 * kDiameter;
  // Held: the centre stays within a fraction of a millimetre of touching (the Hertz overlap
  // under weight plus adhesion is microns).
  EXPECT_NEAR(FinalHeight(0.9, "held"), r, 1e-4);
  // Pulled off: free, it rises (net upward force 1.1 x 0.58 of its weight for tens of ms).
  EXPECT_GT(FinalHeight(1.1, "free"), r + 1e-3);
}

}  // namespace
}  // namespace sampleline::dem::liggghts
