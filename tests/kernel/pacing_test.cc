// Paced mode against the wall clock. Timings are noisy on these machines, so the tests
// assert ratios with generous bounds, never absolute times.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "kernel/simulator.h"

namespace sampleline::kernel {
namespace {

struct LagCounter : SimulatorObserver {
  int lags = 0;
  void OnLag(SimTime, double) override { ++lags; }
};

// 100 events 10 ms apart: 1 s of simulated time.
void ScheduleTicks(Simulator& sim, EventTypeId t, std::function<void()> work = {}) {
  for (int i = 1; i <= 100; ++i)
    sim.Schedule(
        Millis(10 * i), t, work ? work : [] {});
}

TEST(Pacing, RealTimeModeTracksTheWallClockTimesK) {
  // At K = 4, 1 s of simulated time should take 0.25 s of wall time. Sleeping can only
  // overshoot, so the ratio is >= 1 (minus clock granularity) and, on a loaded 2-core
  // machine, stays well under 1.5.
  Simulator sim(1);
  const auto t = sim.RegisterEventType("tick");
  ScheduleTicks(sim, t);
  RunOptions paced;
  paced.pacing = RunOptions::Pacing::kRealTime;
  paced.realtime_factor = 4.0;
  const auto start = std::chrono::steady_clock::now();
  const RunStats stats = sim.RunUntil(Seconds(1), paced);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double ratio = wall / 0.25;
  EXPECT_GT(ratio, 0.97);
  EXPECT_LT(ratio, 1.5);
  EXPECT_EQ(stats.events_dispatched, 100u);
}

TEST(Pacing, FastModeDoesNotWaitForTheClock) {
  // The same run as fast as possible: 100 trivial events take microseconds, far less
  // than a tenth of the 0.25 s that pacing at K = 4 would take.
  Simulator sim(1);
  const auto t = sim.RegisterEventType("tick");
  ScheduleTicks(sim, t);
  const RunStats stats = sim.RunUntil(Seconds(1));
  EXPECT_LT(stats.wall_seconds, 0.025);
}

TEST(Pacing, ReportsLagWhenItCannotKeepUp) {
  // Each event takes 5 ms of wall time but, at K = 10, only 1 ms is available between
  // events (10 ms simulated / 10): the run falls ~4 ms further behind at every event.
  Simulator sim(1);
  LagCounter counter;
  sim.AddObserver(&counter);
  const auto t = sim.RegisterEventType("slow");
  for (int i = 1; i <= 40; ++i) {
    sim.Schedule(Millis(10 * i), t,
                 [] { std::this_thread::sleep_for(std::chrono::milliseconds(5)); });
  }
  RunOptions paced;
  paced.pacing = RunOptions::Pacing::kRealTime;
  paced.realtime_factor = 10.0;
  paced.lag_threshold_s = 0.02;
  const RunStats stats = sim.RunUntil(Seconds(1), paced);
  // After 40 events the lag is at least 40 * 4 ms = 0.16 s minus the first events' slack.
  EXPECT_GT(stats.max_lag_s, 0.1);
  EXPECT_GT(stats.lag_reports, 0u);
  EXPECT_EQ(static_cast<std::uint64_t>(counter.lags), stats.lag_reports);
}

}  // namespace
}  // namespace sampleline::kernel
