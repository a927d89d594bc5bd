// The kernel's reference hybrid system: a rotor spun up by a constant torque against
// viscous drag, crossing a sensor angle every turn, then braked to a stop. All expected
// times come from the closed-form solution in test_systems.h (RotorSolution):
//   w(t) = w_inf + (w0 - w_inf) exp(-t/T),  theta(t) = theta0 + w_inf t + (w0 - w_inf) T (1 -
//   exp(-t/T)),
// with T = I/c and w_inf = tau/c.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kernel/simulator.h"
#include "tests/kernel/test_systems.h"

namespace sampleline::kernel {
namespace {

constexpr double kPi = std::numbers::pi;
// The vezin's figures (the study): 0.45 m/s at r = 0.0955 m is w_inf = 4.71 rad/s; with
// I = 0.5 kg m^2 and c = 0.5 N m s, T = 1 s and tau = c w_inf.
constexpr double kInertia = 0.5, kDrag = 0.5, kWInf = 0.45 / 0.0955;
constexpr double kTau = kDrag * kWInf;
constexpr double kSensor = 1.0;  // rad
constexpr double kBrake = 3.0;   // N m
constexpr int kTurnsBeforeBrake = 5;
// Required by issue #2: located root times within 1e-9 s of the analytic ones.
constexpr double kRootTolerance = 1e-9;

TEST(Rotor, SensorCrossingsAndStopMatchTheClosedForm) {
  Simulator sim(1);
  testing::Rotor rotor(kInertia, kDrag, kSensor);
  const SubsystemId id = sim.AddSubsystem(rotor);
  std::vector<double> crossings;
  double brake_t = -1.0, brake_theta = 0.0, brake_w = 0.0;
  double stop_t = -1.0, stop_theta = 0.0;
  sim.OnWitness(id, 0, [&](double t, std::span<double> x) {
    crossings.push_back(t);
    if (static_cast<int>(crossings.size()) == kTurnsBeforeBrake) {
      brake_t = t;
      brake_theta = x[0];
      brake_w = x[1];
      x[2] = -kBrake;  // discrete jump: drive off, brake on
    }
  });
  sim.OnWitness(id, 1, [&](double t, std::span<double> x) {
    stop_t = t;
    stop_theta = x[0];
    x[1] = 0.0;
    x[2] = 0.0;
    sim.Deactivate(id);  // held by the brake at the park angle
  });
  const EventTypeId start = sim.RegisterEventType("start");
  sim.Schedule(Seconds(0), start, [&] {
    const double x0[] = {0.0, 0.0, kTau};
    sim.Activate(id, x0);
  });
  sim.RunUntil(Seconds(60));

  const testing::RotorSolution spin{kInertia, kDrag, kTau, 0.0, 0.0};
  ASSERT_GE(crossings.size(), static_cast<std::size_t>(kTurnsBeforeBrake));
  for (int k = 0; k < kTurnsBeforeBrake; ++k) {
    const double expected = spin.TimeAtAngle(kSensor + 2.0 * kPi * k, 1.0 + k);
    EXPECT_NEAR(crossings[static_cast<std::size_t>(k)], expected, kRootTolerance) << "turn " << k;
  }
  // Braking phase from the state at the fifth crossing (itself checked above).
  EXPECT_NEAR(brake_theta, kSensor + 2.0 * kPi * (kTurnsBeforeBrake - 1), 1e-8);
  EXPECT_NEAR(brake_w, spin.Speed(brake_t), 1e-8);
  const testing::RotorSolution brake{kInertia, kDrag, -kBrake, brake_theta, brake_w};
  // w reaches 0 at T ln(1 + c w0 / tau_b).
  const double expected_stop = brake_t + brake.T() * std::log(1.0 + kDrag * brake_w / kBrake);
  ASSERT_GT(stop_t, 0.0);
  EXPECT_NEAR(stop_t, expected_stop, kRootTolerance);
  EXPECT_NEAR(stop_theta, brake.Angle(stop_t - brake_t), 1e-8);
  // Sensor crossings while braking follow the braking solution.
  for (std::size_t k = static_cast<std::size_t>(kTurnsBeforeBrake); k < crossings.size(); ++k) {
    const double target = kSensor + 2.0 * kPi * static_cast<double>(k);
    EXPECT_NEAR(crossings[k] - brake_t, brake.TimeAtAngle(target, 0.1), kRootTolerance);
  }
  EXPECT_FALSE(sim.IsActive(id));
  EXPECT_EQ(sim.State(id)[1], 0.0);
}

TEST(Rotor, TwoSubsystemsAtOnceKeepTheirOwnRootTimes) {
  // The rotor spins up while a linear cutter (0.45 m/s, stream from 0.2 m to 0.5 m)
  // crosses its stream: the events of both interleave in time order, each at its own
  // analytic time, although CVODE integrates them separately.
  Simulator sim(1);
  testing::Rotor rotor(kInertia, kDrag, kSensor);
  testing::Mover cutter("cutter", 0.45, 0.2, 0.5);
  const SubsystemId r = sim.AddSubsystem(rotor);
  const SubsystemId c = sim.AddSubsystem(cutter);
  std::vector<std::pair<std::string, double>> log;
  sim.OnWitness(r, 0, [&](double t, std::span<double>) { log.emplace_back("sensor", t); });
  sim.OnWitness(c, 0, [&](double t, std::span<double>) { log.emplace_back("enter", t); });
  sim.OnWitness(c, 1, [&](double t, std::span<double>) {
    log.emplace_back("leave", t);
    sim.Deactivate(c);
  });
  const EventTypeId start = sim.RegisterEventType("start");
  sim.Schedule(Seconds(0), start, [&] {
    const double xr[] = {0.0, 0.0, kTau};
    const double xc[] = {0.0};
    sim.Activate(r, xr);
    sim.Activate(c, xc);
  });
  sim.RunUntil(Seconds(3));

  const testing::RotorSolution spin{kInertia, kDrag, kTau, 0.0, 0.0};
  std::vector<std::pair<std::string, double>> expected = {{"enter", 0.2 / 0.45},
                                                          {"leave", 0.5 / 0.45}};
  for (int k = 0; spin.Angle(3.0) > kSensor + 2.0 * kPi * k; ++k) {
    expected.emplace_back("sensor", spin.TimeAtAngle(kSensor + 2.0 * kPi * k, 1.0 + k));
  }
  std::sort(expected.begin(), expected.end(),
            [](const auto& a, const auto& b) { return a.second < b.second; });
  ASSERT_EQ(log.size(), expected.size());
  for (std::size_t i = 0; i < log.size(); ++i) {
    EXPECT_EQ(log[i].first, expected[i].first) << i;
    EXPECT_NEAR(log[i].second, expected[i].second, kRootTolerance) << log[i].first;
  }
}

}  // namespace
}  // namespace sampleline::kernel

namespace sampleline::kernel {
namespace {

TEST(Rotor, SteadyRotorNeverSkipsATurn) {
  // At a steady 4.71 rad/s theta is linear in t, the easiest case for CVODE to take long
  // steps over whole turns. Over 100 s the sensor at 1 rad is crossed at
  // t_k = (1 + 2 pi k) / 4.71 for k = 0..74 (t_74 = 98.9 s, t_75 = 100.3 s): 75 crossings.
  Simulator sim(1);
  testing::Rotor rotor(0.5, 0.5, 1.0);
  const SubsystemId id = sim.AddSubsystem(rotor);
  std::vector<double> crossings;
  sim.OnWitness(id, 0, [&](double t, std::span<double>) { crossings.push_back(t); });
  const auto start = sim.RegisterEventType("start");
  sim.Schedule(Seconds(0), start, [&] {
    const double x0[] = {0.0, 4.71, 0.5 * 4.71};
    sim.Activate(id, x0);
  });
  sim.RunUntil(Seconds(100));
  ASSERT_EQ(crossings.size(), 75u);
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    EXPECT_NEAR(crossings[k], (1.0 + 2.0 * kPi * static_cast<double>(k)) / 4.71, 1e-9);
  }
}

}  // namespace
}  // namespace sampleline::kernel
