// Interrupted runs keep what finished (issue 27 item 7): SIGINT or SIGTERM during `run`
// leaves a readable results.json and report marked partial, with what was missed, and the
// program exits 130 / 143 (by exit(), not by the signal); an interrupted sweep resumes.
// The signal is sent once the program's own files show how far it got (a poll bounded in
// count); nothing here asserts a wall-clock bound.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tests/twin/cli_util.h"

namespace {

namespace fs = std::filesystem;
// A sweep of the shipped plant exits 1 (issue 27 item 4: a sweep's status is its points'
// verdict): every point fails the 0.6 m/s speed rule (the vezin meets the stream's outer
// edge at 0.635 m/s, issue 30), apertures under 45 mm the 3 D rule too. These tests are
// about resuming and refusing, not about the verdict.
constexpr int kSweepFails = 1;
using sampleline::testing::Bin;
using sampleline::testing::Outcome;
using sampleline::testing::Repo;
using sampleline::testing::RunProgram;
using sampleline::testing::Slurp;
using sampleline::testing::TempDir;

// The program started in `dir` with `args`, its output in dir/child.out and child.err.
pid_t Start(const fs::path& dir, const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (chdir(dir.c_str()) != 0) _exit(127);
  if (!freopen("child.out", "w", stdout) || !freopen("child.err", "w", stderr)) _exit(127);
  std::vector<char*> argv{const_cast<char*>(Bin().c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(Bin().c_str(), argv.data());
  _exit(127);
}

// Polls `ready` every 10 ms, at most 6000 times (a minute on an idle machine).
bool PollUntil(const std::function<bool()>& ready) {
  for (int k = 0; k < 6000; ++k) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// How the child ended: its exit status, or -signal when a signal ended it.
int WaitFor(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1000;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// The run's staging folder holds replicate N's log once replicate N has started.
bool Started(const fs::path& out, int replicate) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    if (e.path().filename().string().rfind(".partial.", 0) == 0 &&
        fs::exists(e.path() / ("replicate_" + std::to_string(replicate) + ".lcmlog")))
      return true;
  }
  return false;
}

// (replicate, cycle) of every row of increments.csv (counted from 1, its first columns).
std::multiset<std::pair<int, int>> CsvCycles(const std::string& csv) {
  std::multiset<std::pair<int, int>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    int replicate = 0, cycle = 0;
    char comma = 0;
    std::istringstream(line) >> replicate >> comma >> cycle;
    rows.insert({replicate, cycle});
  }
  return rows;
}

// SIGINT or SIGTERM while the second of three replicates (3 cycles each, paced so that a
// replicate takes ~1.5 s) runs.
void InterruptRun(int signal_number, const std::string& name, int expected_status) {
  const fs::path dir = TempDir(name);
  const std::string scenario = (Repo() / "scenarios/cds_original.yaml").string();
  // cds_original's cycle is 600 s: at 1200 x real time, 0.5 s of wall time a cycle.
  const pid_t pid = Start(dir, {"run", scenario, "--pass-model", "geometric", "--replicates", "3",
                                "--cycles", "3", "--realtime", "1200", "--out", "R"});
  ASSERT_GT(pid, 0);
  const fs::path out = dir / "R/cds_original";
  ASSERT_TRUE(PollUntil([&] { return Started(out, 2); })) << Slurp(dir / "child.err");
  ASSERT_EQ(kill(pid, signal_number), 0);
  const int status = WaitFor(pid);
  const std::string err = Slurp(dir / "child.err");
  // 128 + the signal, returned by the program (a signal's default action reads -signal).
  EXPECT_EQ(status, expected_status) << err;
  const std::string reason = signal_number == SIGINT ? "SIGINT" : "SIGTERM";
  EXPECT_NE(err.find("interrupted by " + reason), std::string::npos) << err;

  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "results.json"));
  EXPECT_EQ(j["verdict"]["overall"], "partial");
  EXPECT_EQ(j["partial"]["reason"], "interrupted by " + reason);
  EXPECT_EQ(j["partial"]["replicates_planned"], 3);
  EXPECT_EQ(j["partial"]["replicates_completed"], 1);  // the first; the second ran
  // Missed: the second replicate (index 1) midway, the third (index 2) never started.
  ASSERT_EQ(j["partial"]["missed"].size(), 2u) << j["partial"].dump();
  EXPECT_EQ(j["partial"]["missed"][0]["replicate"], 1);
  EXPECT_EQ(j["partial"]["missed"][0]["started"], true);
  EXPECT_EQ(j["partial"]["missed"][1]["replicate"], 2);
  EXPECT_EQ(j["partial"]["missed"][1]["started"], false);
  EXPECT_EQ(j["partial"]["missed"][1]["missed_cycles"], nlohmann::json::parse("[[0, 2]]"));
  ASSERT_EQ(j["replicates"].size(), 2u);
  EXPECT_EQ(j["replicates"][0]["cycles"].size(), 3u);
  EXPECT_FALSE(j["replicates"][0].contains("error"));
  EXPECT_EQ(j["replicates"][1]["interrupted"], true);
  EXPECT_NE(j["replicates"][1]["error"].get<std::string>().find("interrupted by " + reason),
            std::string::npos);
  const int kept_cycles = static_cast<int>(j["replicates"][1]["cycles"].size());
  EXPECT_EQ(j["partial"]["missed"][0]["cycles_completed"], kept_cycles);

  // increments.csv: exactly the increments of the cycles results.json kept.
  std::multiset<std::pair<int, int>> expected;
  for (const auto& rep : j["replicates"]) {
    for (const auto& c : rep["cycles"]) {
      for (std::size_t k = 0; k < c["vezin_increments"].size(); ++k)
        expected.insert({rep["replicate"].get<int>() + 1, c["cycle"].get<int>() + 1});
    }
  }
  EXPECT_EQ(CsvCycles(Slurp(out / "increments.csv")), expected);
  EXPECT_EQ(expected.count({1, 3}), expected.count({1, 1}));  // replicate 1 whole

  const std::string report = Slurp(out / "report.html");
  EXPECT_NE(report.find("\"overall\":\"partial\""), std::string::npos);
  EXPECT_NE(report.find("\"reason\":\"interrupted by " + reason + "\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "replicate_1.lcmlog"));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string().rfind(".partial.", 0), 0u) << e.path();

  // A partial run is no result to keep: --resume runs it again, whole (not paced: pacing
  // is not in the fingerprint), and exits with its verdict.
  const Outcome again = RunProgram("run '" + scenario +
                                       "' --pass-model geometric --replicates 3 --cycles 3 "
                                       "--out R --resume",
                                   dir);
  EXPECT_TRUE(again.status == 0 || again.status == 1) << again.err;
  EXPECT_EQ(again.out.find("resumed:"), std::string::npos) << again.out;
  const nlohmann::json whole = nlohmann::json::parse(Slurp(out / "results.json"));
  EXPECT_FALSE(whole.contains("partial"));
  EXPECT_EQ(whole["replicates"].size(), 3u);
  fs::remove_all(dir);
}

TEST(InterruptedRun, SigintKeepsTheFinishedReplicateAndMarksTheRunPartial) {
  InterruptRun(SIGINT, "sigint", 130);
}

TEST(InterruptedRun, SigtermDoesTheSameAndExits143) { InterruptRun(SIGTERM, "sigterm", 143); }

// The same run again, cut short, into a folder that holds its complete results: those stay
// (the partial files would only replace them with less of themselves), and it still exits
// 128 + the signal.
TEST(InterruptedRun, AnInterruptedRerunKeepsTheEarlierCompleteResults) {
  const fs::path dir = TempDir("rerun_kept");
  const std::string scenario = (Repo() / "scenarios/cds_original.yaml").string();
  const std::vector<std::string> args = {"run",          scenario, "--pass-model", "geometric",
                                         "--replicates", "3",      "--cycles",     "3",
                                         "--realtime",   "1200",   "--out",        "R"};
  const pid_t first = Start(dir, args);
  ASSERT_GT(first, 0);
  // 0 or 1: a finished run (the shipped plant fails the vezin's speed rule, issue 30).
  ASSERT_LE(WaitFor(first), 1) << Slurp(dir / "child.err");
  const fs::path out = dir / "R/cds_original";
  const std::string complete = Slurp(out / "results.json");
  ASSERT_EQ(
      nlohmann::json::parse(complete)["verdict"]["overall"].get<std::string>().rfind("partial", 0),
      std::string::npos);
  const pid_t again = Start(dir, args);
  ASSERT_GT(again, 0);
  ASSERT_TRUE(PollUntil([&] { return Started(out, 2); })) << Slurp(dir / "child.err");
  ASSERT_EQ(kill(again, SIGINT), 0);
  EXPECT_EQ(WaitFor(again), 130);  // 128 + SIGINT
  const std::string err = Slurp(dir / "child.err");
  EXPECT_NE(err.find("keeps its earlier complete results"), std::string::npos) << err;
  EXPECT_TRUE(Slurp(out / "results.json") == complete) << "the complete results were replaced";
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string().rfind(".partial.", 0), 0u) << e.path();
}

// A sweep whose points run ~1 s each (geometric, 2 replicates x 3 cycles), interrupted
// once its first point is written: it exits 130, keeps that point, marks the point that
// was running partial; run again, it resumes the finished points, runs the others, and
// ends with the tables of a sweep never interrupted.
TEST(InterruptedSweep, RerunResumesTheFinishedPointsAndRunsTheRest) {
  const fs::path dir = TempDir("sweep_sigint");
  fs::copy_file(Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  const std::vector<std::string> values{"30", "40", "50", "60"};
  std::ofstream(dir / "sweep.yaml") << "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\n"
                                       "values: [30, 40, 50, 60]\nreplicates: 2\nseed: 5\n"
                                       "cycles: 3\npass_model: geometric\n";
  const pid_t pid = Start(dir, {"sweep", "sweep.yaml", "--out", "S"});
  ASSERT_GT(pid, 0);
  const fs::path sweep = dir / "S/s";
  auto point = [&](const std::string& v) { return sweep / ("vezin.aperture_mm=" + v); };
  ASSERT_TRUE(PollUntil([&] { return fs::exists(point("30") / "results.json"); }));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  const int status = WaitFor(pid);
  const std::string err = Slurp(dir / "child.err");
  EXPECT_EQ(status, 130) << err;
  EXPECT_NE(err.find("run the same command again to resume"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(sweep / "sweep.csv")) << "an interrupted sweep wrote its tables";
  // The points in order: finished, then the one that was running (partial), then none.
  int finished = 0, partial = 0, absent = 0;
  for (const std::string& v : values) {
    const fs::path file = point(v) / "results.json";
    if (!fs::exists(file)) {
      ++absent;
      continue;
    }
    EXPECT_EQ(absent, 0) << v << " ran after a point that did not";
    const nlohmann::json j = nlohmann::json::parse(Slurp(file));
    if (j.contains("partial")) {
      ++partial;
      EXPECT_EQ(j["verdict"]["overall"], "partial");
      EXPECT_TRUE(fs::exists(point(v) / "report.html"));
    } else {
      EXPECT_EQ(partial, 0) << v << " finished after the partial point";
      ++finished;
    }
  }
  EXPECT_GE(finished, 1);
  // One point was running when the signal came (the next starts at once after a point is
  // written, so the signal lands inside one) unless every point had finished.
  EXPECT_EQ(partial, finished < 4 ? 1 : 0);

  const Outcome again = RunProgram("sweep sweep.yaml --out S", dir);
  ASSERT_EQ(again.status, kSweepFails) << again.err;
  const std::string counts =
      "(" + std::to_string(4 - finished) + " run, " + std::to_string(finished) + " resumed)";
  EXPECT_NE(again.out.find(counts), std::string::npos) << again.out;
  const Outcome fresh = RunProgram("sweep sweep.yaml --out F", dir);
  ASSERT_EQ(fresh.status, kSweepFails) << fresh.err;
  // Runs are deterministic: the resumed sweep's tables are a fresh sweep's.
  EXPECT_EQ(Slurp(sweep / "sweep.csv"), Slurp(dir / "F/s/sweep.csv"));
  fs::remove_all(dir);
}

// A point stopped between its replicates has no replicate with an error, only its
// `partial` (run_partial.h): it is no result either, and the sweep runs it again.
TEST(InterruptedSweep, APointStoppedBetweenItsReplicatesRunsAgain) {
  const fs::path dir = TempDir("sweep_between");
  fs::copy_file(Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  std::ofstream(dir / "sweep.yaml") << "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\n"
                                       "values: [30, 60]\nreplicates: 2\nseed: 5\n"
                                       "cycles: 1\npass_model: geometric\n";
  ASSERT_EQ(RunProgram("sweep sweep.yaml --out S", dir).status, kSweepFails);
  // The point as a stop after its first replicate leaves it (results_json.cc, run_partial.cc).
  const fs::path file = dir / "S/s/vezin.aperture_mm=60/results.json";
  nlohmann::json j = nlohmann::json::parse(Slurp(file));
  j["replicates"].erase(1);
  j["verdict"]["overall"] = "partial";
  j["partial"] = nlohmann::json::parse(
      R"({"reason": "interrupted by SIGINT", "replicates_planned": 2, "replicates_completed": 1,
          "cycles_planned": 1, "missed": [{"replicate": 1, "started": false,
          "cycles_completed": 0, "missed_cycles": [[0, 0]]}]})");
  std::ofstream(file) << j.dump();
  const Outcome again = RunProgram("sweep sweep.yaml --out S", dir);
  ASSERT_EQ(again.status, kSweepFails) << again.err;
  // Two points: the partial one runs, the other resumes.
  EXPECT_NE(again.out.find("(1 run, 1 resumed)"), std::string::npos) << again.out;
  const nlohmann::json rerun = nlohmann::json::parse(Slurp(file));
  EXPECT_FALSE(rerun.contains("partial"));
  EXPECT_EQ(rerun["replicates"].size(), 2u);
  fs::remove_all(dir);
}

// A window (10 cycles a setting, 21 settings) interrupted once its first setting (the
// bracket's centre) is written: it exits 128 + the signal, its window.json is marked partial
// and names what it did not find, every setting it kept finished is a complete results.json
// and one it stopped midway is marked partial. (The rerun that resumes is
// window_resume_test.cc's, in process and cheaper.)
TEST(InterruptedWindow, SigintAndSigtermKeepTheFinishedSettingsAndMarkTheWindowPartial) {
  for (const auto& [signal_number, status_expected] : {std::pair{SIGINT, 130}, {SIGTERM, 143}}) {
    const fs::path dir = TempDir("window_signal_" + std::to_string(signal_number));
    const pid_t pid =
        Start(dir, {"window", (Repo() / "scenarios/cds_original.yaml").string(), "--key",
                    "vezin.delay_s", "--range", "0:200", "--cycles", "10", "--out", "W"});
    ASSERT_GT(pid, 0);
    const fs::path window = dir / "W/cds_original_window_vezin.delay_s";
    // The centre of the closed forms' bracket, 15.8846 to 125.36 s (docs/window.md).
    const fs::path centre = window / "vezin.delay_s=70.6222222222222/results.json";
    ASSERT_TRUE(PollUntil([&] { return fs::exists(centre); })) << Slurp(dir / "child.err");
    ASSERT_EQ(kill(pid, signal_number), 0);
    EXPECT_EQ(WaitFor(pid), status_expected);
    const std::string err = Slurp(dir / "child.err");
    EXPECT_NE(err.find("run the same command again to resume"), std::string::npos) << err;
    const nlohmann::json w = nlohmann::json::parse(Slurp(window / "window.json"));
    ASSERT_TRUE(w["partial"].is_object()) << w.dump(1);
    EXPECT_FALSE(w["found"].get<bool>());
    EXPECT_GE(w["partial"]["settings_finished"].get<int>(), 1);
    EXPECT_FALSE(w["partial"]["missed"].empty());
    EXPECT_EQ(w["lines"][0].get<std::string>().rfind("PARTIAL: interrupted by SIG", 0), 0u);
    int complete = 0;
    for (const auto& e : fs::directory_iterator(window)) {
      if (!fs::exists(e.path() / "results.json")) continue;
      const nlohmann::json r = nlohmann::json::parse(Slurp(e.path() / "results.json"));
      if (r.contains("partial") && !r["partial"].is_null()) {
        EXPECT_EQ(r["verdict"]["overall"], "partial") << e.path();
      } else {
        ++complete;
      }
    }
    EXPECT_EQ(complete, w["partial"]["settings_finished"].get<int>());
    fs::remove_all(dir);
  }
}

}  // namespace
