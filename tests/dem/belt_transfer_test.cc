// The belt-transfer experiment's parts (dem/lab/belt_transfer_belt.h,
// dem/lab/belt_transfer_discharge.h): a running belt carries what lands on it at its speed,
// and the discharge counter bins per-class mass as `sampleline calibrate segregation`
// reads it. Every expected number says where it comes from.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "dem/lab/belt_transfer_belt.h"
#include "dem/lab/belt_transfer_discharge.h"
#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"

namespace sampleline::dem {
namespace {

// A 10 mm sphere set down on belt 2 (0.10 m/s, the study) from rest: friction (particle-
// belt 0.70 * the calibrated friction_scale 0.75, dem_config.h) accelerates it at mu g =
// 5.2 m/s2 until it rolls without slipping, within v / (mu g) = 19 ms of sliding (a sliding
// sphere reaches rolling at 2/7 of that for the spin, so sooner); then the rolling
// resistance brings it to rest on the belt, carried at the belt's speed. After 0.5 s its
// speed must be the belt's within 2 % and it must have stayed on the belt's surface (its
// centre one radius above it, within 0.1 mm: Bullet's wall margin is 0.01 mm).
TEST(BeltTransferTest, RunningBeltCarriesAParticleAtItsSpeed) {
  const DemConfig config;
  LabWorld lab(config, {0.010}, 2830.0, 1);
  ParticleWorld& world = lab.world;
  RunningBelt belt(world, -0.5, 0.5, 0.3, 0.0, 0.10);
  const int slot = world.AddParticle(0, 1, btVector3(0, 0, 0.0051f), btVector3(0, 0, 0));
  const auto steps = static_cast<int>(std::lround(0.5 / config.time_step_s));
  for (int i = 0; i < steps; ++i) {
    belt.Hold();
    world.Step();
  }
  const btVector3 v = world.Velocity(slot);
  EXPECT_NEAR(static_cast<double>(v.x()), 0.10, 0.002);
  EXPECT_NEAR(static_cast<double>(v.y()), 0.0, 0.002);
  EXPECT_NEAR(static_cast<double>(world.Position(slot).z()), 0.005, 1e-4);
  // The belt itself has not moved.
  EXPECT_NEAR(static_cast<double>(world.WallPose(belt.wall()).getOrigin().x()), 0.0, 1e-9);
}

// Counting: each particle once, at its first crossing; bins from the first crossing; the
// masses summed exactly; rows in the data file's format (class, diameter, kg per bin).
TEST(BeltTransferTest, DischargeCounterBinsEachParticleOnce) {
  DischargeCounter counter(2, 0.0, 0.5);
  counter.Count(7, 0, 0.001, 10.2);
  counter.Count(7, 0, 0.001, 10.3);  // the same particle again: not counted
  counter.Count(8, 1, 0.004, 10.8);
  counter.Count(9, 1, 0.004, 11.3);
  const auto bins = counter.BinnedMass();
  ASSERT_EQ(bins.size(), 3u);  // 10.2 + [0, 0.5), [0.5, 1.0), [1.0, 1.5)
  EXPECT_DOUBLE_EQ(bins[0][0], 0.001);
  EXPECT_DOUBLE_EQ(bins[0][1], 0.0);
  EXPECT_DOUBLE_EQ(bins[0][1] + bins[1][1] + bins[2][1], 0.008);
  EXPECT_DOUBLE_EQ(counter.Total()[1], 0.008);
  std::ostringstream csv;
  WriteDischargeHeader(csv);
  counter.WriteRows(csv, 3, {0.0025, 0.0063});
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')),
            "seed,bin_start_s,bin_end_s,class,diameter_m,mass_kg");
  EXPECT_NE(csv.str().find("\n3,0,0.5,0,0.0025,0.001\n"), std::string::npos) << csv.str();
  EXPECT_NE(csv.str().find("\n3,1,1.5,1,0.0063,0.004\n"), std::string::npos) << csv.str();
  EXPECT_THROW(counter.Count(10, 2, 0.001, 12.0), std::invalid_argument);
}

// Observe finds the particles whose centre has passed the plane: a sphere carried by the
// belt from x = -0.02 m at 0.10 m/s crosses x = 0 after 0.2 s (plus the few ms it takes
// to come up to speed, above).
TEST(BeltTransferTest, ObserveCountsACarriedParticleWhenItCrosses) {
  const DemConfig config;
  LabWorld lab(config, {0.010}, 2830.0, 1);
  ParticleWorld& world = lab.world;
  RunningBelt belt(world, -0.5, 0.5, 0.3, 0.0, 0.10);
  world.AddParticle(0, 1, btVector3(-0.02f, 0, 0.0051f), btVector3(0, 0, 0));
  DischargeCounter counter(1, 0.0, 0.01);
  double crossed_at = -1.0;
  const auto steps = static_cast<int>(std::lround(0.4 / config.time_step_s));
  for (int i = 1; i <= steps; ++i) {
    belt.Hold();
    world.Step();
    const double t = i * config.time_step_s;
    counter.Observe(world, t);
    if (crossed_at < 0.0 && counter.Total()[0] > 0.0) crossed_at = t;
  }
  EXPECT_GT(crossed_at, 0.2);
  EXPECT_LT(crossed_at, 0.23);
  EXPECT_DOUBLE_EQ(counter.Total()[0], world.particle(world.active().front()).mass_kg);
}

// The active zone's kinematic carriage (ParticleWorld::Carry / Release,
// belt_transfer_active_zone.h). A 10 mm sphere comes to rest on the belt (0.5 s, the
// first test); carried, it moves exactly at the belt's speed (its pose is anchor + v t in
// double, rounded to float once: within a float ulp at 0.1 m, ~1e-8 m) and leaves the
// solver's count; a second sphere dropped onto it from 5 mm above comes to rest on top of
// it (centres 10 mm apart within 0.1 mm, the wall margin's scale) without pushing it (a
// zero-mass kinematic body: its pose stays anchor + v t); the carried sphere has no pair
// with the belt (both in Bullet's static group), so the pair count is that of the dynamic
// sphere alone; released in mid-air (the belt taken away from under it by moving it
// 1 m on, past the belt's end), it falls freely: g t^2 / 2 = 12.3 mm in 0.05 s, within
// 2 % (the step's first-order integration: g dt t / 2 = 0.1 mm).
TEST(BeltTransferTest, CarriedParticleMovesWithItsBeltAndWakesDynamic) {
  const DemConfig config;
  LabWorld lab(config, {0.010}, 2830.0, 1);
  ParticleWorld& world = lab.world;
  RunningBelt belt(world, -0.5, 0.5, 0.3, 0.0, 0.10);
  const int a = world.AddParticle(0, 1, btVector3(-0.3f, 0, 0.0051f), btVector3(0, 0, 0));
  const double dt = config.time_step_s;
  auto run = [&](double seconds) {
    const auto n = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < n; ++i) {
      belt.Hold();
      world.Step();
    }
    return n;
  };
  run(0.5);
  const btVector3 x0 = world.Position(a);
  world.Carry(a, btVector3(0.10f, 0, 0));
  EXPECT_TRUE(world.carried(a));
  EXPECT_EQ(world.carried_count(), 1);
  const std::int64_t before = world.stats().particle_steps;
  const int b = world.AddParticle(0, 2, x0 + btVector3(0, 0, 0.015f), btVector3(0.10f, 0, 0));
  const int n = run(0.5);
  EXPECT_NEAR(static_cast<double>(world.Position(a).x()),
              static_cast<double>(x0.x()) + 0.10 * n * dt, 1e-7);
  EXPECT_EQ(world.Position(a).z(), x0.z());
  EXPECT_EQ(world.stats().particle_steps - before, n);  // b alone
  const btVector3 ab = world.Position(b) - world.Position(a);
  EXPECT_NEAR(static_cast<double>(ab.length()), 0.010, 1e-4);
  EXPECT_GT(static_cast<double>(ab.z()), 0.009);
  EXPECT_NEAR(static_cast<double>(world.Velocity(b).x()), 0.10, 0.002);
  world.RemoveParticle(b);
  world.Step();
  EXPECT_EQ(world.BroadphasePairCount(), 0);
  // Past the belt's end (it spans x <= 0.5 m), then released.
  world.Translate(a, btVector3(1.0f, 0, 0));
  const btVector3 x1 = world.Position(a);
  world.Release(a);
  EXPECT_FALSE(world.carried(a));
  EXPECT_EQ(world.carried_count(), 0);
  const int m = run(0.05);
  const double fall = static_cast<double>(x1.z() - world.Position(a).z());
  EXPECT_NEAR(fall, 0.5 * kGravityMPerS2 * (m * dt) * (m * dt), 0.02 * fall);
  EXPECT_NEAR(static_cast<double>(world.Position(a).x() - x1.x()), 0.10 * m * dt, 1e-5);
}

}  // namespace
}  // namespace sampleline::dem
