// Flat memory (issue 16): a run whose cycles go to disk as they retire writes the same
// results.json, increments.csv and report.html, byte for byte, as one that keeps every
// cycle in memory, and keeps no cycle record itself.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "scenarios/scenario.h"
#include "twin/increments_csv.h"
#include "twin/report.h"
#include "twin/results_json.h"
#include "twin/run_summary.h"
#include "twin/twin.h"
#include "twin/verdict.h"

namespace sampleline::twin {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// results.json without the wall times, which differ between any two runs.
nlohmann::json WithoutWallTimes(const fs::path& p) {
  nlohmann::json j = nlohmann::json::parse(Read(p));
  for (auto& rep : j["replicates"]) rep.erase("wall_s");
  return j;
}

struct Outputs {
  RunResults results;
  std::string summary;
};

Outputs Run(const scenarios::Scenario& sc, const fs::path& dir, bool spool) {
  fs::create_directories(dir);
  TwinOptions options;
  if (spool) options.spool_dir = dir;
  Outputs o{RunScenario(sc, options), {}};
  WriteResultsJson(o.results, dir / "results.json");
  WriteIncrementsCsv(o.results, dir / "increments.csv");
  WriteReport(o.results, dir / "report.html");
  std::ostringstream text;
  const RunVerdict verdict = JudgeRun(o.results);
  PrintRunSummary(o.results, verdict, text);
  PrintOverall(verdict, text);
  o.summary = text.str();
  return o;
}

// Returns the kept run's terminal text.
std::string ExpectSameOutputs(const scenarios::Scenario& sc, const std::string& name) {
  const fs::path root = fs::temp_directory_path() / ("cycle_stream_test_" + name);
  fs::remove_all(root);
  const Outputs kept = Run(sc, root / "kept", false);
  Outputs streamed = Run(sc, root / "streamed", true);
  for (const auto& rep : streamed.results.replicates) {
    EXPECT_TRUE(rep.line.cycles.empty()) << "a streamed run keeps no cycle record";
    EXPECT_TRUE(rep.line.timing_checks.empty());
    EXPECT_EQ(rep.digest.cycles(), sc.line.cycles);
  }
  for (const auto& rep : kept.results.replicates)
    EXPECT_EQ(rep.line.cycles.size(), static_cast<std::size_t>(sc.line.cycles));
  EXPECT_EQ(WithoutWallTimes(root / "kept" / "results.json"),
            WithoutWallTimes(root / "streamed" / "results.json"));
  EXPECT_EQ(Read(root / "kept" / "increments.csv"), Read(root / "streamed" / "increments.csv"));
  EXPECT_EQ(Read(root / "kept" / "report.html"), Read(root / "streamed" / "report.html"));
  EXPECT_EQ(kept.summary, streamed.summary);
  // The spool files go with the results.
  streamed.results.replicates.clear();
  for (const auto& e : fs::directory_iterator(root / "streamed"))
    EXPECT_NE(e.path().extension(), ".spool") << e.path();
  fs::remove_all(root);
  return kept.summary;
}

scenarios::Scenario Original(int cycles, int replicates) {
  scenarios::Scenario sc = scenarios::LoadScenario("scenarios/cds_original.yaml");
  sc.pass_model = "geometric";
  sc.line.cycles = cycles;
  sc.replicates = replicates;
  return sc;
}

TEST(CycleStream, StreamedCyclesWriteWhatKeptCyclesWrite) {
  // 3 cycles x 2 replicates: the terminal lists each cycle (<= 12 rows).
  ExpectSameOutputs(Original(3, 2), "short");
}

TEST(CycleStream, ALongerRunWithFaultsAndFailuresToo) {
  // 14 cycles (past the terminal's 12 rows: the summary), a feed fluctuation, a belt
  // stop and a primary stall in the second cycle's window: failed timing checks and
  // alarms, so the verdict's findings, the per-rule tallies and the alarms per cycle
  // come from the digest and must match the kept records'.
  scenarios::Scenario sc = Original(14, 1);
  sc.line.feed.rate_fluctuation = 0.15;
  sc.line.feed.rate_fluctuation_period_s = 1800.0;
  const double cut = sc.line.primary.first_cut_s + sc.line.primary.cut_interval_s;
  using Kind = plant::FaultConfig::Kind;
  sc.line.faults.push_back({Kind::kPrimaryStall, cut + 0.5, 2.0, "", 1});
  sc.line.faults.push_back({Kind::kBeltStop, cut + 30.0, 20.0, sc.line.belts.belt_1.name, 1});
  sc.line.faults.push_back({Kind::kSensorMiss, cut + 600.0, 0.0, "", 1});
  const std::string summary = ExpectSameOutputs(sc, "faults");
  // The faults did what they are for: the run fails, in more than 12 cycles.
  EXPECT_NE(summary.find("Overall: FAIL"), std::string::npos) << summary;
  EXPECT_NE(summary.find("14 cycles (1 replicate(s))"), std::string::npos) << summary;
}

}  // namespace
}  // namespace sampleline::twin
