// RunOptions::stop: a flag another thread (or a signal handler, twin/interrupt.h) sets to
// end a run between events, and a paced sleep however far away the next event is.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "kernel/simulator.h"

namespace sampleline::kernel {
namespace {

TEST(RunStop, AFlagSetBeforeTheRunDispatchesNothing) {
  Simulator sim(1);
  const auto t = sim.RegisterEventType("e");
  int fired = 0;
  sim.Schedule(Seconds(1), t, [&] { ++fired; });
  std::atomic<bool> stop{true};
  RunOptions options;
  options.stop = &stop;
  const RunStats stats = sim.RunUntil(Seconds(10), options);
  // The flag is looked at before each event: none ran, and the event waits in the queue.
  EXPECT_EQ(fired, 0);
  EXPECT_EQ(stats.events_dispatched, 0u);
  EXPECT_EQ(sim.pending_events(), 1u);
}

TEST(RunStop, AHandlerThatSetsTheFlagIsTheLastEvent) {
  Simulator sim(1);
  const auto t = sim.RegisterEventType("e");
  std::atomic<bool> stop{false};
  int fired = 0;
  for (int i = 1; i <= 5; ++i) sim.Schedule(Seconds(i), t, [&] { stop = ++fired == 2; });
  RunOptions options;
  options.stop = &stop;
  sim.RunUntil(Seconds(10), options);
  // Events 1 and 2 ran; the flag set by the second stops the run before the third.
  EXPECT_EQ(fired, 2);
  EXPECT_EQ(sim.pending_events(), 3u);
  EXPECT_EQ(sim.now(), Seconds(2));
}

TEST(RunStop, APacedSleepEndsWhenTheFlagIsSet) {
  // Paced at 1 x real time, events at 0, 1 h and 2 h of simulated time: without a look at
  // the flag while it sleeps the run would sleep an hour (the test then fails by its ctest
  // time-out; no wall-clock bound is asserted). Another thread sets the flag while the run
  // sleeps towards the 1 h event.
  Simulator sim(1);
  const auto t = sim.RegisterEventType("e");
  int fired = 0;
  for (int h = 0; h <= 2; ++h) sim.Schedule(Seconds(3600 * h), t, [&] { ++fired; });
  std::atomic<bool> stop{false};
  RunOptions options;
  options.pacing = RunOptions::Pacing::kRealTime;
  options.realtime_factor = 1.0;
  options.stop = &stop;
  std::thread setter([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
  });
  const RunStats stats = sim.RunUntil(Seconds(3 * 3600), options);
  setter.join();
  // The sleep ends early; the event it waited for may still run (early), the next never:
  // at most 2 of the 3 events, and the 2 h event is still queued.
  EXPECT_LE(stats.events_dispatched, 2u);
  EXPECT_GE(sim.pending_events(), 1u);
  EXPECT_LE(fired, 2);
}

}  // namespace
}  // namespace sampleline::kernel
