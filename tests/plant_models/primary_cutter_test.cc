// The primary cutter station alone (with the feed station it cuts into; no line): the
// increment, the crossing times, the discharge, a stall and an overflow.

#include "plant_models/stations/primary_cutter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "plant_models/extraction.h"
#include "plant_models/per_class.h"
#include "plant_models/stations/feeders.h"
#include "tests/plant_models/station_fixture.h"

namespace sampleline::plant {
namespace {

using kernel::Seconds;

struct Discharged {
  int cycle = -1;
  PerClass kg;
  kernel::SimTime at;
};

// The feed station and the cutter, wired as the line wires them; the discharge is caught.
struct Station : StationFixture {
  explicit Station(const LineConfig& c)
      : StationFixture(c), feed(config, sim, book), cutter(config, sim, book, feed) {
    feed.Connect(&cutter);
    cutter.ConnectDischarge([this](int cycle, const PerClass& kg) {
      discharged.push_back({cycle, kg, sim.now()});
    });
    feed.Start();
  }
  /// fed - mill - cutter - discharged, relative to fed (round-off only).
  double Residual() const {
    MassBalance b = EmptyBalance();
    feed.AddTo(b);
    cutter.AddTo(b);
    for (const auto& d : discharged) AddTo(b.belt_1_kg, d.kg);
    return b.MaxRelativeResidual();
  }
  FeedStation feed;
  PrimaryCutter cutter;
  std::vector<Discharged> discharged;
};

LineConfig OneCycle() {
  LineConfig c;
  c.cycles = 2;
  return c;
}

bool HasAlarm(const CycleBook& book, const std::string& rule) {
  return std::any_of(book.alarms().begin(), book.alarms().end(),
                     [&](const AlarmEvent& a) { return a.rule == rule; });
}

// Independent of CVODE: the trapezoidal profile in closed form, and the increment
// Q / W * integral of overlap(u(t)) dt by midpoint quadrature (step 1e-5 s).
double AnalyticIncrementKg(const LineConfig& c) {
  const double v = c.primary.speed_m_per_s, a = c.primary.acceleration_m_per_s2;
  const double d = c.primary.deceleration_m_per_s2;
  const double clear = c.primary.park_clearance_m, w = c.feed.stream_width_m;
  const double ap = c.primary.aperture_m;
  const double travel = 2.0 * clear + w + ap;
  const double t1 = v / a, s1 = 0.5 * v * t1;    // end of the ramp up
  const double s2 = travel - v * v / (2.0 * d);  // start of braking
  const double t2 = t1 + (s2 - s1) / v, t3 = t2 + v / d;
  auto position = [&](double t) {
    if (t < t1) return 0.5 * a * t * t;
    if (t < t2) return s1 + v * (t - t1);
    const double u = std::min(t, t3) - t2;
    return s2 + v * u - 0.5 * d * u * u;
  };
  const double dt = 1e-5;
  double c_s = 0.0;
  for (double t = 0.5 * dt; t < t3; t += dt) {
    const double lead = position(t) - clear;
    c_s += std::max(0.0, std::min(lead, w) - std::max(lead - ap, 0.0)) / w * dt;
  }
  return c.feed.total_rate_kg_per_s * c_s;
}

TEST(PrimaryCutter, CorrectCutterTakesQTimesAOverV) {
  // The study: for a cutter at constant speed through the whole stream the increment is
  // Q A_p / V = 20.278 kg/s * 0.05 m / 0.45 m/s = 2.2531 kg, class by class in the feed's
  // proportions (25/25/30/15/5 %).
  Station s{OneCycle()};
  s.cutter.ScheduleCut(Seconds(10), 0);
  s.sim.RunUntil(Seconds(30));
  const PrimaryCutEvent& cut = s.book.at(0).primary;
  const double q = s.config.feed.total_rate_kg_per_s;
  const double expected = q * 0.05 / 0.45;
  EXPECT_NEAR(Sum(cut.increment_kg), expected, 1e-7 * expected);
  for (std::size_t j = 0; j < s.config.material.classes.size(); ++j) {
    EXPECT_NEAR(cut.increment_kg[j], expected * s.config.material.classes[j].mass_fraction,
                1e-7 * expected);
  }
  EXPECT_TRUE(cut.constant_speed);
  EXPECT_FALSE(cut.stalled);
  EXPECT_EQ(cut.start_s, 10.0);
  // Crossing times, from the trapezoidal profile: full speed after 0.30 s (0.0675 m),
  // leading edge at the stream (s = 0.20 m) at 0.30 + 0.1325 / 0.45 = 0.59444 s, trailing
  // edge out (s = 0.55 m) at 0.30 + 0.4825 / 0.45 = 1.37222 s, parked at 1.96667 s.
  EXPECT_NEAR(cut.enter_s - cut.start_s, 0.594444, 2e-6);
  EXPECT_NEAR(cut.leave_s - cut.start_s, 1.372222, 2e-6);
  EXPECT_NEAR(cut.end_s - cut.start_s, 1.966667, 2e-6);
  EXPECT_NEAR(cut.speed_enter_m_per_s, 0.45, 1e-9);
  EXPECT_NEAR(cut.speed_leave_m_per_s, 0.45, 1e-9);
  // The discharge reaches belt 1 discharge_delay + discharge_duration = 1 + 3.5 s after
  // the trailing edge left the stream, all of the increment, once.
  ASSERT_EQ(s.discharged.size(), 1u);
  EXPECT_EQ(s.discharged[0].cycle, 0);
  EXPECT_EQ(s.discharged[0].at, kernel::SimTime::FromSecondsRounded(cut.leave_s + 4.5));
  EXPECT_EQ(s.discharged[0].kg, cut.increment_kg);
  EXPECT_FALSE(s.cutter.cutting());
  // Mass: fed = mill feed + cutter + discharged, to round-off.
  EXPECT_LT(s.Residual(), 1e-12);
  // And the analytic quadrature agrees (a check on the check).
  EXPECT_NEAR(AnalyticIncrementKg(s.config), expected, 1e-4 * expected);
}

TEST(PrimaryCutter, AlternatesDirectionAndTakesTheSameIncrement) {
  // The stream is uniform across its width: both directions take Q A / V.
  Station s{OneCycle()};
  s.cutter.ScheduleCut(Seconds(10), 0);
  s.cutter.ScheduleCut(Seconds(40), 1);
  s.sim.RunUntil(Seconds(60));
  EXPECT_EQ(s.book.at(0).primary.direction, +1);
  EXPECT_EQ(s.book.at(1).primary.direction, -1);
  EXPECT_NEAR(Sum(s.book.at(0).lot_kg), Sum(s.book.at(1).lot_kg), 1e-7);
  EXPECT_LT(s.Residual(), 1e-12);
}

TEST(PrimaryCutter, StillAcceleratingInTheStreamTakesTheRealMotionsIncrement) {
  // Park clearance 2 cm: the cutter meets the stream after 2 cm of its 6.75 cm ramp, at
  // sqrt(2 * 1.5 * 0.02) = 0.245 m/s; the increment is the integral of the real motion
  // (AnalyticIncrementKg), and the station says it was not at constant speed.
  LineConfig c = OneCycle();
  c.primary.park_clearance_m = 0.02;
  Station s{c};
  s.cutter.ScheduleCut(Seconds(10), 0);
  s.sim.RunUntil(Seconds(30));
  const PrimaryCutEvent& cut = s.book.at(0).primary;
  EXPECT_FALSE(cut.constant_speed);
  EXPECT_NEAR(cut.speed_enter_m_per_s, std::sqrt(2.0 * 1.5 * 0.02), 1e-6);
  const double real = AnalyticIncrementKg(c);
  EXPECT_NEAR(Sum(cut.increment_kg), real, 2e-4 * real);
  EXPECT_TRUE(HasAlarm(s.book, "primary_not_constant_speed"));
}

TEST(PrimaryCutter, AStallHoldsTheApertureInTheStream) {
  // Stalled at the stream centre (s = 0.375 m) for 5 s, then a new ramp from rest. From
  // the profile: the centre at 0.30 + (0.375 - 0.0675) / 0.45 = 0.98333 s; moving again
  // at 5.98333 s, full speed 0.30 s (0.0675 m) later at s = 0.4425 m, braking at
  // s = 0.75 - 0.0675 = 0.6825 m after (0.6825 - 0.4425) / 0.45 = 0.53333 s, parked 0.30 s
  // later: 7.11667 s after the command. The aperture lies wholly in the stream (overlap
  // A / W = 1/6) from s = 0.25 to 0.50 m: 0.27778 + 5 + 0.30 + 0.12778 = 5.70556 s instead
  // of 0.25 / 0.45 = 0.55556 s, so the increment grows by Q (5.15 / 6) s = 17.405 kg.
  // A 1 m3 bucket: no overflow.
  LineConfig c = OneCycle();
  c.primary.capacity_m3 = 1.0;
  Station s{c};
  s.cutter.ArmStall(5.0);
  s.cutter.ScheduleCut(Seconds(10), 0);
  s.sim.RunUntil(Seconds(40));
  const PrimaryCutEvent& cut = s.book.at(0).primary;
  const double q = c.feed.total_rate_kg_per_s;
  EXPECT_TRUE(cut.stalled);
  EXPECT_FALSE(cut.constant_speed);
  EXPECT_NEAR(cut.end_s - cut.start_s, 7.116667, 2e-6);
  EXPECT_NEAR(Sum(cut.increment_kg), q * (0.05 / 0.45 + 5.15 / 6.0), 1e-6 * q);
  EXPECT_TRUE(HasAlarm(s.book, "primary_stall"));
  EXPECT_TRUE(HasAlarm(s.book, "primary_stall_cleared"));
  EXPECT_LT(s.Residual(), 1e-12);
}

TEST(PrimaryCutter, AnOverfullBucketSpillsToTheMillFeed) {
  // The same stall with the default bucket, 0.006 m3 * 1700 kg/m3 = 10.2 kg: the
  // 19.66 kg increment spills its excess back into the main stream, the cycle's lot is
  // the bucket's capacity, and the balance still closes.
  Station s{OneCycle()};
  s.cutter.ArmStall(5.0);
  s.cutter.ScheduleCut(Seconds(10), 0);
  s.sim.RunUntil(Seconds(40));
  EXPECT_NEAR(Sum(s.book.at(0).lot_kg), 0.006 * 1700.0, 1e-9);
  EXPECT_TRUE(HasAlarm(s.book, "primary_cutter_overflow"));
  EXPECT_LT(s.Residual(), 1e-12);
}

TEST(PrimaryCutter, ACutCommandedDuringACutIsSkipped) {
  // A second command 1 s into the first cut (which lasts 1.97 s) is refused with an alarm.
  Station s{OneCycle()};
  s.cutter.ScheduleCut(Seconds(10), 0);
  s.cutter.ScheduleCut(Seconds(11), 1);
  s.sim.RunUntil(Seconds(30));
  EXPECT_TRUE(HasAlarm(s.book, "primary_cut_skipped"));
  EXPECT_FALSE(s.book.at(1).cut);
  EXPECT_EQ(s.discharged.size(), 1u);
}

TEST(PrimaryKinematics, OverlapFraction) {
  // Aperture 5 cm, stream 30 cm, clearance 20 cm: the overlap ramps from 0 at s = 0.20 to
  // A / W = 1/6 at s = 0.25, holds to s = 0.50 and falls to 0 at s = 0.55.
  PrimaryKinematics k;
  EXPECT_EQ(k.OverlapFraction(0.19), 0.0);
  EXPECT_NEAR(k.OverlapFraction(0.225), 0.025 / 0.3, 1e-15);
  EXPECT_NEAR(k.OverlapFraction(0.40), 0.05 / 0.3, 1e-15);
  EXPECT_NEAR(k.OverlapFraction(0.525), 0.025 / 0.3, 1e-15);
  EXPECT_EQ(k.OverlapFraction(0.56), 0.0);
}

}  // namespace
}  // namespace sampleline::plant
