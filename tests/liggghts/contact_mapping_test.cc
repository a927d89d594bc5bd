#include "dem/liggghts/contact_mapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/contact_law.h"
#include "dem/rest_angle.h"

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

// At rest the SJKR contact's Hertz force balances the load and the cohesion k A at the
// overlap where they meet (contact_mapping.h): with no load K d^1.5 = C d at d = (C/K)^2,
// i.e. C^3 / K^2, which is 27/4 of the pull-off force 4 C^3 / 27 K^2.
TEST(ContactMappingTest, RestingHertzForceBalancesLoadAndCohesion) {
  const double r = 0.00125, e = 1.0667e7, k = 8.0e4;
  const double c = 2.0 * std::numbers::pi * r * k;
  const double kh = 4.0 / 3.0 * e * std::sqrt(r);
  const double pull_off = PullOffForce(k, r, e);
  EXPECT_NEAR(RestingHertzForce(k, r, e, 0.0), 27.0 / 4.0 * pull_off, 1e-9 * pull_off);
  for (double load : {-0.5 * pull_off, 3.0 * pull_off, 100.0 * pull_off}) {
    const double f = RestingHertzForce(k, r, e, load);
    const double d = std::pow(f / kh, 2.0 / 3.0);
    EXPECT_NEAR(f - c * d, load, 1e-9 * f) << load;     // Hertz less cohesion is the load
    EXPECT_GT(d, std::pow(2.0 * c / (3.0 * kh), 2.0));  // the stable branch
  }
  // At minus the pull-off force the two branches meet at d* = (2C / 3K)^2.
  EXPECT_NEAR(RestingHertzForce(k, r, e, -pull_off), kh * std::pow(2.0 * c / (3.0 * kh), 3.0),
              1e-6 * pull_off);
  EXPECT_THROW(RestingHertzForce(k, r, e, -1.01 * pull_off), std::invalid_argument);
}

// Why LIGGGHTS keeps particles on the 70 deg blade tops and chute (docs/dem.md, "Blade
// tops"): for the study's pull-off 0.58 m g the contact at rest carries 27/4 x 0.58 m g of
// cohesion and more, which its Coulomb cap sees: a 2.5 mm sphere on a sampler face stays up
// to a vertical face, where the study's constant force (0.58 m g added to the normal force)
// lets it go above 41.6 deg.
TEST(ContactMappingTest, SjkrCohesionHoldsASphereWhereTheStudysAdhesionLetsItSlide) {
  const DemMaterial m;
  const double d = 0.0025, rho = 2830.0, r = 0.5 * d;
  const PairTable t = MakePairTable(m, {d}, rho);
  // Row-major by 0-based type: the 2.5 mm class with the sampler.
  const double k = t.cohesion_energy_density_j_per_m3[static_cast<std::size_t>(
      (ClassType(0) - 1) * t.types + (kWallType - 1))];
  const double weight = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r * kGravityMPerS2;
  const double e_star = EffectiveModulus(m, SurfaceKind::kParticle, SurfaceKind::kSampler);
  const double mu = m.friction_particle_sampler;
  // The study's criterion (rest_angle.h): sliding governs, mu 0.5 < mu_r 0.69.
  const double study = std::min(RestAngleRad(mu, m.adhesion_fraction),
                                RestAngleRad(m.rolling_friction, m.adhesion_fraction));
  EXPECT_NEAR(study * 180.0 / std::numbers::pi, 41.6, 0.05);
  for (double deg : {45.0, 70.0, 90.0}) {
    const double a = deg * std::numbers::pi / 180.0;
    const double hertz = RestingHertzForce(k, r, e_star, weight * std::cos(a));
    EXPECT_GT(mu * hertz, weight * std::sin(a)) << deg << " deg: held by friction";
    EXPECT_GT(m.rolling_friction * hertz, weight * std::sin(a)) << deg << " deg: and rolling";
  }
  // At zero load (a vertical face) the contact carries 27/4 x 0.58 = 3.9 weights.
  EXPECT_NEAR(RestingHertzForce(k, r, e_star, 0.0) / weight, 27.0 / 4.0 * m.adhesion_fraction,
              1e-6);
}

TEST(ContactMappingTest, TableCarriesTheStudysParametersPerPair) {
  const DemMaterial m;  // the study's set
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

// Easo's capillary bridge as LIGGGHTS 3.8 computes it (cohesion_model_easo_capillary_
// viscous.h with contact angle 0 and no viscosity): in contact pi sigma sqrt(R_i R_j)
// (e^B + C), B = 0.48 - 0.0082 ln V*, C = 0.078 + 0.0018 ln V*, V* = V_bond / R_max^3; beyond
// contact e^B becomes e^(A s / R_max + B), A = -1.1 V*^-0.53; none past the rupture gap
// V_bond^(1/3). Two equal spheres of radius R each give half their liquid times
// 1 - sqrt(1 - 1/4) to the bridge; a dry wall gives none, and the sphere half its own.
TEST(ContactMappingTest, EasoBridgeForceIsLiggghtsClosedForm) {
  const double r = 0.00125, content = 1.0, sigma = 0.02;
  const double v_liquid = 4.0 / 3.0 * std::numbers::pi * r * r * r * content;
  const double v_pp = v_liquid * (1.0 - std::sqrt(0.75));  // two halves
  EXPECT_NEAR(EasoRuptureGap(r, r, content), std::cbrt(v_pp), 1e-15);
  EXPECT_NEAR(EasoRuptureGap(r, 0.0, content), std::cbrt(0.5 * v_liquid), 1e-15);
  const double vs = v_pp / (r * r * r);
  const double b = 0.48 - 0.0082 * std::log(vs), c = 0.078 + 0.0018 * std::log(vs);
  const double in_contact = std::numbers::pi * sigma * r * (std::exp(b) + c);
  EXPECT_NEAR(EasoBridgeForce(sigma, r, r, content, 0.0), in_contact, 1e-15);
  // The overlap does not change it (the study's force is constant too).
  EXPECT_EQ(EasoBridgeForce(sigma, r, r, content, -1e-6), in_contact);
  const double gap = 0.5 * EasoRuptureGap(r, r, content);
  const double a = -1.1 * std::pow(vs, -0.53);
  EXPECT_NEAR(EasoBridgeForce(sigma, r, r, content, gap),
              std::numbers::pi * sigma * r * (std::exp(a * gap / r + b) + c), 1e-15);
  EXPECT_EQ(EasoBridgeForce(sigma, r, r, content, 1.01 * EasoRuptureGap(r, r, content)), 0.0);
  // Its scale is sqrt(R_i R_j), not the study's lighter weight: with one liquid content the
  // scaled bond volume V* is the same for equal spheres of any size, so two 10 mm spheres pull
  // exactly 4 x as hard as two 2.5 mm ones, where the study's adhesion is 64 x.
  const double ratio = EasoBridgeForce(sigma, 4 * r, 4 * r, content, 0.0) /
                       EasoBridgeForce(sigma, r, r, content, 0.0);
  EXPECT_NEAR(ratio, 4.0, 1e-12);
}

// The Easo mapping: the smallest class's bridge with itself pulls with the study's 0.58 m g
// in contact and ruptures at the study's 1.25 mm; the walls keep SJKR's per-pair k.
TEST(ContactMappingTest, EasoMappingGivesTheSmallestClassTheStudysAdhesion) {
  const DemMaterial m;
  ContactOptions o;
  o.particles = {CohesionModel::kEasoCapillary, false};
  o.walls = {CohesionModel::kSjkr, true};
  const std::vector<double> d = {0.0025, 0.010};
  const PairTable t = MakePairTable(m, d, 2830.0, o);
  const double r = 0.00125;
  const double mass = 2830.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(EasoBridgeForce(t.surface_tension_n_per_m, r, r, t.liquid_content, 0.0),
              0.58 * mass * kGravityMPerS2, 1e-15);
  EXPECT_NEAR(EasoRuptureGap(r, r, t.liquid_content), 0.00125, 1e-12);
  EXPECT_NEAR((t.max_separation_ratio - 1.0) * 2.0 * r, 0.00125, 1e-12);  // the same cap
  // The range of the largest pair that can form (10 mm with 10 mm, capped by the ratio).
  EXPECT_NEAR(t.adhesion_range_m,
              std::min((t.max_separation_ratio - 1.0) * 0.010,
                       EasoRuptureGap(0.005, 0.005, t.liquid_content)),
              1e-12);
  // LIGGGHTS widens the particles' lists for the bridges itself; the walls' SJKR needs none.
  EXPECT_EQ(NeighborSkin(t), 0.001);
  // The script text: Easo's properties and SJKR's k (for the walls), the two models.
  const std::string p = PropertyCommands(t);
  for (const char* name :
       {"surfaceTension", "fluidViscosity scalar 0", "surfaceLiquidContentInitial",
        "maxSeparationDistanceRatio", "contactAngle peratomtype 0 0 0", "cohesionEnergyDensity"}) {
    EXPECT_NE(p.find(name), std::string::npos) << name;
  }
  EXPECT_EQ(
      ContactModelText(o, false),
      "model hertz tangential history cohesion easo/capillary/viscous rolling_friction epsd2");
  EXPECT_EQ(ContactModelText(o, true),
            "model hertz tangential history cohesion sjkr rolling_friction epsd2");
  EXPECT_EQ(ContactSettingsText(o, false), "");
  EXPECT_EQ(ContactSettingsText(o, true), " tangential_reduce on");
}

}  // namespace
}  // namespace sampleline::dem::liggghts
