#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "plant_models/stations/vezin.h"

namespace sampleline::plant {
namespace {

using K = FaultConfig::Kind;

LineResults RunWith(LineConfig config, int cycles = 1) {
  config.cycles = cycles;
  config.state_sample_period_s = 0.0;
  GeometricPassModel model;
  return RunLine(config, model);
}

int CountAlarms(const LineResults& r, const std::string& rule) {
  return static_cast<int>(std::count_if(r.alarms.begin(), r.alarms.end(),
                                        [&](const AlarmEvent& a) { return a.rule == rule; }));
}

Verdict VerdictOf(const std::vector<CheckResult>& checks, const std::string& rule) {
  for (const auto& c : checks) {
    if (c.rule == rule) return c.verdict;
  }
  ADD_FAILURE() << "no check " << rule;
  return Verdict::kFail;
}

const double kQ = TonnesPerHourToKgPerS(73.0);  // 20.278 kg/s

TEST(Faults, FeederTripHalvesTheIncrementAndTheFeed) {
  // feeder_1 (half the rate) trips from 5 s to 25 s, over the cut at 10 s: the increment
  // is 0.5 Q A / V, and the feeders deliver 0.5 Q * 20 s less over the run.
  LineConfig config;
  config.faults = {{K::kFeederTrip, 5.0, 20.0, "feeder_1", 1}};
  const LineResults r = RunWith(config);
  EXPECT_EQ(CountAlarms(r, "feeder_trip"), 1);
  EXPECT_EQ(CountAlarms(r, "feeder_restart"), 1);
  EXPECT_NEAR(Sum(r.cycles[0].lot_kg), 0.5 * kQ * 0.05 / 0.45, 1e-7);
  const double t_end = r.balance.time.seconds();
  EXPECT_NEAR(Sum(r.balance.fed_kg), kQ * t_end - 0.5 * kQ * 20.0, 1e-9 * kQ * t_end);
  EXPECT_LT(r.balance.MaxRelativeResidual(), 1e-12);
}

TEST(Faults, BeltStopDelaysTheBurdenAndCanLoseIt) {
  // Belt 1 stops for 20 s while the burden rides it (laid at 15.9 s): the head arrives
  // 20 s later (155.36 s instead of 135.36 s), still inside the window.
  LineConfig short_stop;
  short_stop.faults = {{K::kBeltStop, 20.0, 20.0, "sample_belt_1", 1}};
  const LineResults a = RunWith(short_stop);
  EXPECT_NEAR(*a.cycles[0].pile_head_s, 135.36 + 20.0, 0.02);
  EXPECT_EQ(Sum(a.cycles[0].lost_kg), 0.0);
  EXPECT_EQ(CountAlarms(a, "belt_stop"), 1);
  EXPECT_EQ(CountAlarms(a, "belt_restart"), 1);
  // Belt 2 stops for 150 s from 50 s (the burden landed at 29.4 s): head at 285.36 s,
  // after the vezin parked (about 251.6 s): the whole increment is lost to the rejects,
  // the sample is empty and so has no extraction; the timing check names it.
  LineConfig long_stop;
  long_stop.faults = {{K::kBeltStop, 50.0, 150.0, "sample_belt_2", 1}};
  const LineResults b = RunWith(long_stop);
  const auto& c = b.cycles[0];
  EXPECT_NEAR(*c.pile_head_s, 135.36 + 150.0, 0.02);
  EXPECT_NEAR(Sum(c.lost_kg), Sum(c.lot_kg), 1e-12);
  EXPECT_EQ(Sum(c.sample_kg), 0.0);
  EXPECT_FALSE(HasExtraction(c.extraction));
  EXPECT_EQ(VerdictOf(c.checks, "increment_head_after_vezin_start"), Verdict::kPass);
  EXPECT_EQ(VerdictOf(c.checks, "increment_tail_before_vezin_stop"), Verdict::kFail);
  EXPECT_LT(b.balance.MaxRelativeResidual(), 1e-12);
}

TEST(Faults, BeltStopWhileDischargingSplitsTheIncrement) {
  // Belt 2 stops 3 s into the discharge (head at 135.36 s) for 10 s: the discharge
  // pauses, so the tail comes 10 s later (145.885 + 10 s) and the increments straddle
  // the pause; the lot is still split exactly.
  LineConfig config;
  config.faults = {{K::kBeltStop, 138.36, 10.0, "sample_belt_2", 1}};
  const LineResults r = RunWith(config);
  const auto& c = r.cycles[0];
  EXPECT_NEAR(*c.pile_tail_s - *c.pile_head_s, 10.52 + 10.0, 0.02);
  for (std::size_t j = 0; j < c.lot_kg.size(); ++j) {
    EXPECT_NEAR(c.sample_kg[j] + c.reject_kg[j], c.lot_kg[j], 1e-12);
  }
}

TEST(Faults, SensorMissKeepsTheRotorTurningUntilTheBackupStop) {
  // Original timing: stop command at 250 s, flag seen on the next pass at ~251.5 s.
  const LineResults ok = RunWith(LineConfig{});
  // One miss: the rotor creeps one more turn (at ~0.3 of w0 = 0.45 / 0.09708 = 4.635 rad/s,
  // ~4.5 s a turn) and parks at the flag on the next pass.
  LineConfig one;
  one.faults = {{K::kSensorMiss, 0.0, 0.0, "", 1}};
  const LineResults a = RunWith(one);
  EXPECT_EQ(CountAlarms(a, "sensor_missed_flag"), 1);
  EXPECT_EQ(CountAlarms(a, "vezin_backup_stop"), 0);
  const double extra = *a.cycles[0].vezin_park_s - *ok.cycles[0].vezin_park_s;
  EXPECT_GT(extra, 2.0 * std::numbers::pi / 4.635);  // slower than a full-speed turn
  EXPECT_LT(extra, 2.0 * std::numbers::pi / (0.3 * 4.635) + 0.5);
  // Both park past the flag by the brake's stopping angle w^2 J / (2 T_brake) (the drag only
  // shortens it): the working sensor sees the flag ~1.5 s after the stop command, the rotor
  // still slowing from w0 (at most 4.635^2 x 0.5 / 40 = 0.269 rad); after the missed turn
  // it is at creep speed, 0.3 w0 (0.024 rad; x 1.2 for the e^-4.5 of the decay left).
  const LineConfig d;
  const double flag = d.vezin.park_angle_rad;
  const double stop_rad = d.vezin.rotor_inertia_kg_m2 / (2.0 * d.vezin.brake_torque_n_m);
  const double w0 = d.vezin.cutter_speed_m_per_s / d.vezin.cutting_radius_m;
  EXPECT_GT(*ok.cycles[0].park_angle_rad, flag);
  EXPECT_LT(*ok.cycles[0].park_angle_rad, flag + w0 * w0 * stop_rad);
  EXPECT_GT(*a.cycles[0].park_angle_rad, flag);
  EXPECT_LT(*a.cycles[0].park_angle_rad, flag + 1.2 * (0.09 * w0 * w0) * stop_rad);
  // It never sees the flag: backup stop sensor_timeout (10 s) after the stop command,
  // then the brake: parked within a fraction of a second of 260 s.
  LineConfig never;
  never.faults = {{K::kSensorMiss, 0.0, 0.0, "", 100}};
  const LineResults b = RunWith(never);
  EXPECT_EQ(CountAlarms(b, "vezin_backup_stop"), 1);
  EXPECT_GE(CountAlarms(b, "sensor_missed_flag"), 2);
  EXPECT_NEAR(*b.cycles[0].vezin_park_s, 260.0, 0.2);
  EXPECT_GT(b.cycles[0].passes, ok.cycles[0].passes);
}

TEST(Faults, SensorMissSavesALateTailThatAWorkingSensorLoses) {
  // With belt 1 at 1.5 cm/s and 2.0 m long the tail arrives ~13.5 s after the stop
  // command (see line_test). A working sensor parks the rotor ~1.5 s after the stop and
  // the rest is lost; a rotor that keeps creeping until the backup stop takes increments
  // of that tail: less is lost and more is sampled, and both balances close.
  LineConfig late;
  late.belts.belt_1.speed_m_per_s = 0.015;
  late.belts.belt_1.length_m = 2.0;
  LineConfig late_miss = late;
  late_miss.faults = {{K::kSensorMiss, 0.0, 0.0, "", 100}};
  const LineResults ok = RunWith(late);
  const LineResults miss = RunWith(late_miss);
  EXPECT_LT(Sum(miss.cycles[0].lost_kg), Sum(ok.cycles[0].lost_kg));
  EXPECT_GT(Sum(miss.cycles[0].sample_kg), Sum(ok.cycles[0].sample_kg));
  EXPECT_LT(miss.balance.MaxRelativeResidual(), 1e-12);
  EXPECT_LT(ok.balance.MaxRelativeResidual(), 1e-12);
}

TEST(Faults, ParkedInTheStreamSamplesItsShareOfWhatFalls) {
  // A park flag at 10 deg leaves the 36 deg sector over the stream (0 +- 12 deg). With a
  // late tail the material falling on the parked cutter goes to the sample in the
  // proportion of the stream the sector covers, the rest is lost.
  LineConfig config;
  config.vezin.park_angle_rad = DegToRad(10.0);
  config.belts.belt_1.speed_m_per_s = 0.015;
  config.belts.belt_1.length_m = 2.0;
  const LineResults r = RunWith(config);
  const auto& c = r.cycles[0];
  EXPECT_GE(CountAlarms(r, "vezin_parked_in_stream"), 1);
  EXPECT_EQ(VerdictOf(c.checks, "vezin_parks_outside_stream"), Verdict::kFail);
  const double coverage = VezinGeometry::FromConfig(config.vezin).StreamCoverage(*c.park_angle_rad);
  ASSERT_GT(coverage, 0.0);
  const double parked = Sum(c.parked_sample_kg), lost = Sum(c.lost_kg);
  ASSERT_GT(parked + lost, 0.0);
  EXPECT_NEAR(parked / (parked + lost), coverage, 1e-12);
}

TEST(Faults, PrimaryStallInTheStreamTakesAHeavierIncrement) {
  // The cutter stops dead with its aperture at the stream centre (fully inside) for 2 s,
  // collecting Q A / W per second, then re-accelerates from rest: its 0.0675 m ramp takes
  // 0.30 s instead of 0.15 s at full speed, also fully inside. Increment:
  // Q (A / V + (A / W) (2 + 0.15)) = 20.278 (0.1111 + 0.1667 * 2.15) = 9.519 kg.
  LineConfig config;
  config.faults = {{K::kPrimaryStall, 0.0, 2.0, "", 1}};
  const LineResults r = RunWith(config);
  const auto& cut = r.cycles[0].primary;
  EXPECT_TRUE(cut.stalled);
  EXPECT_FALSE(cut.constant_speed);
  EXPECT_NEAR(Sum(cut.increment_kg), kQ * (0.05 / 0.45 + 0.05 / 0.30 * 2.15), 1e-5);
  EXPECT_EQ(CountAlarms(r, "primary_stall"), 1);
  EXPECT_EQ(VerdictOf(r.cycles[0].checks, "primary_constant_speed"), Verdict::kFail);
  EXPECT_EQ(CountAlarms(r, "primary_cutter_overflow"), 0);  // 5.6 L < 6 L
}

TEST(Faults, LongStallOverflowsTheCutterIntoTheMillFeed) {
  // 3 s stall: Q (0.1111 + 0.1667 * 3.15) = 12.90 kg = 7.6 L > 6 L: the bucket keeps
  // 6 L * 1700 kg/m3 = 10.2 kg, the excess spills back into the main stream.
  LineConfig config;
  config.faults = {{K::kPrimaryStall, 0.0, 3.0, "", 1}};
  const LineResults r = RunWith(config);
  EXPECT_EQ(CountAlarms(r, "primary_cutter_overflow"), 1);
  EXPECT_NEAR(Sum(r.cycles[0].lot_kg), 0.006 * 1700.0, 1e-9);
  EXPECT_EQ(VerdictOf(r.cycles[0].checks, "primary_cutter_no_overflow"), Verdict::kPass);
  EXPECT_LT(r.balance.MaxRelativeResidual(), 1e-12);
}

TEST(Faults, CollectorOverflowGoesToTheRejects) {
  // Two cycles keep about 0.227 kg each; a 0.3 kg collector fills during the second,
  // which overflows the remainder to the rejects (one alarm).
  LineConfig config;
  config.collector.capacity_kg = 0.3;
  const LineResults r = RunWith(config, 2);
  EXPECT_EQ(CountAlarms(r, "collector_overflow"), 1);
  EXPECT_NEAR(Sum(r.balance.sample_kg), 0.3, 1e-12);
  EXPECT_EQ(Sum(r.cycles[0].overflow_kg), 0.0);
  EXPECT_GT(Sum(r.cycles[1].overflow_kg), 0.1);
  EXPECT_NEAR(Sum(r.cycles[0].sample_kg) + Sum(r.cycles[1].sample_kg), 0.3, 1e-12);
}

}  // namespace
}  // namespace sampleline::plant
