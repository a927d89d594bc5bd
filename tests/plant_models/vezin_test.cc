#include "plant_models/stations/vezin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kernel/simulator.h"
#include "plant_models/extraction.h"
#include "plant_models/stations/collector.h"
#include "plant_models/stations/reject_return.h"
#include "tests/plant_models/station_fixture.h"

namespace sampleline::plant {
namespace {

struct Rotor {
  explicit Rotor(const VezinConfig& c)
      : system(VezinGeometry::FromConfig(c), RotorDynamics::FromConfig(c)), sim(1) {
    id = sim.AddSubsystem(system);
    for (int w = 0; w < 4; ++w) {
      sim.OnWitness(id, w, [this, w](double t, std::span<double> x) {
        times[w].push_back(t);
        if (w == VezinRotorSystem::kStopped) {
          RotorState st = RotorState::Of(x);
          st.omega_rad_per_s = 0.0;
          st.WriteTo(x);
          stop_angle = st.theta_rad;
          sim.Deactivate(id);
        }
      });
    }
  }
  VezinRotorSystem system;
  kernel::Simulator sim;
  kernel::SubsystemId id = -1;
  std::vector<double> times[4];
  double stop_angle = 0.0;
};

TEST(VezinRotor, BrakesToRestAsTheClosedFormSays) {
  // J w' = -T_b - c w from w0 = 2 rad/s (J = 0.5, c = 0.5, T_b = 20): w(t) = (w0 + T_b/c)
  // e^(-t c/J) - T_b/c, at rest after tau ln(1 + c w0 / T_b) = ln(1.05) = 0.048790 s,
  // having turned tau (w0 - (T_b / c) ln(1.05)) = 2 - 40 ln(1.05) = 0.048408 rad.
  Rotor r{VezinConfig{}};
  r.system.set_drive({0.0, /*brake_on=*/true, /*sensor_armed=*/false});
  double x0[RotorState::kSize];
  RotorState{3.0, 2.0}.WriteTo(x0);
  r.sim.Activate(r.id, x0);
  r.sim.RunUntil(kernel::Seconds(1));
  ASSERT_EQ(r.times[VezinRotorSystem::kStopped].size(), 1u);
  EXPECT_NEAR(r.times[VezinRotorSystem::kStopped][0], std::log(1.05), 1e-7);
  EXPECT_NEAR(r.stop_angle - 3.0, 2.0 - 40.0 * std::log(1.05), 1e-7);
}

TEST(VezinRotor, OnePassPerTurnAtFullSpeed) {
  // Full drive from rest: w(t) = w0 (1 - e^(-t)), w0 = Vmax / r_e = 0.45 / 0.09708 =
  // 4.6353 rad/s (0.738 turns/s, the study's "about 0.74"). Once settled, successive "enters"
  // are one turn apart, 2 pi / w0 = 1.3555 s, and each pass lasts 0.2447 s (leading lip's
  // outer edge in to trailing lip's out, below).
  const VezinConfig c;
  Rotor r{c};
  const RotorDynamics d = RotorDynamics::FromConfig(c);
  EXPECT_NEAR(d.target_rad_per_s, 0.45 / c.cutting_radius_m, 1e-12);
  EXPECT_NEAR(d.target_rad_per_s / (2.0 * std::numbers::pi), 0.7377, 1e-4);
  r.system.set_drive({d.full_drive_n_m, false, false});
  double x0[RotorState::kSize];
  RotorState{c.park_angle_rad, 0.0}.WriteTo(x0);
  r.sim.Activate(r.id, x0);
  r.sim.RunUntil(kernel::Seconds(40));
  const auto& enter = r.times[VezinRotorSystem::kEnters];
  const auto& leave = r.times[VezinRotorSystem::kLeaves];
  ASSERT_GT(enter.size(), 25u);
  const std::size_t n = enter.size();
  EXPECT_NEAR(enter[n - 1] - enter[n - 2], 2.0 * std::numbers::pi / d.target_rad_per_s, 1e-6);
  // The last enter is followed by its leave, or the run ended inside the pass.
  std::size_t k = n - 2;
  ASSERT_LT(k, leave.size());
  double dt = leave[k] - enter[k];
  if (dt < 0.0) dt = leave[k + 1] - enter[k];
  // The window opens when the leading lip's outer edge meets the stream and closes when
  // the trailing lip's leaves it: the angle beta + w / r_c + 2 atan(l / r_e) at w0 = V / r_e,
  // i.e. (r_e beta + w r_e / r_c + 2 r_e atan(l / r_e)) / V with beta = 2 asin(A / (2 r_e))
  // = 36 deg (r_e = 97.08 mm, config.h), the stream 40 mm wide at its centre r_c = r_e +
  // 20 mm, lip width l = 8 mm: (61.00 + 33.17 + 15.96) mm / 0.45 m/s = 0.2447 s.
  const double r_e = c.cutting_radius_m;
  const double r_c = r_e + 0.02;
  const double beta = 2.0 * std::asin(0.06 / (2.0 * r_e));
  EXPECT_NEAR(beta, 0.1 * 2.0 * std::numbers::pi, 1e-12);  // the plant's 10 % split
  EXPECT_NEAR(dt, (r_e * beta + 0.04 * r_e / r_c + 2.0 * r_e * std::atan2(0.008, r_e)) / 0.45,
              1e-6);
  EXPECT_NEAR(dt, 0.2447, 5e-4);
  // The sensor was never armed and the brake never on: no such crossings.
  EXPECT_TRUE(r.times[VezinRotorSystem::kSensorSeesFlag].empty());
  EXPECT_TRUE(r.times[VezinRotorSystem::kStopped].empty());
}

TEST(VezinGeometry, StreamCoverageOfTheSector) {
  // Sector 36 deg (2 asin(A / 2 r_e) = 0.6283 rad), stream 0 +- 9.79 deg (w / 2 r_c, its
  // centre r_c = 117.08 mm). Leading edge at 180 deg: clear. At 9.79 deg the sector
  // [-26.2, 9.79] covers the whole stream; at 0 deg it covers [-9.79, 0], half of it;
  // wrapped at 369.79 deg the same as at 9.79 deg.
  const VezinGeometry g = VezinGeometry::FromConfig(VezinConfig{});
  const double half = g.stream_half_rad();
  EXPECT_EQ(g.StreamCoverage(std::numbers::pi), 0.0);
  EXPECT_NEAR(g.StreamCoverage(half), 1.0, 1e-12);
  EXPECT_NEAR(g.StreamCoverage(0.0), 0.5, 1e-12);
  EXPECT_NEAR(g.StreamCoverage(half + 2.0 * std::numbers::pi), 1.0, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5), 2.0 * std::numbers::pi - 0.5, 1e-15);
}

// ---- The vezin station alone (no line) ------------------------------------------------

using kernel::Seconds;

// A pass model that keeps a fixed fraction of what fell during the pass.
class KeepFraction final : public CutterPassModel {
 public:
  explicit KeepFraction(double fraction) : fraction_(fraction) {}
  std::string name() const override { return "keep_fraction"; }
  CutterPassResult Pass(const CutterPassRequest& request) override {
    CutterPassResult r;
    const std::size_t n = request.material.classes.size();
    r.fed_kg.assign(n, 0.0);
    for (const auto& seg : request.stream.segments) {
      for (std::size_t j = 0; j < n; ++j)
        r.fed_kg[j] += seg.flow_kg_per_s[j] * (seg.t1_s - seg.t0_s);
    }
    r.sample_kg = r.fed_kg;
    for (double& v : r.sample_kg) v *= fraction_;
    ++passes;
    return r;
  }
  int passes = 0;

 private:
  double fraction_;
};

struct VezinStation : StationFixture {
  explicit VezinStation(const LineConfig& c)
      : StationFixture(c),
        rejects(config, sim, book),
        collector(config, book, rejects),
        vezin(config, sim, book, vezin_feed, model, collector, rejects) {}
  // Residual of fed = sample + reject + in flight, relative.
  double Residual() const {
    MassBalance b = EmptyBalance();
    vezin.AddTo(b);
    collector.AddTo(b);
    rejects.AddTo(b);
    b.fed_kg = vezin_feed.Delivered(sim.now());
    return b.MaxRelativeResidual();
  }
  KeepFraction model{0.5};
  RejectReturn rejects;
  Collector collector;
  Vezin vezin;
};

std::vector<std::string> Rules(const CycleBook& book) {
  std::vector<std::string> rules;
  for (const auto& a : book.alarms()) rules.push_back(a.rule);
  return rules;
}

TEST(Vezin, PassesTakeTheirShareOfAStreamAndTheRestIsRejectOrLost) {
  // A steady 0.1 kg/s stream falls from 0 to 100 s; the vezin starts at 1 s. The first
  // second reaches it parked out of the stream (180 deg): lost, 0.1 kg. Once at speed a
  // pass (leading lip's outer edge in to trailing lip's out, OnePassPerTurnAtFullSpeed)
  // lasts 0.2447 s of every 1.3555 s turn, so the passes see 0.1805 of the stream and keep
  // half of that (KeepFraction): sample about 0.1 * 99 * 0.1805 / 2 = 0.894 kg. Everything
  // is accounted for.
  LineConfig c;
  c.cycles = 1;
  VezinStation s{c};
  const PerClass flow = s.InFeedProportions(0.1);
  s.sim.Schedule(Seconds(0), s.ev_test, [&] { s.vezin_feed.Open(0, s.sim.now(), 0, flow); });
  s.sim.Schedule(Seconds(100), s.ev_test, [&] { s.vezin_feed.Close(0, s.sim.now()); });
  s.vezin.ScheduleStart(Seconds(1), 0);
  s.sim.RunUntil(Seconds(60));
  EXPECT_FALSE(s.vezin.parked());
  EXPECT_LT(s.Residual(), 1e-12);
  s.sim.RunUntil(Seconds(200));
  const CycleRecord& r = s.book.at(0);
  EXPECT_NEAR(Sum(r.lost_kg), 0.1, 1e-12);
  EXPECT_NEAR(Sum(r.sample_kg), 0.1 * 99.0 * (0.2447 / 1.3555) / 2.0, 0.02);
  EXPECT_EQ(static_cast<int>(r.increments.size()), s.model.passes);
  // 99 s at one pass per 1.3555 s turn, less the spin-up from rest (tau = J / c = 1 s: the
  // rotor lags w0 tau = 4.635 rad, 0.74 turns, behind full speed): 72.3 turns, so 72 or 73
  // passes meet material.
  EXPECT_NEAR(s.model.passes, 99.0 / 1.3555 - 0.74, 1.0);
  EXPECT_LT(s.Residual(), 1e-12);
  // Stop command at 1 + 120 s; the sensor sees the flag at 180 deg and the brake stops the
  // rotor just past it: at most w0^2 J / (2 T_brake) = 4.635^2 x 0.5 / 40 = 0.269 rad past
  // (the flag seen at full speed at the latest, the drag only helps; at creep speed 0.024).
  ASSERT_TRUE(r.vezin_stop_s && r.vezin_park_s && r.park_angle_rad);
  EXPECT_EQ(*r.vezin_stop_s, 121.0);
  EXPECT_GT(*r.park_angle_rad, c.vezin.park_angle_rad);
  const double w0 = c.vezin.cutter_speed_m_per_s / c.vezin.cutting_radius_m;
  EXPECT_LT(*r.park_angle_rad, c.vezin.park_angle_rad + w0 * w0 * c.vezin.rotor_inertia_kg_m2 /
                                                            (2.0 * c.vezin.brake_torque_n_m));
  EXPECT_TRUE(s.vezin.parked());
  EXPECT_TRUE(s.book.vezin_done(0));
  EXPECT_TRUE(Rules(s.book).empty());
}

TEST(Vezin, AMissedFlagCostsOneMoreTurnAndTooManyTheBackupStop) {
  // One miss: the rotor turns once more to the flag, a turn closer to its creep speed, so
  // the brake (overshoot ~ J w^2 / 2 T_b) stops it later and nearer the flag. Many: the
  // backup stop after sensor_timeout = 10 s brakes it wherever it is.
  LineConfig c;
  c.cycles = 1;
  VezinStation once{c};
  once.vezin.AddSensorMisses(1);
  once.vezin.ScheduleStart(Seconds(1), 0);
  once.sim.RunUntil(Seconds(200));
  VezinStation never{c};
  never.vezin.AddSensorMisses(100);
  never.vezin.ScheduleStart(Seconds(1), 0);
  never.sim.RunUntil(Seconds(200));
  VezinStation plain{c};
  plain.vezin.ScheduleStart(Seconds(1), 0);
  plain.sim.RunUntil(Seconds(200));

  const CycleRecord &p = plain.book.at(0), &o = once.book.at(0), &n = never.book.at(0);
  EXPECT_GT(*o.park_angle_rad, c.vezin.park_angle_rad);
  EXPECT_LT(*o.park_angle_rad, *p.park_angle_rad);
  EXPECT_GT(*o.vezin_park_s, *p.vezin_park_s + 1.0);
  EXPECT_EQ(Rules(once.book), (std::vector<std::string>{"fault_injected", "sensor_missed_flag"}));
  EXPECT_GE(*n.vezin_park_s, 121.0 + 10.0);
  EXPECT_LT(*n.vezin_park_s, 121.0 + 10.0 + 0.5);
  const auto rules = Rules(never.book);
  EXPECT_EQ(std::count(rules.begin(), rules.end(), "vezin_backup_stop"), 1);
}

}  // namespace
}  // namespace sampleline::plant
