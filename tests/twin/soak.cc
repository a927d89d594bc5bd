// The soak of issue 16: weeks or a month of plant time through the whole twin (line,
// publisher, LCM log, results.json, increments.csv, report), geometric pass model, with
// a fault set and a fluctuating, drifting feed. It checks
//   - the mass balance of the whole line after every cycle (relative residual <= 1e-9:
//     every transfer debits and credits the same number, plant_models/stations/line.h);
//   - that nothing is lost: every cycle is summarised, every vezin increment recorded
//     reaches increments.csv, and per cycle lot = sample + reject + still in the line;
//   - memory: the resident set at checkpoints; --max-growth-kb sets how much it may grow
//     per cycle past the first day, --flat asks the issue's "one week and the end differ
//     by less than 10 %".
// Exit 0 when every check passes, 1 otherwise, 2 on bad arguments.
//
//   build/tests/twin/sampleline_soak --cycles 4320            (a month: 30 d x 144 cycles)
//   build/tests/twin/sampleline_soak --cycles 144 --max-growth-kb 64   (one day, in CI)

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "plant_models/extraction.h"
#include "scenarios/scenario.h"
#include "tests/address_sanitizer.h"
#include "twin/increments_csv.h"
#include "twin/report.h"
#include "twin/results_json.h"
#include "twin/twin.h"

namespace sampleline::twin {
namespace {

namespace fs = std::filesystem;

std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Resident set of this process (MB), from /proc/self/statm.
double ResidentMb() {
  std::ifstream f("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  f >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

// Checks the line's balance on the first event after each cycle summary.
class BalanceProbe final : public plant::LineProbe {
 public:
  void OnEvent(const kernel::EventRecord& /*event*/, const plant::SamplingLine& line) override {
    if (!due) return;
    due = false;
    ++checks;
    worst = std::max(worst, line.Balance().MaxRelativeResidual());
  }
  bool due = false;
  int checks = 0;
  double worst = 0.0;
};

// Per cycle, as each is summarised: lot = sample + reject (the parts are each summed from
// the cycle's own transfers, so the closure is exact up to round-off).
class CycleClosure final : public plant::LineObserver {
 public:
  void OnCycleSummary(const plant::CycleSummaryEvent& s) override {
    const double lot = plant::Sum(s.lot_kg);
    const double parts = plant::Sum(s.sample_kg) + plant::Sum(s.reject_kg);
    if (lot > 0.0) worst = std::max(worst, std::abs(lot - parts) / lot);
  }
  double worst = 0.0;
};

// A fault of every kind once a day, at times inside a cycle's window, so that a month
// stops belts and feeders and stalls the primary 30 times each.
std::vector<plant::FaultConfig> DailyFaults(const plant::LineConfig& c) {
  std::vector<plant::FaultConfig> faults;
  const double day_s = 86400.0;
  const double end_s = c.primary.first_cut_s + c.cycles * c.primary.cut_interval_s;
  for (double day = 0.0; day * day_s + 3600.0 < end_s; day += 1.0) {
    const double t = day * day_s;
    using Kind = plant::FaultConfig::Kind;
    faults.push_back({Kind::kPrimaryStall, t + 3600.0 + c.primary.first_cut_s + 0.5, 2.0, "", 1});
    faults.push_back({Kind::kBeltStop, t + 7230.0, 20.0, c.belts.belt_1.name, 1});
    faults.push_back({Kind::kFeederTrip, t + 10900.0, 60.0, c.feed.feeders.front().name, 1});
    faults.push_back({Kind::kSensorMiss, t + 14650.0, 0.0, "", 1});
  }
  faults.erase(std::remove_if(faults.begin(), faults.end(),
                              [end_s](const plant::FaultConfig& f) { return f.time_s >= end_s; }),
               faults.end());
  return faults;
}

int Main(int argc, char** argv) {
  int cycles = 4320;
  double max_growth_kb = -1.0;  // < 0: not checked
  bool flat = false;
  std::string scenario_file = "scenarios/cds_original.yaml";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--cycles") {
      cycles = std::stoi(value());
    } else if (a == "--max-growth-kb") {
      max_growth_kb = std::stod(value());
    } else if (a == "--flat") {
      flat = true;
    } else if (a == "--scenario") {
      scenario_file = value();
    } else {
      throw std::invalid_argument("unknown argument " + a +
                                  " (--cycles N, --max-growth-kb KB, --flat, --scenario FILE)");
    }
  }
  if (cycles < 2) throw std::invalid_argument("--cycles: at least 2");
  const char* src = std::getenv("SAMPLELINE_SOURCE_DIR");
  const fs::path repo = src ? src : ".";
  scenarios::Scenario sc = scenarios::LoadScenario(repo / scenario_file);
  sc.pass_model = "geometric";
  sc.replicates = 1;
  sc.line.cycles = cycles;
  // A fluctuating, drifting feed (amplitudes well inside the schema's ranges).
  sc.line.feed.rate_fluctuation = 0.15;  // 15 %
  sc.line.feed.rate_fluctuation_period_s = 1800.0;
  sc.line.feed.composition_drift = 0.05;  // 5 percentage points of fines
  sc.line.feed.composition_drift_period_s = 86400.0;
  sc.line.faults = DailyFaults(sc.line);

  const fs::path dir = fs::temp_directory_path() / ("sampleline_soak_" + std::to_string(getpid()));
  fs::create_directories(dir);
  BalanceProbe probe;
  CycleClosure closure;
  TwinOptions options;
  options.log_dir = dir;
  options.spool_dir = dir;  // as `run` does: the cycles go to disk as they retire
  options.probe = &probe;
  options.observers.push_back(&closure);
  const int day =
      std::max(1, static_cast<int>(std::lround(86400.0 / sc.line.primary.cut_interval_s)));
  const int week = 7 * day;
  // Growth is measured from the first day (or the first quarter of a shorter run).
  const int settled = std::min(day, std::max(1, cycles / 4));
  double rss_day = 0.0, rss_week = 0.0;
  int summarised = 0;
  options.on_cycle = [&](int, int cycle, int of) {
    probe.due = true;
    ++summarised;
    if (cycle + 1 == settled) rss_day = ResidentMb();
    if (cycle + 1 == week) rss_week = ResidentMb();
    if ((cycle + 1) % std::max(1, of / 10) == 0) {
      std::fprintf(stderr, "  cycle %d/%d: resident %.1f MB\n", cycle + 1, of, ResidentMb());
    }
  };
  const auto start = std::chrono::steady_clock::now();
  RunResults r = RunScenario(sc, options);
  const double run_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteResultsJson(r, dir / "results.json");
  WriteIncrementsCsv(r, dir / "increments.csv");
  WriteReport(r, dir / "report.html");
  const double rss_end = ResidentMb();

  bool ok = true;
  auto check = [&ok](bool good, const std::string& what) {
    std::printf("%s %s\n", good ? "  ok  " : "  FAIL", what.c_str());
    ok = ok && good;
  };
  const ReplicateRecord& rep = r.replicates.at(0);
  check(rep.error.empty(), "the run completed" + (rep.error.empty() ? "" : ": " + rep.error));
  const int complete = rep.digest.finished();
  const std::size_t increments = rep.digest.increments();
  const double worst_cycle = closure.worst;
  check(complete == cycles,
        std::to_string(complete) + " of " + std::to_string(cycles) + " cycles summarised complete");
  check(summarised == cycles, std::to_string(summarised) + " cycle summaries seen");
  check(probe.checks >= cycles - 1 && probe.worst <= 1e-9,
        "line mass balance after " + std::to_string(probe.checks) +
            " cycles: worst relative residual " + Sci(probe.worst) + " (<= 1e-9)");
  check(rep.line.balance.MaxRelativeResidual() <= 1e-9,
        "line mass balance at the end: " + Sci(rep.line.balance.MaxRelativeResidual()));
  // Once complete, a cycle's whole lot has reached the sample or the rejects.
  check(worst_cycle <= 1e-9,
        "per cycle, lot = sample + reject (worst relative gap " + Sci(worst_cycle) + ", <= 1e-9)");
  int faults = 0, alarms = 0;
  for (const auto& a : rep.line.alarms) (a.severity == plant::Severity::kInfo ? faults : alarms)++;
  std::printf("  %zu faults scheduled; %d info events and %d alarms or warnings recorded\n",
              sc.line.faults.size(), faults, alarms);
  {
    std::ifstream csv(dir / "increments.csv");
    std::size_t rows = 0;
    for (std::string line; std::getline(csv, line);) ++rows;
    check(rows == increments + 1, std::to_string(rows - 1) + " increments in increments.csv, " +
                                      std::to_string(increments) + " recorded");
  }
  for (auto& rp : r.replicates) rp.spool.reset();  // copied into the outputs: removed
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::directory_iterator(dir)) bytes += fs::file_size(e.path());
  std::printf("  %d cycles (%.1f days of plant time) in %.1f s wall; outputs %.1f MB\n", cycles,
              cycles * sc.line.primary.cut_interval_s / 86400.0, run_s,
              static_cast<double>(bytes) / 1e6);
  std::printf("  resident: %.1f MB after %d cycles, %.1f MB after a week, %.1f MB at the end\n",
              rss_day, settled, rss_week, rss_end);
  if (sampleline::build_info::kAddressSanitizer && (max_growth_kb >= 0.0 || flat)) {
    std::printf("  memory bounds not checked: an ASan build's RSS is mostly its quarantine\n");
    max_growth_kb = -1.0;
    flat = false;
  }
  if (max_growth_kb >= 0.0) {
    const double per_cycle_kb = (rss_end - rss_day) * 1e3 / (cycles - settled);
    check(per_cycle_kb <= max_growth_kb, "memory growth past cycle " + std::to_string(settled) +
                                             " " + Sci(per_cycle_kb) +
                                             " kB per cycle (<= " + Sci(max_growth_kb) + ")");
  }
  if (flat && rss_week > 0.0) {
    check(rss_end <= 1.1 * rss_week, "resident at the end within 10 % of a week's");
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  std::printf("%s\n", ok ? "soak: pass" : "soak: FAIL");
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace sampleline::twin

int main(int argc, char** argv) {
  try {
    return sampleline::twin::Main(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sampleline_soak: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sampleline_soak: internal error: %s\n", e.what());
    return 3;
  }
}
