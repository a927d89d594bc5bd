// The soft Hertz-Mindlin law: alone, and a two-sphere head-on collision in a world.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "dem/hertz_mindlin_contact_law.h"
#include "dem/impulse_contact_law.h"
#include "dem/lab/lab_world.h"

namespace sampleline::dem {
namespace {

double SphereMass(double d) { return 2830.0 * std::numbers::pi / 6.0 * d * d * d; }
ContactSide Sphere(double d) { return {SurfaceKind::kParticle, 0.5 * d, SphereMass(d)}; }

TEST(HertzMindlinContactLawTest, StiffnessGivesTheHertzForceAtTheOverlap) {
  const DemMaterial m;
  ContactKnobs nominal;
  nominal.soft_restitution_scale = 1.0;  // the dashpot for e = 0.30 itself
  nominal.soft_friction_scale = 1.0;     // the study's coefficient itself
  const HertzMindlinContactLaw law(m, nominal);
  const ContactSide a = Sphere(0.010);
  // Two 10 mm spheres: E* = 1e7 / (2 x (1 - 0.25^2)) = 5.3333e6 Pa, R* = 2.5 mm; at 10 um
  // overlap Hertz gives F = 4/3 E* sqrt(R*) delta^1.5 = 4/3 x 5.3333e6 x 0.05 x 3.1623e-8
  // = 0.011243 N.
  const BulletContactParams p = law.SolverParams({a, a, -1e-5});
  EXPECT_TRUE(p.soft);
  EXPECT_EQ(p.restitution, 0.0);
  EXPECT_NEAR(p.stiffness_n_per_m * 1e-5, 0.011243, 1e-6);
  // Damping: 2 sqrt(5/6) |beta| sqrt(S_n m*), S_n = 2 E* sqrt(R* delta) = 1686.5 N/m,
  // m* = m / 2 = 7.4089e-4 kg, beta(e = 0.3) = ln 0.3 / sqrt(ln^2 0.3 + pi^2) = -0.35786:
  // c = 2 x 0.91287 x 0.35786 x 1.1178 = 0.73034 N s/m.
  EXPECT_NEAR(p.damping_n_s_per_m, 0.73034, 1e-4);
  EXPECT_EQ(law.SolverParams({a, a, 1e-4}).stiffness_n_per_m, 0.0);  // apart: no spring
  EXPECT_EQ(p.friction, 0.90);
}

// Each law reads its own rolling and friction scales (dem_config.h): the soft law
// soft_rolling_scale and soft_friction_scale, the impulse law rolling_scale and
// friction_scale. Expected values: the pair's sliding friction 0.90 (particle-particle,
// the study) times the law's scale, and the lever arm mu_r R* = 0.69 x 2.5 mm = 1.725 mm
// (two 10 mm spheres) times the law's scale.
TEST(HertzMindlinContactLawTest, ReadsItsOwnRollingAndFrictionScales) {
  const DemMaterial m;
  ContactKnobs k;
  k.rolling_scale = 0.2;
  k.friction_scale = 0.6;
  k.soft_rolling_scale = 0.5;
  k.soft_friction_scale = 1.1;
  const ContactSide a = Sphere(0.010);
  const BulletContactParams soft = HertzMindlinContactLaw(m, k).SolverParams({a, a, -1e-5});
  EXPECT_NEAR(soft.friction, 0.90 * 1.1, 1e-12);
  EXPECT_NEAR(soft.rolling_friction_m, 0.69 * 2.5e-3 * 0.5, 1e-15);
  const BulletContactParams hard = ImpulseContactLaw(m, k).SolverParams({a, a, -1e-5});
  EXPECT_NEAR(hard.friction, 0.90 * 0.6, 1e-12);
  EXPECT_NEAR(hard.rolling_friction_m, 0.69 * 2.5e-3 * 0.2, 1e-15);
  // Not calibrated yet: the soft law's defaults are the impulse law's values, so a scenario
  // that sets neither law's keys gets the soft contacts it got when both shared one set.
  const ContactKnobs defaults;
  EXPECT_EQ(defaults.soft_rolling_scale, defaults.rolling_scale);
  EXPECT_EQ(defaults.soft_friction_scale, defaults.friction_scale);
}

struct Collision {
  double contact_time_s = 0.0;
  double restitution = 0.0;
};

// Two equal spheres meet head-on at relative speed v (along x; gravity acts on both alike).
Collision HeadOn(double restitution, double d, double v, double dt, double dashpot_scale = 1.0) {
  DemConfig config;
  config.contact_law = ContactLawKind::kHertzMindlin;
  config.knobs.soft_restitution_scale = dashpot_scale;
  config.material.restitution = restitution;
  config.material.adhesion_fraction = 0.0;  // the bare contact
  config.time_step_s = dt;
  config.solver_iterations = 50;
  LabWorld lab(config, {d}, 2830.0, 1);
  ParticleWorld& world = lab.world;
  const auto r = static_cast<btScalar>(0.5 * d);
  const auto gap = static_cast<btScalar>(2e-4);
  const auto half_v = static_cast<btScalar>(0.5 * v);
  const int a = world.AddParticle(0, 0, btVector3(-r - gap, 0, 0), btVector3(half_v, 0, 0));
  const int b = world.AddParticle(0, 1, btVector3(r + gap, 0, 0), btVector3(-half_v, 0, 0));
  Collision out;
  int in_contact = 0;
  bool touched = false;
  for (int i = 0; i < 200000; ++i) {
    world.Step();
    const double dist = static_cast<double>((world.Position(b) - world.Position(a)).length());
    if (dist < d) {
      ++in_contact;
      touched = true;
    } else if (touched) {
      break;
    }
  }
  out.contact_time_s = in_contact * dt;
  out.restitution = static_cast<double>(world.Velocity(b).x() - world.Velocity(a).x()) / v;
  return out;
}

// The same head-on impact as an ODE of the overlap, m* delta'' = -(k delta + c delta'), with
// the law's own k(delta) and c(delta), integrated finely (semi-implicit Euler, 1e-8 s).
// `tension`: whether the dashpot may pull (the textbook model) or the force is cut at 0
// (a unilateral contact, as Bullet's solver and any contact that can separate).
Collision Ode(const HertzMindlinContactLaw& law, const ContactSide& s, double v0, bool tension) {
  const double m_eff = 0.5 * s.mass_kg;
  double x = 0.0;
  double v = v0;
  double t = 0.0;
  const double h = 1e-8;
  do {
    const BulletContactParams p = law.SolverParams({s, s, -x});
    double f = p.stiffness_n_per_m * x + p.damping_n_s_per_m * v;
    if (!tension) f = std::max(f, 0.0);
    v -= f / m_eff * h;
    x += v * h;
    t += h;
  } while (x > 0.0);
  return {t, -v / v0};
}

TEST(HertzMindlinContactLawTest, HeadOnCollisionFollowsHertzAndTheMappedDamping) {
  DemConfig config;
  config.material.restitution = 0.30;
  config.knobs.soft_restitution_scale = 1.0;  // the nominal dashpot, before calibration
  const HertzMindlinContactLaw law(config.material, config.knobs);
  const double d = 0.010;
  const double v = 1.0;
  const ContactSide s = Sphere(d);
  const double t_c = law.HertzContactTime(s, s, v);
  // Johnson: 2.868 (m*^2 / (R* E*^2 v))^(1/5) = 2.868 (7.4089e-4^2 / (2.5e-3 x 5.3333e6^2))^0.2
  // = 1.0842 ms for two 10 mm spheres at 1 m/s.
  EXPECT_NEAR(t_c, 1.0842e-3, 1e-7);
  // Elastic (e -> 1, no damping): the world's contact lasts the Hertz time (to 3 %, and
  // one step) and gives the energy back (Bullet's implicit step loses about 2 %).
  const Collision elastic = HeadOn(0.999, d, v, t_c / 200.0);
  EXPECT_NEAR(elastic.contact_time_s, t_c, 0.03 * t_c);
  EXPECT_GT(elastic.restitution, 0.95);
  // Damped: the mapped dashpot gives e = 0.300 exactly if it may pull at the end of the
  // contact (the textbook Hertz-Mindlin result, checked here), but a contact cannot pull:
  // cut at zero force, the same k and c give e = 0.397 and 1.256 ms. The world follows the
  // unilateral ODE: to 0.02 in e and 3 % in contact time.
  const Collision textbook = Ode(law, s, v, true);
  EXPECT_NEAR(textbook.restitution, 0.30, 1e-3);
  const Collision unilateral = Ode(law, s, v, false);
  const Collision world = HeadOn(0.30, d, v, t_c / 200.0);
  std::printf("e = 0.3: world e %.4f, %.4g ms; unilateral ODE e %.4f, %.4g ms\n", world.restitution,
              world.contact_time_s * 1e3, unilateral.restitution, unilateral.contact_time_s * 1e3);
  EXPECT_NEAR(world.restitution, unilateral.restitution, 0.02);
  EXPECT_NEAR(world.contact_time_s, unilateral.contact_time_s, 0.03 * unilateral.contact_time_s);
  // At the stage's largest step for these sides (the Hertz time at the 2.4 m/s reference
  // speed over 20, against the stiffer sampler), still within 0.05 in e.
  const ContactSide wall{SurfaceKind::kSampler, 0.0, 0.0};
  const Collision coarse = HeadOn(0.30, d, v, law.MaxTimeStep(s, wall));
  std::printf("e = 0.3 at the largest step %.3g s: e %.4f, %.4g ms\n", law.MaxTimeStep(s, wall),
              coarse.restitution, coarse.contact_time_s * 1e3);
  EXPECT_NEAR(coarse.restitution, unilateral.restitution, 0.05);
}

TEST(HertzMindlinContactLawTest, CalibratedDashpotReboundsAtTheStudysRestitution) {
  // The shipped soft_restitution_scale comes from the drop test (a 10 mm sphere on the
  // sampler plate, docs/calibration.md). Hertz-Mindlin's rebound depends on beta alone (k and
  // c scale together with E*, R* and m*), so the same scale must give e = 0.30 head-on
  // between two spheres too: the unilateral ODE to 0.01 (the drop test's bisection and
  // the world's step), the world to 0.02 as above.
  DemConfig config;
  ASSERT_LT(config.knobs.soft_restitution_scale, 1.0);
  const HertzMindlinContactLaw law(config.material, config.knobs);
  const ContactSide s = Sphere(0.010);
  const Collision unilateral = Ode(law, s, 1.0, false);
  EXPECT_NEAR(unilateral.restitution, 0.30, 0.01);
  const double t_c = law.HertzContactTime(s, s, 1.0);
  const Collision world =
      HeadOn(0.30, 0.010, 1.0, t_c / 200.0, config.knobs.soft_restitution_scale);
  EXPECT_NEAR(world.restitution, 0.30, 0.02);
}

}  // namespace
}  // namespace sampleline::dem
