#include "dem/liggghts/contact_mapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/contact_law.h"

namespace sampleline::dem::liggghts {
namespace {

// SJKR against Hertz: the net attraction C d - K d^1.5 (C = 2 pi R* k, K = 4/3 E* sqrt R*)
// has its maximum where its derivative vanishes; scanning d must find the closed form.
TEST(ContactMappingTest, PullOffForceIsTheMaximumNetAttraction) {
  const double r = 0.00125, e = 1.0667e7, k = 8.0e4;
  const double c = 2.0 * std::numbers::pi * r * k;
  const double kh = 4.0 / 3.0 * e * std::sqrt(r);
  double best = 0.0;
  for (int i = 1; i <= 200000; ++i) {
    const double d = 1e-11 * i;  // up to 2 um, past the maximum (about 0.1 um here)
    best = std::max(best, c * d - kh * std::pow(d, 1.5));
  }
  EXPECT_NEAR(PullOffForce(k, r, e), best, 1e-6 * best);
  // And the mapping inverts it.
  EXPECT_NEAR(PullOffForce(CohesionForPullOff(1.3e-4, r, e), r, e), 1.3e-4, 1e-15);
}

TEST(ContactMappingTest, TableCarriesTheStudysParametersPerPair) {
  const DemMaterial m;  // physics.md: the study's set
  const std::vector<double> d = {0.0025, 0.010};
  const PairTable t = MakePairTable(m, d, 2830.0);
  ASSERT_EQ(t.types, 3);  // two classes and the sampler
  // 0-based indices of the wall (type 1) and the classes (types 2, 3).
  const int wall = kWallType - 1, fine = ClassType(0) - 1, coarse = ClassType(1) - 1;
  auto at = [&](const std::vector<double>& v, int i, int j) {
    return v[static_cast<std::size_t>(i * t.types + j)];
  };
  EXPECT_EQ(t.young_pa[static_cast<std::size_t>(fine)], 1e7);
  EXPECT_EQ(t.young_pa[static_cast<std::size_t>(wall)], 1e11);
  EXPECT_EQ(at(t.friction, fine, coarse), 0.90);  // particle-particle
  EXPECT_EQ(at(t.friction, coarse, wall), 0.50);  // particle-sampler
  EXPECT_EQ(at(t.restitution, fine, wall), 0.30);
  EXPECT_EQ(at(t.rolling_friction, coarse, coarse), 0.69);
  // Pull-off of a sphere from the sampler = 0.58 of its weight (the study's adhesion).
  for (int c = 0; c < 2; ++c) {
    const double rad = 0.5 * d[static_cast<std::size_t>(c)];
    const double mass = 2830.0 * 4.0 / 3.0 * std::numbers::pi * rad * rad * rad;
    const double e_star = EffectiveModulus(m, SurfaceKind::kParticle, SurfaceKind::kSampler);
    const double k = at(t.cohesion_energy_density_j_per_m3, ClassType(c) - 1, wall);
    EXPECT_NEAR(PullOffForce(k, rad, e_star), 0.58 * mass * kGravityMPerS2, 1e-12);
  }
  // Between two particles the lighter one's weight counts, and the table is symmetric.
  const double k_pp = at(t.cohesion_energy_density_j_per_m3, fine, coarse);
  EXPECT_EQ(k_pp, at(t.cohesion_energy_density_j_per_m3, coarse, fine));
  const double fine_mass = 2830.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.00125, 3);
  const double r_star = 1.0 / (1.0 / 0.00125 + 1.0 / 0.005);
  EXPECT_NEAR(PullOffForce(k_pp, r_star,
                           EffectiveModulus(m, SurfaceKind::kParticle, SurfaceKind::kParticle)),
              0.58 * fine_mass * kGravityMPerS2, 1e-12);
}

TEST(ContactMappingTest, DefaultStepResolvesTheShortestContact) {
  // Hertz contact time of a 2.5 mm sphere on the sampler at 2.4 m/s: 2.868 (m^2 / (R E*^2
  // v))^(1/5) = 1.99e-4 s (m = 2.315e-5 kg, R = 1.25 mm, E* = 1.0667e7 Pa); over 20 steps
  // about 1e-5 s, the platform notes' 20 us order.
  const double dt = DefaultTimeStep(DemConfig{}, {0.0025, 0.015}, 2830.0);
  EXPECT_NEAR(dt, 1.0e-5, 0.1e-5);
}

}  // namespace
}  // namespace sampleline::dem::liggghts
