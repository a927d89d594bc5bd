// An output folder's integrity (issue 33 findings 1 and 2, issue 27 item 8): a folder holds
// the results of one configuration, written by one process at a time. A resumed sweep
// takes a point only when the point's fingerprint (the fully resolved configuration) is
// the request's; a run or sweep whose configuration differs from what the folder holds
// refuses (exit 2) unless --force; a second writer refuses while the first holds the
// folder; distinct sweep values never share a folder.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/twin/cli_util.h"

namespace {

namespace fs = std::filesystem;
using sampleline::testing::Bin;
using sampleline::testing::Outcome;
using sampleline::testing::Repo;
using sampleline::testing::RunProgram;
using sampleline::testing::Slurp;
using sampleline::testing::TempDir;

// A verdict (0 pass, 1 a failed check) is a finished run; 2 and 3 are not.
bool Finished(const Outcome& o) { return o.status == 0 || o.status == 1; }
// A sweep of the shipped plant exits 1 (issue 27 item 4: a sweep's status is its points'
// verdict): every point fails the 0.6 m/s speed rule (the vezin meets the stream's outer
// edge at 0.635 m/s, issue 30), apertures under 45 mm the 3 D rule too. These tests are
// about resuming and refusing, not about the verdict.
constexpr int kSweepFails = 1;

// The six-point sweep of cli_test.cc's resume test: two replicates of two cycles a point,
// a few tenths of a second each on the geometric model.
fs::path SixPointSweep(const std::string& name, int seed = 7) {
  const fs::path dir = TempDir(name);
  fs::copy_file(Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  std::ofstream(dir / "sweep.yaml") << "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\n"
                                       "values: [30, 36, 42, 48, 54, 60]\nreplicates: 2\nseed: "
                                    << seed << "\ncycles: 2\npass_model: geometric\n";
  return dir;
}

// Issue 33 finding 1, exactly as reported: the rerun with --set printed "0 run, 6 resumed",
// exited 0 and kept the old sweep.csv.
TEST(OutputFolder, SweepRerunWithASetRefusesInsteadOfResumingStaleResults) {
  const fs::path dir = SixPointSweep("stale_set");
  const Outcome first = RunProgram("sweep sweep.yaml --out out", dir);
  ASSERT_EQ(first.status, kSweepFails) << first.err;
  EXPECT_NE(first.out.find("(6 run, 0 resumed)"), std::string::npos) << first.out;
  const std::string csv = Slurp(dir / "out/s/sweep.csv");

  const Outcome stale =
      RunProgram("sweep sweep.yaml --out out --set feed.feed_rate_t_per_h=120", dir);
  EXPECT_EQ(stale.status, 2) << stale.out << stale.err;
  EXPECT_EQ(stale.out.find("6 resumed"), std::string::npos) << stale.out;
  // The message names the key that differs, both values (73 t/h: cds_original.yaml's
  // feed rate) and the ways on.
  EXPECT_NE(stale.err.find("feed.feed_rate_t_per_h: 73 -> 120"), std::string::npos) << stale.err;
  EXPECT_NE(stale.err.find("--force"), std::string::npos) << stale.err;
  EXPECT_EQ(Slurp(dir / "out/s/sweep.csv"), csv) << "a refused sweep changed the folder";

  // --force runs every point again; its tables are those of a fresh sweep with the --set.
  const Outcome forced =
      RunProgram("sweep sweep.yaml --out out --set feed.feed_rate_t_per_h=120 --force", dir);
  ASSERT_EQ(forced.status, kSweepFails) << forced.err;
  EXPECT_NE(forced.out.find("(6 run, 0 resumed)"), std::string::npos) << forced.out;
  const Outcome fresh =
      RunProgram("sweep sweep.yaml --out fresh --set feed.feed_rate_t_per_h=120", dir);
  ASSERT_EQ(fresh.status, kSweepFails) << fresh.err;
  EXPECT_EQ(Slurp(dir / "out/s/sweep.csv"), Slurp(dir / "fresh/s/sweep.csv"));
  EXPECT_NE(Slurp(dir / "out/s/sweep.csv"), csv);
  // The identical request resumes every point.
  const Outcome again =
      RunProgram("sweep sweep.yaml --out out --set feed.feed_rate_t_per_h=120", dir);
  ASSERT_EQ(again.status, kSweepFails) << again.err;
  EXPECT_NE(again.out.find("(0 run, 6 resumed)"), std::string::npos) << again.out;
}

// The two other stale resumes of finding 1: another pass model, another seed. Both refuse
// before any point runs (the dem points would take minutes).
// A point whose replicate stopped midway (a run-time cap that bit, an error) holds no
// result to keep: the sweep runs it again rather than resume it.
TEST(OutputFolder, APointWithAReplicateStoppedMidwayRunsAgain) {
  const fs::path dir = SixPointSweep("stopped_point");
  const Outcome first = RunProgram("sweep sweep.yaml --out S", dir);
  ASSERT_EQ(first.status, kSweepFails) << first.err;
  // The point as a stopped run leaves it: its replicate records the error that stopped it
  // (results_json.cc writes "error" for such a replicate).
  fs::path point;
  for (const auto& entry : fs::directory_iterator(dir / "S/s")) {
    if (entry.is_directory()) point = entry.path();
  }
  ASSERT_FALSE(point.empty());
  nlohmann::json stopped = nlohmann::json::parse(Slurp(point / "results.json"));
  stopped["replicates"][0]["error"] = "run stopped: the event cap (--max-events) was reached";
  std::ofstream(point / "results.json") << stopped.dump();
  const Outcome again = RunProgram("sweep sweep.yaml --out S", dir);
  ASSERT_EQ(again.status, kSweepFails) << again.err;
  // SixPointSweep has six points: the stopped one runs, the other five resume.
  EXPECT_NE(again.out.find("(1 run, 5 resumed)"), std::string::npos) << again.out;
  EXPECT_FALSE(
      nlohmann::json::parse(Slurp(point / "results.json"))["replicates"][0].contains("error"));
}

TEST(OutputFolder, SweepRerunWithAnotherPassModelOrSeedRefuses) {
  const fs::path dir = SixPointSweep("stale_model");
  ASSERT_EQ(RunProgram("sweep sweep.yaml --out out", dir).status, kSweepFails);
  const std::string csv = Slurp(dir / "out/s/sweep.csv");
  const Outcome model = RunProgram("sweep sweep.yaml --out out --pass-model dem", dir);
  EXPECT_EQ(model.status, 2) << model.out << model.err;
  EXPECT_NE(model.err.find("pass_model: geometric -> dem"), std::string::npos) << model.err;
  const fs::path other = SixPointSweep("stale_seed", 8);
  fs::copy(dir / "out", other / "out", fs::copy_options::recursive);
  const Outcome seed = RunProgram("sweep sweep.yaml --out out", other);
  EXPECT_EQ(seed.status, 2) << seed.out << seed.err;
  EXPECT_NE(seed.err.find("seed: 7 -> 8"), std::string::npos) << seed.err;
  EXPECT_EQ(Slurp(dir / "out/s/sweep.csv"), csv);
  EXPECT_EQ(Slurp(other / "out/s/sweep.csv"), csv);
}

// 30 and 30.00000000001 shared the folder vezin.aperture_mm=30 (10 digits); equal values
// and two sweeps of one name are refused at validate.
TEST(OutputFolder, DistinctValuesGetDistinctFoldersAndDuplicatesAreRefused) {
  const fs::path dir = TempDir("values");
  fs::copy_file(Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  const std::string head = "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\n";
  std::ofstream(dir / "close.yaml") << head
                                    << "values: [30, 30.00000000001]\nreplicates: 1\ncycles: 1\n"
                                       "pass_model: geometric\n";
  const Outcome close = RunProgram("sweep close.yaml --out out", dir);
  ASSERT_EQ(close.status, kSweepFails) << close.err;
  EXPECT_NE(close.out.find("(2 run, 0 resumed)"), std::string::npos) << close.out;
  EXPECT_TRUE(fs::exists(dir / "out/s/vezin.aperture_mm=30/results.json"));
  EXPECT_TRUE(fs::exists(dir / "out/s/vezin.aperture_mm=30.00000000001/results.json"));
  const std::string csv = Slurp(dir / "out/s/sweep.csv");
  EXPECT_NE(csv.find("\nvezin.aperture_mm,30,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nvezin.aperture_mm,30.00000000001,"), std::string::npos) << csv;

  std::ofstream(dir / "twice.yaml") << head << "values: [30, 36, 30.0]\n";
  const Outcome twice = RunProgram("validate twice.yaml", dir);
  EXPECT_EQ(twice.status, 2) << twice.out;
  // Line 4, column 18: the third value, "30.0" (the first is at column 10).
  EXPECT_EQ(
      twice.err.rfind("error: twice.yaml:4:18: values: the value is listed twice (value 30.0", 0),
      0u)
      << twice.err;

  std::ofstream(dir / "other.yaml") << head << "values: [42]\n";
  std::ofstream(dir / "study.yaml") << "include: [close.yaml, other.yaml]\n";
  const Outcome names = RunProgram("validate study.yaml", dir);
  EXPECT_EQ(names.status, 2) << names.out;
  // Line 1, column 23: "other.yaml" in the include list.
  EXPECT_NE(names.err.find("study.yaml:1:23: include: "), std::string::npos) << names.err;
  EXPECT_NE(names.err.find("sweep name 's' is already used by close.yaml"), std::string::npos)
      << names.err;
}

// Issue 27 item 8: a what-if into the baseline's folder replaced its results unannounced.
TEST(OutputFolder, RunWithAnotherConfigurationRefusesToReplaceTheBaseline) {
  const fs::path dir = TempDir("what_if");
  // The geometric model (the preset's is dem) keeps the test in seconds.
  const std::string run = "run '" + (Repo() / "scenarios/cds_original.yaml").string() +
                          "' --pass-model geometric --cycles 2 --out R";
  const Outcome baseline = RunProgram(run, dir);
  ASSERT_TRUE(Finished(baseline)) << baseline.err;
  const fs::path results = dir / "R/cds_original/results.json";
  const std::string before = Slurp(results);

  const Outcome what_if = RunProgram(run + " --set vezin.delay_s=100", dir);
  EXPECT_EQ(what_if.status, 2) << what_if.out << what_if.err;
  // cds_original.yaml's vezin delay is 120 s.
  EXPECT_NE(what_if.err.find("vezin.delay_s: 120 -> 100"), std::string::npos) << what_if.err;
  EXPECT_NE(what_if.err.find("--force"), std::string::npos) << what_if.err;
  EXPECT_NE(what_if.err.find("--out"), std::string::npos) << what_if.err;
  EXPECT_TRUE(Slurp(results) == before) << "a refused run changed results.json";
  // Another seed, replicate count, --set, and the preset's own pass model (dem): each is
  // refused before it runs.
  const std::string preset =
      "run '" + (Repo() / "scenarios/cds_original.yaml").string() + "' --cycles 2 --out R";
  for (const std::string& other : {run + " --seed 2", run + " --replicates 2",
                                   run + " --set feed.feed_rate_t_per_h=80", preset}) {
    const Outcome o = RunProgram(other, dir);
    EXPECT_EQ(o.status, 2) << other << ": " << o.err;
    EXPECT_TRUE(Slurp(results) == before) << other;
  }
  EXPECT_NE(RunProgram(preset, dir).err.find("pass_model: geometric -> dem"), std::string::npos);

  // The identical command reproduces the same results (wall times and version aside).
  const Outcome again = RunProgram(run, dir);
  EXPECT_EQ(again.status, baseline.status) << again.err;
  auto stable = [](const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    for (auto& rep : j["replicates"]) rep.erase("wall_s");
    j.erase("version");
    return j;
  };
  EXPECT_TRUE(stable(Slurp(results)) == stable(before));

  // --resume keeps the identical configuration's results, runs nothing, exits with their
  // verdict; of another configuration it refuses as a plain run does (scripts/study.sh).
  const std::string kept = Slurp(results);
  const Outcome resumed = RunProgram(run + " --resume", dir);
  EXPECT_EQ(resumed.status, baseline.status) << resumed.err;
  EXPECT_NE(resumed.out.find("resumed:"), std::string::npos) << resumed.out;
  EXPECT_TRUE(Slurp(results) == kept) << "--resume rewrote results.json";
  EXPECT_EQ(RunProgram(run + " --seed 2 --resume", dir).status, 2);
  EXPECT_TRUE(Slurp(results) == kept);

  const Outcome forced = RunProgram(run + " --set vezin.delay_s=100 --force", dir);
  ASSERT_TRUE(Finished(forced)) << forced.err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(results));
  bool delay_100 = false;
  for (const auto& p : j["parameters"])
    delay_100 |= p["key"] == "vezin.delay_s" && p["value"] == "100";
  EXPECT_TRUE(delay_100) << "--force wrote the what-if";
}

// Issue 33 finding 2: two runs into one --out shared fixed temporary names and corrupted
// each other. The first holds the folder; the second refuses with exit 2 naming it.
TEST(OutputFolder, SecondRunIntoTheSameFolderRefusesWhileTheFirstWrites) {
  const fs::path dir = TempDir("two_writers");
  const std::string scenario = (Repo() / "scenarios/cds_original.yaml").string();
  // Paced at 500 x real time, two 600 s cycles take about 2.5 s: the second run starts
  // while the first holds the folder.
  const pid_t first = fork();
  ASSERT_GE(first, 0);
  if (first == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    freopen("first.out", "w", stdout);
    freopen("first.err", "w", stderr);
    execl(Bin().c_str(), Bin().c_str(), "run", scenario.c_str(), "--cycles", "2", "--replicates",
          "1", "--realtime", "500", "--seed", "11", "--out", "R", static_cast<char*>(nullptr));
    _exit(127);
  }
  // The lock file names its holder once the first run holds it.
  const fs::path lock = dir / "R/cds_original/.sampleline.lock";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (Slurp(lock).find(std::to_string(first)) == std::string::npos &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const Outcome second =
      RunProgram("run '" + scenario + "' --cycles 2 --replicates 1 --seed 12 --out R", dir);
  int status = 0;
  waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_TRUE(WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 1) << Slurp(dir / "first.err");
  EXPECT_EQ(second.status, 2) << second.out << second.err;
  EXPECT_NE(second.err.find("pid " + std::to_string(first)), std::string::npos) << second.err;
  // The first run's files are whole and its own (seed 11), nothing temporary is left.
  const fs::path out = dir / "R/cds_original";
  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "results.json"));
  EXPECT_EQ(j["base_seed"], "11");
  ASSERT_EQ(j["replicates"].size(), 1u);
  EXPECT_EQ(j["replicates"][0]["lcm_log"], "R/cds_original/replicate_1.lcmlog");
  EXPECT_EQ(j["replicates"][0]["cycles"].size(), 2u);
  // increments.csv: a header and a row per increment of the results (none dropped or mixed).
  std::size_t increments = 0;
  for (const auto& c : j["replicates"][0]["cycles"]) increments += c["vezin_increments"].size();
  const std::string csv = Slurp(out / "increments.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), increments + 1);
  EXPECT_GT(fs::file_size(out / "replicate_1.lcmlog"), 0u);
  for (const auto& e : fs::recursive_directory_iterator(dir / "R")) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == ".sampleline.lock" || name[0] != '.') << e.path();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << e.path();
  }
}

// Issue 33 finding 2's disk full: the run exited 3 ("internal error") and left a new partial
// log beside the previous run's results. On a small tmpfs in a private mount namespace (the
// test's own: `unshare -m`, as root), an earlier run completes; the same run again is paced
// so that the disk can be filled while it runs. It must exit 1 saying "no space left on
// device" and leave the earlier results as they were, with nothing partial beside them.
TEST(OutputFolder, DiskFullFailsClearlyAndKeepsTheEarlierResults) {
  const fs::path dir = TempDir("disk_full");
  const std::string scenario = (Repo() / "scenarios/cds_original.yaml").string();
  std::ofstream(dir / "fill.sh") << R"(set -u
work=$1; bin=$2; scenario=$3
mkdir -p "$work/disk"
# 80 MB: `run` checks for 64 MB free beyond its log's estimate before it starts.
mount -t tmpfs -o size=80m tmpfs "$work/disk" || exit 77
cd "$work/disk"
# Paced at 1000 x real time, three 600 s cycles take about 2 s; the shipped plant's speed
# rule relaxed (cli_util.h) so that the earlier run passes.
run="$bin run $scenario --pass-model geometric --cycles 3 --replicates 1 --realtime 1000 --out R)"
                                 << sampleline::testing::kSpeedRuleRelaxed << R"("
$run >"$work/earlier.out" 2>&1
echo $? >"$work/earlier.status"
cp -a R "$work/earlier"
# The identical run; the disk is filled once its staging folder exists.
$run >"$work/full.out" 2>"$work/full.err" &
pid=$!
n=0
while ! ls -d R/cds_original/.partial.* >/dev/null 2>&1 && [ $n -lt 600 ]; do
  sleep 0.05; n=$((n + 1))
done
dd if=/dev/zero of=filler bs=1M >/dev/null 2>&1
wait $pid
echo $? >"$work/full.status"
cp -a R "$work/after"
)";
  const int raw =
      std::system(("unshare -m --propagation private sh '" + (dir / "fill.sh").string() + "' '" +
                   dir.string() + "' '" + Bin() + "' '" + scenario + "'")
                      .c_str());
  if (!WIFEXITED(raw) || WEXITSTATUS(raw) != 0) GTEST_SKIP() << "no private tmpfs here (root?)";
  ASSERT_EQ(Slurp(dir / "earlier.status"), "0\n") << Slurp(dir / "earlier.out");
  EXPECT_EQ(Slurp(dir / "full.status"), "1\n") << Slurp(dir / "full.err");
  EXPECT_NE(Slurp(dir / "full.err").find("error: no space left on device: writing"),
            std::string::npos)
      << Slurp(dir / "full.err");
  for (const char* name : {"results.json", "increments.csv", "report.html", "replicate_1.lcmlog"}) {
    const fs::path was = dir / "earlier/cds_original" / name,
                   is = dir / "after/cds_original" / name;
    ASSERT_TRUE(fs::exists(is)) << name;
    EXPECT_TRUE(Slurp(was) == Slurp(is)) << name << " changed";
  }
  for (const auto& e : fs::directory_iterator(dir / "after/cds_original")) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == ".sampleline.lock" || name[0] != '.') << e.path();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << e.path();
  }
}

}  // namespace
