// Whole runs of the original configuration, fast mode, geometric pass model: with and
// without the bus publisher (memq:// bus plus an LCM log file), to show what publishing
// costs (issue #6: at most 5 % of a fast-mode run's wall time); and the fast mode's speed
// in plant seconds per CPU second over many cycles (issue 27, docs/performance.md).
//   build/tests/twin/twin_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "scenarios/override.h"
#include "scenarios/scenario.h"
#include "twin/twin.h"

namespace sampleline::twin {
namespace {

void BM_RunOriginal(benchmark::State& state) {
  const bool publish = state.range(0) != 0;
  const char* src = std::getenv("SAMPLELINE_SOURCE_DIR");
  const std::filesystem::path repo = src ? src : ".";
  scenarios::Scenario sc = scenarios::LoadScenario(repo / "scenarios/cds_original.yaml");
  TwinOptions options;
  options.replicates = 1;
  options.cycles = 3;
  const auto dir = std::filesystem::temp_directory_path() / "sampleline_twin_bench";
  std::filesystem::create_directories(dir);
  if (publish) {
    options.lcm_url = "memq://";
    options.log_dir = dir;
  }
  std::uint64_t messages = 0;
  for (auto _ : state) {
    const RunResults r = RunScenario(sc, options);
    messages += r.replicates.front().bus_messages;
  }
  state.counters["messages_per_run"] =
      static_cast<double>(messages) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RunOriginal)->Arg(0)->Arg(1)->ArgName("publish")->Unit(benchmark::kMillisecond);

// `run scenarios/cds_original.yaml --pass-model geometric --replicates 1 --cycles N --set
// feed.rate_fluctuation_pct=15` as docs/performance.md's month run, with its LCM log, without
// results files: plant_s_per_cpu_s is the plant time simulated (the run's end time) per second
// of this thread's CPU (Google Benchmark's rates are per CPU second), ~1e5 being the aim.
void BM_FastModeGeometric(benchmark::State& state) {
  const int cycles = static_cast<int>(state.range(0));
  const char* src = std::getenv("SAMPLELINE_SOURCE_DIR");
  const std::filesystem::path repo = src ? src : ".";
  const scenarios::Scenario sc =
      scenarios::LoadScenario(repo / "scenarios/cds_original.yaml",
                              scenarios::ParseOverrides({"feed.rate_fluctuation_pct=15"}));
  TwinOptions options;
  options.replicates = 1;
  options.cycles = cycles;
  options.pass_model = "geometric";
  const auto dir = std::filesystem::temp_directory_path() / "sampleline_fast_mode_bench";
  std::filesystem::create_directories(dir);
  options.log_dir = dir;
  double plant_s = 0.0;
  std::uint64_t events = 0;
  for (auto _ : state) {
    const RunResults r = RunScenario(sc, options);
    const plant::LineResults& line = r.replicates.front().line;
    plant_s += line.stats.end_time.seconds();
    events += line.stats.events_dispatched;
  }
  std::filesystem::remove_all(dir);
  state.counters["plant_s_per_cpu_s"] = benchmark::Counter(plant_s, benchmark::Counter::kIsRate);
  state.counters["cycles_per_cpu_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * cycles, benchmark::Counter::kIsRate);
  state.counters["events_per_cycle"] =
      static_cast<double>(events) / static_cast<double>(state.iterations()) / cycles;
}
BENCHMARK(BM_FastModeGeometric)->Arg(100)->ArgName("cycles")->Unit(benchmark::kSecond);

}  // namespace
}  // namespace sampleline::twin
