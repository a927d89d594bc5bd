// Kernel throughput: events through the queue and CVODE root events (issue #2).
//   build/tests/kernel/kernel_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <random>

#include "kernel/simulator.h"
#include "tests/kernel/test_systems.h"

namespace sampleline::kernel {
namespace {

// The classic "hold" model: a queue holding `pending` events; every dispatched event
// schedules one new event a random delay later. Counts scheduled-and-dispatched events.
void BM_EventHold(benchmark::State& state) {
  const auto pending = static_cast<int>(state.range(0));
  constexpr int kEvents = 1'000'000;
  for (auto _ : state) {
    Simulator sim(1);
    const auto type = sim.RegisterEventType("hold");
    RandomEngine rng = sim.random().Stream("bench");
    std::uniform_int_distribution<std::int64_t> delay(1, 1000);
    int remaining = kEvents;
    std::function<void()> hold;
    hold = [&] {
      if (--remaining > 0) sim.Schedule(sim.now() + Micros(delay(rng)), type, hold);
    };
    for (int i = 0; i < pending; ++i) sim.Schedule(Micros(delay(rng)), type, hold);
    remaining += pending;
    benchmark::DoNotOptimize(sim.RunUntil(SimTime::FromSeconds(1'000'000)));
  }
  state.SetItemsProcessed(state.iterations() * (kEvents + pending));
}
BENCHMARK(BM_EventHold)->Arg(16)->Arg(1024)->Arg(65536)->Unit(benchmark::kMillisecond);

// A rotor at the vezin's steady speed (4.71 rad/s, 0.75 turns/s) crossing its sensor
// every turn: one CVODE-located root event per turn.
void BM_RotorRootEvents(benchmark::State& state) {
  std::uint64_t roots = 0;
  for (auto _ : state) {
    Simulator sim(1);
    testing::Rotor rotor(0.5, 0.5, 1.0);
    const SubsystemId id = sim.AddSubsystem(rotor);
    sim.OnWitness(id, 0, [&](double, std::span<double>) { ++roots; });
    const auto start = sim.RegisterEventType("start");
    sim.Schedule(Seconds(0), start, [&] {
      const double x0[] = {0.0, 4.71, 0.5 * 4.71};
      sim.Activate(id, x0);
    });
    sim.RunUntil(Seconds(1000));
  }
  // 1000 s at 4.71 rad/s is 749.6 turns: 749 or 750 crossings per run, or the kernel
  // missed some (a correctness failure, not a speed figure).
  if (roots % static_cast<std::uint64_t>(state.iterations()) != 0 ||
      roots / static_cast<std::uint64_t>(state.iterations()) < 749) {
    state.SkipWithError("rotor sensor crossings were missed");
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(roots));
  state.counters["roots_per_run"] =
      static_cast<double>(roots) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RotorRootEvents)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sampleline::kernel
