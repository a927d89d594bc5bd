// A run that stops early (issue 27 item 7; twin/run_partial.h): what completed is kept,
// what did not is listed, whichever way the cycles are recorded (kept in memory for a sweep
// point, streamed to disk for `run`), and the files say partial. The stop here is
// requested by code (an observer), so the moment it lands is deterministic; the signals
// themselves are tested on the program (interrupted_run_test.cc).

#include "twin/run_partial.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "scenarios/scenario.h"
#include "tests/twin/cli_util.h"
#include "twin/increments_csv.h"
#include "twin/report.h"
#include "twin/results_json.h"
#include "twin/run_fingerprint.h"
#include "twin/twin.h"
#include "twin/verdict.h"

namespace sampleline::twin {
namespace {

namespace fs = std::filesystem;

using sampleline::testing::Slurp;
scenarios::Scenario Original(int cycles, int replicates) {
  scenarios::Scenario sc = scenarios::LoadScenario("scenarios/cds_original.yaml");
  sc.pass_model = "geometric";
  sc.line.cycles = cycles;
  sc.replicates = replicates;
  return sc;
}

// Requests the stop when replicate `replicate`'s cycle `cycle` (0-based) is summarised.
class StopAtCycle final : public plant::LineObserver {
 public:
  StopAtCycle(StopRequest& stop, int cycle) : stop_(stop), cycle_(cycle) {}
  void OnCycleSummary(const plant::CycleSummaryEvent& event) override {
    if (event.cycle == cycle_) stop_.Request(0);
  }

 private:
  StopRequest& stop_;
  int cycle_;
};

// Runs `sc` with a stop at the summary of the first replicate's cycle `stop_cycle` and
// writes the three files into `dir`.
RunResults RunStopped(const scenarios::Scenario& sc, int stop_cycle, const fs::path& dir,
                      bool spool) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  StopRequest stop;
  StopAtCycle observer(stop, stop_cycle);
  TwinOptions options;
  options.stop = &stop;
  options.observers.push_back(&observer);
  if (spool) options.spool_dir = dir;
  RunResults r = RunScenario(sc, options);
  WriteResultsJson(r, dir / "results.json");
  WriteIncrementsCsv(r, dir / "increments.csv");
  WriteReport(r, dir / "report.html");
  return r;
}

TEST(CycleRanges, RunsOfConsecutiveCyclesAndWhatTheyMiss) {
  CycleRanges r;
  for (const int c : {0, 1, 2, 5, 4, 9}) r.Add(c);
  r.Add(1);  // already in: no change
  // {0,1,2}, {4,5}, {9}: six cycles in three runs.
  EXPECT_EQ(r.count(), 6);
  EXPECT_EQ(r.Text(), "1-3, 5-6, 10");
  EXPECT_EQ(r.MissingOf(12).Text(), "4, 7-9, 11-12");
  EXPECT_EQ(r.MissingOf(12).count(), 12 - 6);
  EXPECT_TRUE(CycleRanges().MissingOf(0).empty());
}

TEST(RunPartial, AStopMidReplicateKeepsTheCompletedCyclesAndStartsNoOtherReplicate) {
  // 4 cycles x 3 replicates, the stop when replicate 1's third cycle (index 2) is
  // summarised: replicate 1 stops midway, replicates 2 and 3 never start.
  const scenarios::Scenario sc = Original(4, 3);
  const fs::path root = fs::temp_directory_path() / "run_partial_test_mid";
  const RunResults kept = RunStopped(sc, 2, root / "kept", false);
  const RunResults streamed = RunStopped(sc, 2, root / "streamed", true);
  for (const RunResults* r : {&kept, &streamed}) {
    EXPECT_EQ(r->interrupted, "interrupted");  // a request by code names no signal
    ASSERT_EQ(r->replicates.size(), 1u);
    const ReplicateRecord& rep = r->replicates[0];
    EXPECT_TRUE(rep.interrupted);
    // A cycle is summarised when it is complete (its vezin parked, its burden gone), and
    // the run stops before the next event: cycles 1-3 (indices 0-2) are kept; cycle 4's
    // primary cut comes a cut interval (600 s) later and it never completes.
    EXPECT_EQ(rep.completed_cycles.Text(), "1-3");
    EXPECT_EQ(rep.digest.cycles(), rep.completed_cycles.count());
    const std::vector<ReplicateShortfall> missed = Shortfalls(*r);
    ASSERT_EQ(missed.size(), 3u);  // replicate 1 midway, 2 and 3 not run
    EXPECT_TRUE(missed[0].started);
    EXPECT_EQ(missed[0].missed_cycles.count(), 4 - rep.completed_cycles.count());
    EXPECT_FALSE(missed[1].started);
    EXPECT_EQ(missed[2].missed_cycles.Text(), "1-4");
    // An interruption is no failure of the plant: no "error" finding for it.
    for (const Finding& f : JudgeRun(*r).failures) EXPECT_NE(f.kind, "error") << f.text;
  }
  for (const plant::CycleRecord& c : kept.replicates[0].line.cycles) EXPECT_FALSE(c.cut_short);
  EXPECT_EQ(kept.replicates[0].completed_cycles.ranges(),
            streamed.replicates[0].completed_cycles.ranges());
  // Both ways of recording the cycles write the same rows (cycle_stream_test.cc holds this
  // for complete runs; here for the cycles an interrupted one kept).
  EXPECT_EQ(Slurp(root / "kept/increments.csv"), Slurp(root / "streamed/increments.csv"));
  const nlohmann::json j = nlohmann::json::parse(Slurp(root / "streamed/results.json"));
  EXPECT_EQ(j["verdict"]["overall"], "partial");
  EXPECT_EQ(j["partial"]["replicates_planned"], 3);
  EXPECT_EQ(j["partial"]["replicates_completed"], 0);
  EXPECT_EQ(j["replicates"][0]["interrupted"], true);
  EXPECT_EQ(j["replicates"][0]["cycles"].size(),
            static_cast<std::size_t>(streamed.replicates[0].completed_cycles.count()));
  // Neither a resumed run nor a sweep takes it as a result (run_command.cc, sweep.cc).
  EXPECT_TRUE(ReadRecordedRun(root / "streamed/results.json").partial);
  EXPECT_EQ(ReadResultsJson(root / "streamed/results.json").interrupted, "interrupted");
  EXPECT_NE(Slurp(root / "streamed/report.html").find("\"overall\":\"partial\""),
            std::string::npos);
  fs::remove_all(root);
}

TEST(RunPartial, AStopBeforeTheRunWritesFilesThatListEveryReplicateAsNotRun) {
  const scenarios::Scenario sc = Original(2, 2);
  const fs::path dir = fs::temp_directory_path() / "run_partial_test_before";
  fs::remove_all(dir);
  fs::create_directories(dir);
  StopRequest stop;
  stop.Request(0);
  TwinOptions options;
  options.stop = &stop;
  const RunResults r = RunScenario(sc, options);
  EXPECT_TRUE(r.replicates.empty());
  WriteResultsJson(r, dir / "results.json");
  WriteIncrementsCsv(r, dir / "increments.csv");
  WriteReport(r, dir / "report.html");
  const nlohmann::json j = nlohmann::json::parse(Slurp(dir / "results.json"));
  EXPECT_EQ(j["partial"]["missed"].size(), 2u);  // both replicates of Original(2, 2)
  EXPECT_EQ(PartialSummary(r), "interrupted: 0 of 2 replicates completed; replicates 1-2 not run");
  EXPECT_EQ(ReadResultsJson(dir / "results.json").replicates_planned, 2);
  fs::remove_all(dir);
}

TEST(RunPartial, ACompleteRunSaysNothingOfAPartialRun) {
  // A stop requested after the last cycle (never, here) leaves a complete run: no
  // `partial`, the verdict as ever.
  const scenarios::Scenario sc = Original(2, 1);
  StopRequest stop;
  TwinOptions options;
  options.stop = &stop;
  const RunResults r = RunScenario(sc, options);
  EXPECT_TRUE(r.interrupted.empty());
  EXPECT_TRUE(Shortfalls(r).empty());
  EXPECT_TRUE(PartialJson(r, false).is_null());
  ASSERT_EQ(r.replicates.size(), 1u);
  EXPECT_EQ(r.replicates[0].completed_cycles.Text(), "1-2");
}

}  // namespace
}  // namespace sampleline::twin
