// Cost of publishing, per message: encoding, the log write, the in-process bus, and (only
// inside a network namespace, SAMPLELINE_BENCH_UDPM=1) udpm. With a run's message count M
// and wall time W, the share of publishing is M * cost / W (issue #6 asks <= 5 % in fast
// mode); BusPublisher::stats().publish_wall_s measures the same inside a real run.
//
//   build/tests/messaging/messaging_bench --benchmark_min_time=0.2
//   unshare -n sh -c 'ip link set lo up && ip link set lo multicast on &&
//     ip route add 224.0.0.0/4 dev lo && SAMPLELINE_BENCH_UDPM=1 exec build/.../messaging_bench'

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"
#include "messaging/publisher.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "tests/messaging/test_utilities/fake_run.h"
#include "tests/messaging/test_utilities/temp_path.h"

namespace sampleline::messaging {
namespace {

plant::StationStateEvent State(int i) {
  plant::StationStateEvent e;
  e.time = kernel::SimTime::FromMicros(1000LL * i);
  e.station = "vezin";
  e.position = 0.001 * (i % 6283);
  e.speed = 4.71;
  e.mode = plant::StationMode::kRunning;
  return e;
}

std::string TempLog(const char* name) { return testing::TempLogPath(name).string(); }

void EncodeStationState(benchmark::State& state) {
  std::vector<std::uint8_t> buffer;
  int i = 0;
  for (auto _ : state) {
    auto m = ToMessage(State(i++));
    EncodeInto(m, &buffer);
    benchmark::DoNotOptimize(buffer.data());
  }
  state.counters["bytes"] = static_cast<double>(buffer.size());
}
BENCHMARK(EncodeStationState);

void EncodeCycleSummary(benchmark::State& state) {
  struct Grab : plant::LineObserver {
    plant::CycleSummaryEvent cycle;
    void OnCycleSummary(const plant::CycleSummaryEvent& e) override { cycle = e; }
  } grab;
  for (const auto& s : testing::MakeFakeRun({})) s.deliver(&grab);
  std::vector<std::uint8_t> buffer;
  for (auto _ : state) {
    auto m = ToMessage(grab.cycle);
    EncodeInto(m, &buffer);
    benchmark::DoNotOptimize(buffer.data());
  }
  state.counters["bytes"] = static_cast<double>(buffer.size());
}
BENCHMARK(EncodeCycleSummary);

// The twin's usual configuration in fast mode: every message into the run's log.
void PublishStationStateLogOnly(benchmark::State& state) {
  const std::string path = TempLog("messaging_bench_log");
  {
    LogWriter log(path);
    BusPublisher publisher(nullptr, &log);
    int i = 0;
    for (auto _ : state) publisher.OnStationState(State(i++));
    state.SetItemsProcessed(state.iterations());
  }
  std::filesystem::remove(path);
}
BENCHMARK(PublishStationStateLogOnly);

void PublishStationStateMemqAndLog(benchmark::State& state) {
  const std::string path = TempLog("messaging_bench_memq");
  {
    LcmBus bus("memq://");
    LogWriter log(path);
    BusPublisher publisher(&bus, &log);
    int i = 0;
    for (auto _ : state) {
      publisher.OnStationState(State(i++));
      // memq queues until handled; no subscriber, so handling only empties the queue.
      if (i % 256 == 0) {
        while (bus.Handle(0) > 0) {
        }
      }
    }
    state.SetItemsProcessed(state.iterations());
  }
  std::filesystem::remove(path);
}
BENCHMARK(PublishStationStateMemqAndLog);

// A whole scripted run (73 line messages of every kind) into the log: per-message cost
// with the realistic mix of sizes.
void PublishScriptedRunLogOnly(benchmark::State& state) {
  const auto steps = testing::MakeFakeRun({});
  const std::string path = TempLog("messaging_bench_run");
  std::uint64_t messages = 0;
  {
    LogWriter log(path);
    for (auto _ : state) {
      BusPublisherOptions po;
      po.status_period_s = 0.0;
      BusPublisher publisher(nullptr, &log, po);
      for (const auto& s : steps) s.deliver(&publisher);
      messages += publisher.stats().messages;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(messages));
  std::filesystem::remove(path);
}
BENCHMARK(PublishScriptedRunLogOnly);

// The share of publishing in a fast-mode run (issue #6: <= 5 %): the original plant, two
// cycles, geometric pass model, once with an observer that does nothing (the line then
// still samples station states: that is the plant's cost) and once with the publisher
// writing the run's log. Compare the CPU medians:
//   messaging_bench --benchmark_filter=FastRun --benchmark_repetitions=7
//     --benchmark_report_aggregates_only=true
void FastRun(benchmark::State& state, bool publish) {
  plant::LineConfig config;
  config.cycles = 2;
  plant::GeometricPassModel model;
  const std::string path = TempLog("messaging_bench_fast_run");
  std::uint64_t messages = 0;
  for (auto _ : state) {
    if (publish) {
      LogWriter log(path);
      BusPublisher publisher(nullptr, &log);
      plant::RunLine(config, model, {&publisher});
      messages += publisher.stats().messages;
    } else {
      plant::LineObserver listens_to_nothing;
      plant::RunLine(config, model, {&listens_to_nothing});
    }
  }
  if (publish)
    state.counters["messages"] =
        static_cast<double>(messages) / static_cast<double>(state.iterations());
  std::filesystem::remove(path);
}
void FastRunNoopObserver(benchmark::State& state) { FastRun(state, false); }
void FastRunPublisherAndLog(benchmark::State& state) { FastRun(state, true); }
BENCHMARK(FastRunNoopObserver)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(FastRunPublisherAndLog)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void PublishStationStateUdpmAndLog(benchmark::State& state) {
  const std::string path = TempLog("messaging_bench_udpm");
  {
    LcmBus bus("udpm://239.255.76.67:7667?ttl=0");
    LogWriter log(path);
    BusPublisher publisher(&bus, &log);
    int i = 0;
    for (auto _ : state) publisher.OnStationState(State(i++));
    state.SetItemsProcessed(state.iterations());
  }
  std::filesystem::remove(path);
}

// udpm sends packets: registered only when asked, inside a private namespace.
const bool kUdpmRegistered = [] {
  const char* flag = std::getenv("SAMPLELINE_BENCH_UDPM");
  if (flag != nullptr && std::string(flag) == "1") {
    benchmark::RegisterBenchmark("PublishStationStateUdpmAndLog", PublishStationStateUdpmAndLog);
  }
  return true;
}();

}  // namespace
}  // namespace sampleline::messaging
