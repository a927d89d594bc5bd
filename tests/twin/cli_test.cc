// The sampleline program as a user runs it: exit statuses, one-line located errors,
// results files, and a sweep that is killed midway and resumed. The output cases (issue
// 15: verdicts, numbering, progress, --version, --vtk) are in cli_output_test.cc.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/twin/cli_util.h"

namespace {

namespace fs = std::filesystem;
using sampleline::testing::Bin;
using sampleline::testing::kSpeedRuleRelaxed;
using sampleline::testing::Outcome;
using sampleline::testing::Repo;
using sampleline::testing::RunProgram;
using sampleline::testing::TempDir;

TEST(Cli, MalformedFilesExitWith2AndOneLocatedLine) {
  const fs::path dir = TempDir("malformed");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"truncated.yaml", "name: t\nprimary: {cutter_speed_cm_per_s: 45\n"},
      {"wrong_type.yaml", "name: t\nvezin: {aperture_mm: wide}\n"},
      {"unknown_key.yaml", "name: t\nvezin: {apperture_mm: 60}\n"},
      {"huge.yaml", "name: t\nfeed: {feed_rate_t_per_h: 1e999}\n"},
      {"empty.yaml", ""},
      {"binary.yaml", std::string("\x00\x01\x02\xff", 4)},
      {"negative.yaml", "name: t\nbelts: {belt_1: {speed_cm_per_s: -3}}\n"},
  };
  for (const auto& [name, text] : files) {
    {
      std::ofstream f(dir / name, std::ios::binary);
      f << text;
    }
    for (const std::string verb : {"validate", "run", "check-timing"}) {
      const Outcome o = RunProgram(verb + " " + name, dir);
      EXPECT_EQ(o.status, 2) << verb << " " << name << ": " << o.err;
      // Exactly one line on stderr, naming the file.
      EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1)
          << verb << " " << name << ": " << o.err;
      EXPECT_NE(o.err.find(name), std::string::npos) << o.err;
    }
  }
  // Line and column where the file has them: the unknown key is at line 2, column 9.
  const Outcome o = RunProgram("validate unknown_key.yaml", dir);
  EXPECT_NE(
      o.err.find(
          "unknown_key.yaml:2:9: vezin.apperture_mm: unknown key (did you mean 'aperture_mm'?)"),
      std::string::npos)
      << o.err;
}

TEST(Cli, UnknownOptionsAndMissingFilesAreBadInput) {
  const fs::path dir = TempDir("flags");
  EXPECT_EQ(RunProgram("run", dir).status, 2);
  EXPECT_EQ(RunProgram("run no_such_file.yaml", dir).status, 2);
  EXPECT_EQ(RunProgram("frobnicate", dir).status, 2);
  EXPECT_EQ(RunProgram("run x.yaml --replicates 0", dir).status, 2);
  EXPECT_EQ(RunProgram("--help", dir).status, 0);
}

TEST(Cli, CheckTimingPassesTheOriginalAndFailsALateIncrement) {
  const fs::path dir = TempDir("timing");
  const Outcome ok =
      RunProgram("check-timing '" + (Repo() / "scenarios/cds_original.yaml").string() + "'" +
                     kSpeedRuleRelaxed,
                 dir);
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  // A belt 1 four times longer at half speed puts the burden's head at the vezin long
  // after the 120 s window (4 x 0.6 m / 0.015 m/s = 160 s on belt 1 alone): it must fail.
  {
    std::ofstream f(dir / "late.yaml");
    f << "name: late\nbelts: {belt_1: {speed_cm_per_s: 1.5, length_m: 2.4}}\n";
  }
  const Outcome late = RunProgram("check-timing late.yaml", dir);
  EXPECT_EQ(late.status, 1) << late.out << late.err;
  EXPECT_NE(late.out.find("fail"), std::string::npos) << late.out;
}

TEST(Cli, RunWritesResultsWhoseBalanceCloses) {
  const fs::path dir = TempDir("run");
  const Outcome o = RunProgram("run '" + (Repo() / "scenarios/cds_original.yaml").string() +
                                   "' --replicates 2 --cycles 2 --out out" + kSpeedRuleRelaxed,
                               dir);
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("95% half-width"), std::string::npos);
  std::ifstream f(dir / "out/cds_original/results.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  ASSERT_EQ(j["replicates"].size(), 2u);
  for (const auto& rep : j["replicates"]) {
    ASSERT_EQ(rep["cycles"].size(), 2u);
    for (const auto& c : rep["cycles"]) {
      // The composite is the sum of its increments (each class).
      double inc_sum = 0.0;
      for (const auto& inc : c["vezin_increments"]) inc_sum += inc["sample_kg"].get<double>();
      EXPECT_NEAR(inc_sum, c["composite"]["sample_kg"].get<double>(), 1e-9 * (1.0 + inc_sum));
      // The lot is accounted for: sample + reject + still in the system.
      const auto& b = c["mass_balance"];
      const double fed = b["fed_kg"].get<double>();
      EXPECT_NEAR(b["sample_kg"].get<double>() + b["reject_kg"].get<double>() +
                      b["in_system_kg"].get<double>(),
                  fed, 1e-9 * fed);
      // The sector's share of the primary increment is kept: beta / (2 pi) = 10 % with
      // beta = 2 asin(A / (2 r_e)) = 36 deg (A = 60 mm at the effective cutting radius
      // r_e = 97.08 mm, config.h's derivation from the plant's 10 % split; cutter_pass.h).
      EXPECT_NEAR(b["sample_kg"].get<double>() / fed, 0.100, 0.025);
    }
    EXPECT_LT(rep["mass_balance"]["max_relative_residual"].get<double>(), 1e-9);
  }
  ASSERT_EQ(j["statistics"].size(), 5u);
  EXPECT_TRUE(fs::exists(dir / "out/cds_original/increments.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/cds_original/report.html"));
  EXPECT_TRUE(fs::exists(dir / "out/cds_original/replicate_1.lcmlog"));
}

// A sweep of the shipped plant exits 1 (issue 27 item 4: a sweep's status is its points'
// verdict): every point fails the 0.6 m/s speed rule (the vezin meets the stream's outer
// edge at 0.635 m/s, issue 30), apertures under 45 mm the 3 D rule too. These tests are
// about resuming and refusing, not about the verdict.
constexpr int kSweepFails = 1;

// Reads a sweep's sweep.json without anything that legitimately differs between runs.
nlohmann::json SweepTable(const fs::path& file) {
  std::ifstream f(file);
  return nlohmann::json::parse(f);
}

TEST(Cli, SweepKilledMidwayAndResumedMatchesAnUninterruptedRun) {
  const fs::path dir = TempDir("sweep");
  fs::copy_file(Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  {
    std::ofstream f(dir / "sweep.yaml");
    // Six points of two replicates of two cycles: each point takes a few tenths of a
    // second, so the run can be killed between points.
    f << "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\nvalues: [30, 36, 42, 48, 54, "
         "60]\n"
         "replicates: 2\nseed: 7\ncycles: 2\npass_model: geometric\n";
  }
  const Outcome whole = RunProgram("sweep sweep.yaml --out whole", dir);
  ASSERT_EQ(whole.status, kSweepFails) << whole.err;

  // Start the same sweep and kill it as soon as its first point is on disk.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    freopen("/dev/null", "w", stderr);
    execl(Bin().c_str(), Bin().c_str(), "sweep", "sweep.yaml", "--out", "cut",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path first = dir / "cut/s/vezin.aperture_mm=30/results.json";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(first) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(fs::exists(first));
  ASSERT_FALSE(fs::exists(dir / "cut/s/sweep.json")) << "the sweep finished before it was killed";

  const Outcome resumed = RunProgram("sweep sweep.yaml --out cut", dir);
  ASSERT_EQ(resumed.status, kSweepFails) << resumed.err;
  EXPECT_NE(resumed.out.find("resumed"), std::string::npos);
  EXPECT_EQ(resumed.out.find(" 0 resumed"), std::string::npos)
      << resumed.out;  // something was resumed
  EXPECT_EQ(SweepTable(dir / "cut/s/sweep.json"), SweepTable(dir / "whole/s/sweep.json"));
  std::ifstream a(dir / "cut/s/sweep.csv"), b(dir / "whole/s/sweep.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
}

// Issue 17 item 8: files that `validate` accepted and `run` then rejected (without a
// location), or that crashed with exit 3. validate, run and check-timing must give the
// same one located line and exit 2.
TEST(Cli, ValidateRunAndCheckTimingRejectTheSameFilesWithTheSameLine) {
  const fs::path dir = TempDir("same_errors");
  std::string classes = "name: t\nmaterial:\n  top_size_mm: 200\n  classes:\n";
  for (int i = 0; i < 128; ++i) {
    // 128 classes summing to 100 %: 0.8 + 127 x 0.78125.
    classes.append("    - {size_mm: ").append(std::to_string(i + 1));
    classes.append(", mass_fraction_pct: ").append(i == 0 ? "0.8" : "0.78125").append("}\n");
  }
  const std::vector<std::pair<std::string, std::string>> files = {
      {"dem_thread.yaml", "name: t\ndem: {thread: 2}\n"},
      {"complex_key.yaml", "name: t\n? [a, b]\n: 1\n"},
      {"bad_utf8.yaml", "name: bad\xffname\n"},
      {"absolute_name.yaml", "name: /tmp/escape\n"},
      {"dotdot_name.yaml", "name: ../../escape\n"},
      {"empty_name.yaml", "name: ''\n"},
      {"duplicate.yaml", "name: t\nseed: 1\nseed: 2\n"},
      {"null.yaml", "name: t\nvezin: {aperture_mm: ~}\n"},
      {"seed_float.yaml", "name: t\nseed: 1e3\n"},
      {"tiny.yaml", "name: t\nstate_sample_period_s: 1e-300\n"},
      {"underflow.yaml", "name: t\nvezin: {aperture_mm: 1e-400}\n"},
      {"fault_late.yaml", "name: t\nfaults: [{kind: sensor_miss, time_s: 5000}]\n"},
      {"fault_zero.yaml",
       "name: t\nfaults: [{kind: belt_stop, time_s: 30, duration_s: 0, target: sample_belt_1}]\n"},
      {"drift.yaml", "name: t\nfeed: {composition_drift_pct: 55}\n"},
      {"aperture.yaml", "name: t\nvezin: {aperture_mm: 1000}\n"},
      {"repose.yaml", "name: t\nmaterial: {repose_angle_deg: 90}\n"},
      {"delay.yaml", "name: t\nprimary: {cut_interval_s: 100}\n"},
      {"not_modelled.yaml", "name: t\nmaterial: {moisture_pct: 2}\n"},
      {"classes.yaml", classes},
  };
  for (const auto& [name, text] : files) {
    std::ofstream(dir / name, std::ios::binary) << text;
    const Outcome v = RunProgram("validate " + name, dir);
    EXPECT_EQ(v.status, 2) << name << ": " << v.out << v.err;
    EXPECT_EQ(std::count(v.err.begin(), v.err.end(), '\n'), 1) << name << ": " << v.err;
    // FILE:LINE:COL (every one of these has a position in the file).
    EXPECT_EQ(v.err.rfind("error: " + name + ":", 0), 0u) << v.err;
    EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(v.err[7 + name.size() + 1]))) << v.err;
    const Outcome r = RunProgram("run " + name + " --out out", dir);
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_EQ(r.err, v.err) << name;
    const Outcome c = RunProgram("check-timing " + name, dir);
    EXPECT_EQ(c.status, 2) << name;
    EXPECT_EQ(c.err, v.err) << name;
  }
  // Nothing was written outside (or into) --out by a rejected name.
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists("/tmp/escape"));
}

TEST(Cli, SetOverlaysTheFileAndErrorsNameTheFlag) {
  const fs::path dir = TempDir("set");
  std::string preset = "'";
  preset.append((Repo() / "scenarios/cds_original.yaml").string()).append("'");
  const Outcome bad = RunProgram("run " + preset + " --set vezin.aperture_mm=abc", dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err,
            "error: --set vezin.aperture_mm=abc: expected a number (value abc; allowed: a number "
            ">= 1 and <= 1000 (mm))\n");
  // A cross-field error caused by the flag blames the flag.
  const Outcome cross = RunProgram("check-timing " + preset + " --set vezin.delay_s=700", dir);
  EXPECT_EQ(cross.status, 2);
  EXPECT_EQ(cross.err.rfind("error: --set vezin.delay_s=700: the vezin delay is not shorter", 0),
            0u)
      << cross.err;
  const Outcome sweep = RunProgram(
      "sweep '" + (Repo() / "scenarios/study/ci_small.yaml").string() + "' --set nope=1", dir);
  EXPECT_EQ(sweep.status, 2);
  EXPECT_EQ(sweep.err.rfind("error: --set nope=1: unknown key", 0), 0u) << sweep.err;
  // Applied: a what-if run under its own name, with the overridden aperture.
  const Outcome ok = RunProgram("run " + preset +
                                    " --set name=what_if --set vezin.aperture_mm=45 "
                                    "--replicates 1 --out out" +
                                    kSpeedRuleRelaxed,
                                dir);
  ASSERT_EQ(ok.status, 0) << ok.err;
  std::ifstream f(dir / "out/what_if/results.json");
  ASSERT_TRUE(f.good());
  EXPECT_EQ(nlohmann::json::parse(f)["scenario"], "what_if");
  // --seed is read as strictly as the file's seed (it wrapped -1 to 2^64-1).
  const Outcome seed = RunProgram("run " + preset + " --seed -1 --out out", dir);
  EXPECT_EQ(seed.status, 2);
  EXPECT_EQ(
      seed.err.rfind("error: --seed -1: seed: expected a whole number (decimal digits only)", 0),
      0u)
      << seed.err;
  EXPECT_EQ(RunProgram("validate " + preset + " --set vezin.aperture_mm=abc", dir).err, bad.err);
  // --cycles is checked like the file's cycles: a fault after the last cycle is an error.
  std::ofstream(dir / "fault.yaml") << "name: f\ncycles: 3\nfaults: [{kind: sensor_miss, time_s: "
                                       "1500}]\n";
  EXPECT_EQ(RunProgram("validate fault.yaml", dir).status, 0);
  const Outcome fewer = RunProgram("run fault.yaml --cycles 1 --out out", dir);
  EXPECT_EQ(fewer.status, 2);
  EXPECT_NE(fewer.err.find("fault.yaml:3:38: faults[0].time_s: is after the run's last cycle"),
            std::string::npos)
      << fewer.err;
}

TEST(Cli, SweepFilesAreStrictAtValidate) {
  const fs::path dir = TempDir("sweep_strict");
  std::ofstream(dir / "base.yaml") << "name: base\n";
  for (const std::string seed : {"-1", "12abc", "0x10"}) {
    std::ofstream(dir / "s.yaml") << "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\n"
                                     "values: [30]\nseed: "
                                  << seed << "\n";
    const Outcome o = RunProgram("validate s.yaml", dir);
    EXPECT_EQ(o.status, 2) << seed;
    EXPECT_EQ(o.err.rfind("error: s.yaml:5:7: seed: expected a whole number", 0), 0u) << o.err;
    EXPECT_EQ(RunProgram("sweep s.yaml --out out", dir).err, o.err);
  }
}

// docs/scenarios.md lists every parameter as `describe` prints it: the docs cannot drift
// from the schema.
TEST(Cli, ScenarioDocsHoldTheDescribeOutput) {
  const fs::path dir = TempDir("describe");
  const Outcome o = RunProgram("describe", dir);
  ASSERT_EQ(o.status, 0);
  std::ifstream f(Repo() / "docs/scenarios.md");
  std::stringstream doc;
  doc << f.rdbuf();
  EXPECT_NE(doc.str().find(o.out), std::string::npos)
      << "docs/scenarios.md is out of date: paste `sampleline describe` into it";
}

}  // namespace
