#include "kernel/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tests/kernel/test_systems.h"

namespace sampleline::kernel {
namespace {

struct Recorder : SimulatorObserver {
  std::vector<std::string> names;
  std::vector<SimTime> times;
  void OnEvent(const EventRecord& e) override {
    names.push_back(*e.name);
    times.push_back(e.time);
  }
};

TEST(Simulator, DispatchesInOrderAndObserversSeeEveryEvent) {
  Simulator sim(1);
  Recorder rec;
  sim.AddObserver(&rec);
  const auto cut = sim.RegisterEventType("cut", 1);
  const auto start = sim.RegisterEventType("vezin_start", 0);
  sim.Schedule(Seconds(120), cut, [] {});
  sim.Schedule(Seconds(120), start, [] {});  // same time, higher priority: first
  sim.Schedule(Seconds(10), cut, [&] {
    // Handlers may schedule relative to now: 10 s + 2 min.
    sim.ScheduleAfter(Minutes(2), start, [] {});
  });
  const RunStats stats = sim.RunUntil(Seconds(1000));
  EXPECT_EQ(rec.names, (std::vector<std::string>{"cut", "vezin_start", "cut", "vezin_start"}));
  EXPECT_EQ(rec.times,
            (std::vector<SimTime>{Seconds(10), Seconds(120), Seconds(120), Seconds(130)}));
  EXPECT_EQ(stats.events_dispatched, 4u);
  EXPECT_EQ(sim.now(), Seconds(1000));  // the run ends at `end` when no event is left
}

TEST(Simulator, CancelAndRescheduleFromHandlers) {
  Simulator sim(1);
  const auto t = sim.RegisterEventType("e");
  std::vector<int> fired;
  const EventId sensor = sim.Schedule(Seconds(5), t, [&] { fired.push_back(5); });
  const EventId next_cut = sim.Schedule(Seconds(600), t, [&] { fired.push_back(600); });
  sim.Schedule(Seconds(1), t, [&] {
    sim.Cancel(sensor);                      // a sensor that fails to fire
    sim.Reschedule(next_cut, Seconds(300));  // cut interval changed mid-run
  });
  sim.RunUntil(Seconds(1000));
  EXPECT_EQ(fired, std::vector<int>{600});
  EXPECT_THROW(sim.Schedule(Seconds(1), t, [] {}), std::invalid_argument);  // in the past
}

TEST(Simulator, EventsAtTheEndTimeAreDispatchedAndLaterOnesKept) {
  Simulator sim(1);
  const auto t = sim.RegisterEventType("e");
  int fired = 0;
  sim.Schedule(Seconds(10), t, [&] { ++fired; });
  sim.Schedule(Seconds(11), t, [&] { ++fired; });
  sim.RunUntil(Seconds(10));
  EXPECT_EQ(fired, 1);
  EXPECT_EQ(sim.pending_events(), 1u);
  sim.RunUntil(Seconds(20));  // a run can be continued
  EXPECT_EQ(fired, 2);
}

TEST(Simulator, BouncingBallReinitialisesAfterEachJump) {
  // Dropped from h0 = 1 m: first impact at t1 = sqrt(2 h0 / g) with speed v1 = g t1; each
  // bounce keeps a fraction e = 0.5 of the speed, so the flight after impact n lasts
  // 2 e^n v1 / g. A jump that is not followed by a correct CVODE restart would carry the
  // old velocity history and miss these times.
  Simulator sim(1);
  testing::Ball ball;
  const SubsystemId id = sim.AddSubsystem(ball);
  constexpr double kE = 0.5, kH0 = 1.0, kG = testing::Ball::kG;
  std::vector<double> impacts;
  sim.OnWitness(id, 0, [&](double t, std::span<double> x) {
    impacts.push_back(t);
    x[0] = 0.0;
    x[1] = -kE * x[1];
    if (impacts.size() == 8) sim.Deactivate(id);
  });
  const auto drop = sim.RegisterEventType("drop");
  sim.Schedule(Seconds(0), drop, [&] {
    const double x0[] = {kH0, 0.0};
    sim.Activate(id, x0);
  });
  sim.RunUntil(Seconds(10));
  ASSERT_EQ(impacts.size(), 8u);
  const double t1 = std::sqrt(2.0 * kH0 / kG), v1 = kG * t1;
  double expected = t1;
  for (std::size_t n = 0; n < impacts.size(); ++n) {
    EXPECT_NEAR(impacts[n], expected, 1e-9) << "impact " << n;
    expected += 2.0 * std::pow(kE, static_cast<double>(n + 1)) * v1 / kG;
  }
}

TEST(Simulator, HandlerFailureSaysWhereTheRunStopped) {
  Simulator sim(1);
  const auto t = sim.RegisterEventType("collector.overflow");
  sim.Schedule(Seconds(42), t, [] { throw std::runtime_error("bucket full"); });
  try {
    sim.RunUntil(Seconds(100));
    FAIL() << "expected SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.at(), Seconds(42));
    EXPECT_NE(std::string(e.what()).find("collector.overflow"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("42.000000 s"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("bucket full"), std::string::npos);
  }
}

// A small stochastic hybrid run: Poisson arrivals (rate 2/s) drawn from the component's
// stream, each giving the rotor a random torque kick. Returns the dispatch trace.
std::vector<std::int64_t> StochasticTrace(std::uint64_t seed) {
  Simulator sim(seed);
  testing::Rotor rotor(0.5, 0.5, 0.0);
  const SubsystemId id = sim.AddSubsystem(rotor);
  std::vector<std::int64_t> trace;
  sim.OnWitness(id, 0, [&](double t, std::span<double>) {
    trace.push_back(static_cast<std::int64_t>(std::llround(t * 1e9)));
  });
  RandomEngine rng = sim.random().Stream("arrivals");
  std::exponential_distribution<double> gap(2.0);
  std::uniform_real_distribution<double> kick(0.5, 3.0);
  const auto arrival = sim.RegisterEventType("arrival");
  std::function<void()> on_arrival = [&] {
    trace.push_back(sim.now().micros());
    std::vector<double> x(sim.State(id).begin(), sim.State(id).end());
    x[2] = kick(rng);
    sim.SetState(id, x);
    sim.ScheduleAfter(SimTime::FromSecondsRounded(gap(rng)), arrival, on_arrival);
  };
  sim.Schedule(Seconds(0), arrival, [&] {
    const double x0[] = {0.0, 0.0, 1.0};
    sim.Activate(id, x0);
    sim.ScheduleAfter(SimTime::FromSecondsRounded(gap(rng)), arrival, on_arrival);
  });
  sim.RunUntil(Seconds(30));
  return trace;
}

TEST(Simulator, EqualSeedsGiveBitIdenticalRunsAndOtherSeedsDiffer) {
  const auto a = StochasticTrace(11);
  const auto b = StochasticTrace(11);
  const auto c = StochasticTrace(12);
  // About 60 arrivals and ~100 sensor crossings in 30 s: long enough that an
  // accidental match between seeds is impossible in practice.
  ASSERT_GT(a.size(), 50u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace sampleline::kernel
