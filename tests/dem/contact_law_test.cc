// The impulse contact law alone: a const function of a contact record, no world.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/contact_table.h"
#include "dem/impulse_contact_law.h"

namespace sampleline::dem {
namespace {

// Mass of a sphere of the ore (2830 kg/m^3, the study) of diameter d.
double SphereMass(double d) { return 2830.0 * std::numbers::pi / 6.0 * d * d * d; }

const ContactSide kSampler{SurfaceKind::kSampler, 0.0, 0.0};
const ContactSide kBelt{SurfaceKind::kBelt, 0.0, 0.0};
ContactSide Sphere(double d) { return {SurfaceKind::kParticle, 0.5 * d, SphereMass(d)}; }

TEST(ContactLawTest, FrictionPerPairTypeIsTheStudys) {
  const DemMaterial m;
  // The study's table: particle-particle 0.90, particle-sampler 0.50, particle-belt 0.70.
  EXPECT_EQ(PairFriction(m, SurfaceKind::kParticle, SurfaceKind::kParticle), 0.90);
  EXPECT_EQ(PairFriction(m, SurfaceKind::kParticle, SurfaceKind::kSampler), 0.50);
  EXPECT_EQ(PairFriction(m, SurfaceKind::kSampler, SurfaceKind::kParticle), 0.50);
  EXPECT_EQ(PairFriction(m, SurfaceKind::kBelt, SurfaceKind::kParticle), 0.70);
  EXPECT_THROW(PairFriction(m, SurfaceKind::kBelt, SurfaceKind::kSampler), std::invalid_argument);
}

TEST(ContactLawTest, ReducedTreatsZeroAsInfinite) {
  EXPECT_DOUBLE_EQ(Reduced(2.0, 2.0), 1.0);  // 1 / (1/2 + 1/2)
  EXPECT_DOUBLE_EQ(Reduced(3.0, 0.0), 3.0);  // a wall: infinite radius and mass
  EXPECT_DOUBLE_EQ(Reduced(0.0, 5.0), 5.0);
}

TEST(ImpulseContactLawTest, FrictionCapIsThePairsCoefficient) {
  ContactKnobs unscaled;
  unscaled.friction_scale = 1.0;
  const ImpulseContactLaw law(DemMaterial{}, unscaled);
  // Bullet caps the friction impulse at mu times the normal impulse: mu is the study's
  // coefficient of the pair, whatever the sizes (0.90 / 0.50 / 0.70, the study).
  EXPECT_EQ(law.SolverParams({Sphere(0.0025), Sphere(0.015), 0.0}).friction, 0.90);
  EXPECT_EQ(law.SolverParams({Sphere(0.010), kSampler, 0.0}).friction, 0.50);
  EXPECT_EQ(law.SolverParams({kBelt, Sphere(0.010), 0.0}).friction, 0.70);
  // The shipped friction_scale (0.75, docs/calibration.md) scales every pair alike.
  const ImpulseContactLaw calibrated(DemMaterial{}, ContactKnobs{});
  EXPECT_NEAR(calibrated.SolverParams({Sphere(0.010), kSampler, 0.0}).friction, 0.50 * 0.75, 1e-15);
}

TEST(ImpulseContactLawTest, RollingArmIsMuRTimesTheReducedRadius) {
  const ImpulseContactLaw law(DemMaterial{}, ContactKnobs{});
  // Two 10 mm spheres: R* = 1 / (1/5 mm + 1/5 mm) = 2.5 mm; arm = mu_r R* rolling_scale =
  // 0.69 x 2.5 mm x 0.14 (the shipped rolling_scale, docs/calibration.md) = 0.2415 mm. Against
  // a wall R* = R = 5 mm: 0.483 mm.
  EXPECT_NEAR(law.SolverParams({Sphere(0.010), Sphere(0.010), 0.0}).rolling_friction_m, 0.2415e-3,
              1e-12);
  EXPECT_NEAR(law.SolverParams({Sphere(0.010), kSampler, 0.0}).rolling_friction_m, 0.483e-3, 1e-12);
}

TEST(ImpulseContactLawTest, ImpulseRestitutionIsTheStudysTimesTheScale) {
  DemMaterial m;
  ContactKnobs knobs;
  // The study: e = 0.30, applied per impact as Bullet's restitution (scale 1).
  EXPECT_DOUBLE_EQ(ImpulseContactLaw(m, knobs).SolverParams({Sphere(0.01), kBelt, 0.0}).restitution,
                   0.30);
  knobs.restitution_scale = 4.0;  // 1.2 would create energy: capped at 1
  EXPECT_EQ(ImpulseContactLaw(m, knobs).SolverParams({Sphere(0.01), kBelt, 0.0}).restitution, 1.0);
  EXPECT_FALSE(ImpulseContactLaw(m, ContactKnobs{}).SolverParams({Sphere(0.01), kBelt, 0.0}).soft);
}

TEST(ImpulseContactLawTest, SoftNormalMappingReboundsWithTheStudysRestitution) {
  ContactKnobs knobs;
  knobs.soft_contacts = true;
  const DemMaterial m;
  const ImpulseContactLaw law(m, knobs);
  const ContactSide a = Sphere(0.010);
  const BulletContactParams p = law.SolverParams({a, kSampler, 0.0});
  ASSERT_TRUE(p.soft);
  const double m_eff = a.mass_kg;  // against a wall
  // The mapped spring-dashpot, integrated here (semi-implicit Euler, 1e5 steps per contact
  // time): an impact at any speed leaves at e v with e = 0.30 (a linear oscillator's
  // restitution does not depend on speed).
  const double period = std::numbers::pi * std::sqrt(m_eff / p.stiffness_n_per_m);
  const double h = period / 1e5;
  double x = 0.0;  // overlap
  double v = 1.0;  // approach speed, m/s
  while (true) {
    const double force = p.stiffness_n_per_m * x + p.damping_n_s_per_m * v;
    v -= force / m_eff * h;
    x += v * h;
    if (x <= 0.0) break;
  }
  EXPECT_NEAR(-v, m.restitution, 1e-3);
  // The linear spring stores the impact energy at Hertz's peak overlap for the reference
  // speed: 1/2 k delta^2 = 1/2 m v^2 = (8/15) E* sqrt(R) delta^(5/2).
  const double v_ref = knobs.reference_impact_speed_m_per_s;
  const double delta = std::sqrt(m_eff * v_ref * v_ref / p.stiffness_n_per_m);
  const double e_star =
      1.0 / ((1 - 0.0625) / m.young_particle_pa + (1 - 0.0625) / m.young_boundary_pa);
  EXPECT_NEAR(8.0 / 15.0 * e_star * std::sqrt(a.radius_m) * std::pow(delta, 2.5),
              0.5 * m_eff * v_ref * v_ref, 1e-9 * m_eff * v_ref * v_ref);
}

TEST(ImpulseContactLawTest, AdhesionIsTheFractionOfTheLighterWeightInsideTheDistance) {
  const ImpulseContactLaw law(DemMaterial{}, ContactKnobs{});
  const ContactSide fine = Sphere(0.0025);
  const ContactSide coarse = Sphere(0.015);
  // The study: constant force 0.58 x weight while the gap is under 1.25 mm. A 2.5 mm sphere
  // weighs 2830 x pi/6 x (2.5e-3)^3 = 2.3153e-5 kg: 0.58 x 2.3153e-5 x 9.81 = 1.3174e-4 N,
  // also against a 15 mm one (the lighter of the two decides).
  EXPECT_NEAR(law.AdhesionForce({fine, coarse, 0.0}), 1.31735e-4, 1e-8);
  EXPECT_NEAR(law.AdhesionForce({coarse, fine, 0.001}), 1.31735e-4, 1e-8);
  // A 15 mm sphere on a blade: 216 x the 2.5 mm mass (5.0010e-3 kg): 0.028455 N.
  EXPECT_NEAR(law.AdhesionForce({coarse, kSampler, -1e-4}), 0.028455, 1e-6);
  EXPECT_EQ(law.AdhesionForce({fine, kSampler, 0.00125}), 0.0);  // at the distance: off
  EXPECT_EQ(law.adhesion_range_m(), 0.00125);
}

TEST(ContactTableTest, CachesTheLawPerPairAndIsSymmetric) {
  const ImpulseContactLaw law(DemMaterial{}, ContactKnobs{});
  const ContactTable t(law, {0.0025, 0.01}, 2830.0);
  for (int i = 0; i < t.size(); ++i) {
    for (int j = 0; j < t.size(); ++j) {
      if (IsWall(t.side(i).kind) && IsWall(t.side(j).kind)) continue;
      EXPECT_EQ(t.Params(i, j).friction, t.Params(j, i).friction);
      EXPECT_EQ(t.Params(i, j).stiffness_n_per_m, t.Params(j, i).stiffness_n_per_m);
      EXPECT_EQ(t.Params(i, j).rolling_friction_m,
                law.SolverParams({t.side(i), t.side(j), 0.0}).rolling_friction_m);
      EXPECT_EQ(t.AdhesionForce(i, j, 0.0), t.AdhesionForce(j, i, 0.0));
    }
  }
  EXPECT_EQ(t.side(t.sampler_index()).kind, SurfaceKind::kSampler);
  EXPECT_EQ(t.side(t.belt_index()).kind, SurfaceKind::kBelt);
  EXPECT_THROW(ContactTable(law, {0.0}, 2830.0), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::dem
