// What `run` and `sweep` tell a user (issue 15): the exit status follows the verdicts, a
// failure says why, user mistakes exit 2 with what to do, people's numbering and class
// labels, progress only on a terminal, --version, --vtk frames with the cutter walls, and
// sampleline calibrate --help.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "tests/twin/cli_util.h"

namespace {

namespace fs = std::filesystem;
namespace cli = sampleline::testing;

void Write(const fs::path& file, const std::string& text) {
  std::ofstream f(file);
  f << text;
}

nlohmann::json Json(const fs::path& file) {
  std::ifstream f(file);
  return nlohmann::json::parse(f);
}

std::string LastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.rfind('\n') + 1);
}

TEST(CliOutput, LateVezinExits1AndSaysWhy) {
  // The vezin starts 150 s after the primary cut. The burden would reach it 135.4 s after
  // the cut as a rigid stream (the study's timing: belt 1 0.6 m at 3 cm/s, belt 2 at 10 cm/s)
  // and be gone 10.5 s later. The measured landing kernel (segregation_landing.h) spreads
  // it: its reach behind the fines' mean, 7 tail scales (b- = 1.34 b+, sd 0.167 m at
  // 2.5 mm: b- = 0.134 m, 0.90 m with the mode's offset), and the fines' mean shift
  // (0.046 m behind) end it 9.5 s later, at 155.5 s: gone before the vezin turns (at 140 s
  // it met grains thrown back). No increment, and the run must fail (it exited 0).
  const fs::path dir = cli::TempDir("late");
  Write(dir / "late.yaml", "name: late\nvezin: {delay_s: 150}\n");
  const cli::Outcome o = cli::RunProgram("run late.yaml --out out", dir);
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("took no increment"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("vezin start at 160.000 s"), std::string::npos) << o.out;
  EXPECT_EQ(LastLine(o.out).rfind("Overall: FAIL", 0), 0u) << o.out;
  EXPECT_NE(LastLine(o.out).find("1 cycle took no increment"), std::string::npos) << o.out;
  const auto j = Json(dir / "out/late/results.json");
  EXPECT_EQ(j["verdict"]["overall"], "fail");
}

TEST(CliOutput, BeltStopAndMissedParkExit1WithTheirTimes) {
  // The belt stop (30 s) and the missed park flag are alarms of error severity: the run
  // fails and prints both with their simulated times (it printed neither and exited 0).
  const fs::path dir = cli::TempDir("fault");
  Write(dir / "fault.yaml",
        "name: fault\nfaults:\n  - {kind: sensor_miss, time_s: 250, count: 1}\n"
        "  - {kind: belt_stop, time_s: 30, duration_s: 20, target: sample_belt_1}\n" +
            std::string(cli::kSpeedRuleRelaxedYaml));
  const cli::Outcome o = cli::RunProgram("run fault.yaml --out out", dir);
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("t =    30.000 s  alarm    belt_stop"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("sensor_missed_flag"), std::string::npos) << o.out;
  EXPECT_NE(LastLine(o.out).find("2 alarms"), std::string::npos) << o.out;
  const auto j = Json(dir / "out/fault/results.json");
  EXPECT_EQ(j["verdict"]["failures"].size(), 2u) << j["verdict"].dump(1);
}

TEST(CliOutput, CleanRunPrintsIncrementsSampleMassAndPasses) {
  const fs::path dir = cli::TempDir("clean");
  // The mean pile (no particle draw: issue 14 item 4), so that the geometric replicates are
  // identical and the run says so.
  const cli::Outcome o =
      cli::RunProgram("run '" + (cli::Repo() / "scenarios/cds_original.yaml").string() +
                          "' --pass-model geometric --replicates 2 --cycles 2 --out out"
                          " --set belts.segregation.pile_overdispersion=0" +
                          cli::kSpeedRuleRelaxed,
                      dir);
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  EXPECT_EQ(LastLine(o.out).rfind("Overall: pass", 0), 0u) << o.out;
  // One row per replicate and cycle, numbered from 1, with results.json's figures.
  const auto j = Json(dir / "out/cds_original/results.json");
  for (const auto& rep : j["replicates"]) {
    for (const auto& c : rep["cycles"]) {
      char row[160];
      std::snprintf(row, sizeof row, "%11d%7d%12zu%11.3f", rep["replicate"].get<int>() + 1,
                    c["cycle"].get<int>() + 1, c["vezin_increments"].size(),
                    c["composite"]["sample_kg"].get<double>());
      EXPECT_NE(o.out.find(row), std::string::npos) << row << "\n" << o.out;
    }
  }
  // The geometric model with a steady feed gives identical replicates: say so.
  EXPECT_NE(o.out.find("replicates gave identical extractions"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("--pass-model dem"), std::string::npos) << o.out;
  // The identical replicates are the one warning: with the rigid stream at the transfer (the
  // scenarios' default) the pile's head reaches the vezin 5.4 s after its start (125.4 s
  // after the cut, docs/segregation.md), after the rotor's 4.6 s to full speed, so no
  // timing check warns.
  EXPECT_NE(LastLine(o.out).find("(1 warning)"), std::string::npos) << o.out;
  // Quiet on stderr when it is not a terminal (here a file).
  EXPECT_EQ(o.err, "");
  // By default each replicate draws its own pile: the replicates differ, no such warning.
  const cli::Outcome drawn = cli::RunProgram(
      "run '" + (cli::Repo() / "scenarios/cds_original.yaml").string() +
          "' --pass-model geometric --replicates 2 --cycles 1 --out drawn" + cli::kSpeedRuleRelaxed,
      dir);
  ASSERT_EQ(drawn.status, 0) << drawn.out << drawn.err;
  EXPECT_EQ(drawn.out.find("replicates gave identical extractions"), std::string::npos)
      << drawn.out;
}

TEST(CliOutput, UserMistakesExit2WithWhatToDo) {
  const fs::path dir = cli::TempDir("mistakes");
  Write(dir / "s.yaml", "name: s\n");
  Write(dir / "a_file", "");
  Write(dir / "sweep.yaml",
        "name: w\nbase: s.yaml\nparameter: vezin.aperture_mm\nvalues: [40]\nreplicates: 1\n");
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : std::vector<Case>{
           // --out under a regular file cannot be created (was exit 3, an internal error).
           {"run s.yaml --out a_file/x", "choose a folder you can write with --out DIR"},
           {"run s.yaml --replicates 0", "--replicates"},
           {"run s.yaml --pass-model fast", "--pass-model"},
           {"run s.yaml --realtime -2", "--realtime"},
           {"run s.yaml --vtk frames", "--pass-model dem"},
           {"sweep s.yaml --jobs 0", "--jobs"},
           {"sweep sweep.yaml --out a_file/x", "choose a folder you can write with --out DIR"},
       }) {
    const cli::Outcome o = cli::RunProgram(c.args, dir);
    EXPECT_EQ(o.status, 2) << c.args << ": " << o.out << o.err;
    EXPECT_NE(o.err.find(c.expect), std::string::npos) << c.args << ": " << o.err;
  }
  EXPECT_FALSE(fs::exists(dir / "frames")) << "nothing written before the flags were checked";
}

TEST(CliOutput, RealtimeZeroRunsUnpacedAsTheDefaultDoes) {
  // `--realtime 0` is the default spelled out (twin.h: 0 is as fast as possible); the
  // browser tests pass it for a run they only record. Same seed, same increments.
  const fs::path dir = cli::TempDir("realtime0");
  Write(dir / "s.yaml", "name: s\n" + std::string(cli::kSpeedRuleRelaxedYaml));
  ASSERT_EQ(cli::RunProgram("run s.yaml --cycles 1 --seed 5 --out a", dir).status, 0);
  const cli::Outcome zero =
      cli::RunProgram("run s.yaml --cycles 1 --seed 5 --realtime 0 --out b", dir);
  ASSERT_EQ(zero.status, 0) << zero.err;
  EXPECT_EQ(cli::Slurp(dir / "a/s/increments.csv"), cli::Slurp(dir / "b/s/increments.csv"));
}

TEST(CliOutput, VersionInProgramAndResults) {
  const fs::path dir = cli::TempDir("version");
  const cli::Outcome v = cli::RunProgram("--version", dir);
  ASSERT_EQ(v.status, 0) << v.err;
  // "sampleline 0.1.0" or, in a git checkout, "sampleline 0.1.0+<describe>".
  std::smatch m;
  const std::string line = LastLine(v.out);
  ASSERT_TRUE(std::regex_match(line, m, std::regex("sampleline (\\d+\\.\\d+\\.\\d+\\S*)"))) << line;
  Write(dir / "s.yaml",
        "name: s\nvezin: {aperture_mm: 45}\n" + std::string(cli::kSpeedRuleRelaxedYaml));
  ASSERT_EQ(cli::RunProgram("run s.yaml --out out --seed 7", dir).status, 0);
  const auto j = Json(dir / "out/s/results.json");
  EXPECT_EQ(j["version"], m[1].str());
  EXPECT_EQ(j["base_seed"], "7");
  // Every scenario parameter `describe` lists is in results.json, with whether it is the
  // default: the aperture and the seed were changed, the belt speed was not.
  const cli::Outcome d = cli::RunProgram("describe", dir);
  std::set<std::string> described;
  std::istringstream lines(d.out);
  for (std::string l; std::getline(lines, l);) {
    if (!l.empty() && l[0] != ' ' && l.find(':') == std::string::npos)
      described.insert(l.substr(0, l.find(' ')));
  }
  std::map<std::string, nlohmann::json> params;
  for (const auto& p : j["parameters"]) params[p["key"]] = p;
  for (const auto& key : described) EXPECT_TRUE(params.count(key)) << key;
  EXPECT_EQ(params["vezin.aperture_mm"]["value"], "45");
  EXPECT_FALSE(params["vezin.aperture_mm"]["is_default"].get<bool>());
  EXPECT_EQ(params["seed"]["value"], "7");
  EXPECT_TRUE(params["belts.belt_1.speed_cm_per_s"]["is_default"].get<bool>());
}

TEST(CliOutput, OneNumberingAndOneLabelPerClass) {
  // docs/outputs.md: cycles, replicates and increments count from 1 in the terminal, CSV
  // and file names; a class reads "2.5 mm", "10 mm" everywhere.
  const fs::path dir = cli::TempDir("numbering");
  ASSERT_EQ(cli::RunProgram("run '" + (cli::Repo() / "scenarios/cds_original.yaml").string() +
                                "' --pass-model geometric --replicates 2 --cycles 2 --out out" +
                                cli::kSpeedRuleRelaxed,
                            dir)
                .status,
            0);
  const fs::path out = dir / "out/cds_original";
  EXPECT_TRUE(fs::exists(out / "replicate_1.lcmlog"));
  EXPECT_TRUE(fs::exists(out / "replicate_2.lcmlog"));
  EXPECT_FALSE(fs::exists(out / "replicate_0.lcmlog"));
  std::istringstream csv(cli::Slurp(out / "increments.csv"));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header.rfind("replicate,cycle,increment,", 0), 0u) << header;
  EXPECT_NE(header.find(",sample_kg 2.5 mm,"), std::string::npos) << header;
  EXPECT_NE(header.find(",extraction_pct 10 mm,"), std::string::npos) << header;
  EXPECT_NE(header.find(",extraction_pct 13.3 mm,"), std::string::npos) << header;
  EXPECT_EQ(first.rfind("1,1,1,", 0), 0u) << first;
  std::set<std::string> cycles;
  for (std::string l; std::getline(csv, l);) cycles.insert(l.substr(0, l.find(',', 2)));
  EXPECT_TRUE(cycles.count("2,2")) << "replicate 2, cycle 2 present";
  EXPECT_FALSE(cycles.count("0,0"));
  const std::string terminal = cli::Slurp(dir / "stdout.txt");
  EXPECT_NE(terminal.find("    2.5 mm     6.3 mm      10 mm    13.3 mm      15 mm"),
            std::string::npos)
      << terminal;
}

// Runs `args` under script(1), which gives the program a terminal, and returns what it
// wrote there; its status must be `status`.
std::string RunOnTerminal(const std::string& args, const fs::path& dir, int status = 0) {
  const std::string inner = "'" + cli::Bin() + "' " + args;
  const cli::Outcome o =
      cli::RunProgram("-q -e -c \"" + inner + "\" /dev/null", dir, "/usr/bin/script");
  EXPECT_EQ(o.status, status) << o.out << o.err;
  return o.out;
}

TEST(CliOutput, ProgressPerCycleAndPerSweepPointOnATerminal) {
  const fs::path dir = cli::TempDir("progress");
  const std::string run = RunOnTerminal(
      "run '" + (cli::Repo() / "scenarios/cds_original.yaml").string() +
          "' --pass-model geometric --replicates 2 --cycles 2 --out out" + cli::kSpeedRuleRelaxed,
      dir);
  // One step per cycle of every replicate, with the time left.
  for (const char* step : {"1/4 replicate 1/2, cycle 1/2", "2/4 replicate 1/2, cycle 2/2",
                           "3/4 replicate 2/2, cycle 1/2", "4/4 replicate 2/2, cycle 2/2"})
    EXPECT_NE(run.find(step), std::string::npos) << step << "\n" << run;
  EXPECT_NE(run.find("ETA"), std::string::npos) << run;
  fs::copy_file(cli::Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  Write(dir / "sweep.yaml",
        "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\nvalues: [40, 50, 60]\n"
        "replicates: 1\nseed: 7\ncycles: 1\npass_model: geometric\n");
  // Exit 1: the 40 mm point breaks the 3 D aperture rule (45 mm), and a sweep's status is
  // its points' verdict (issue 27 item 4).
  const std::string sweep =
      RunOnTerminal(std::string("sweep sweep.yaml --out sw") + cli::kSpeedRuleRelaxed, dir, 1);
  for (const char* step : {"0/3 sweep s: vezin.aperture_mm=40, replicate 1/1, cycle 1/1",
                           "1/3 sweep s: vezin.aperture_mm=", "3/3 sweep s: "})
    EXPECT_NE(sweep.find(step), std::string::npos) << step << "\n" << sweep;
  EXPECT_NE(sweep.find("ETA"), std::string::npos) << sweep;
  // The sweep table's class columns carry the same labels (docs/outputs.md).
  const std::string table = cli::Slurp(dir / "sw/s/sweep.csv");
  EXPECT_NE(table.find(",mean_pct 2.5 mm,"), std::string::npos) << table;
  EXPECT_NE(table.find(",ci95_half_pct 15 mm,"), std::string::npos) << table;
  // Not a terminal: nothing on stderr.
  const cli::Outcome quiet =
      cli::RunProgram(std::string("sweep sweep.yaml --out sw2") + cli::kSpeedRuleRelaxed, dir);
  EXPECT_EQ(quiet.status, 1);
  EXPECT_EQ(quiet.err, "");
}

TEST(CliOutput, VtkFramesHaveTheCutterWallsAndOpenInVtk) {
  // Every frame had "POLYGONS 0 0": the walls were missing. The vezin cutter is two lips,
  // each a convex hull with at least 4 faces: a frame has at least 8 polygons.
  const fs::path dir = cli::TempDir("vtk");
  const cli::Outcome o = cli::RunProgram(
      "run '" + (cli::Repo() / "scenarios/cds_original.yaml").string() +
          "' --pass-model dem --replicates 1 --out out --vtk frames" + cli::kSpeedRuleRelaxed,
      dir);
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  std::vector<fs::path> frames;
  for (const auto& e : fs::directory_iterator(dir / "frames/replicate_1"))
    frames.push_back(e.path());
  ASSERT_FALSE(frames.empty());
  std::sort(frames.begin(), frames.end());
  // Cycles and passes numbered from 1 in the names: one cycle, cycle1; no pass0 (a pass
  // whose stream held no whole particle, as the landing kernel's first often does, has no
  // frame, so pass1 may be missing). Every increment that kept a sample had particles, so
  // its pass (0-based index k in results.json) has frames named pass{k + 1}.
  for (const fs::path& f : frames) {
    EXPECT_EQ(f.filename().string().rfind("dem_vezin_cycle1_pass", 0), 0u) << f;
    EXPECT_EQ(f.filename().string().rfind("dem_vezin_cycle1_pass0_", 0), std::string::npos) << f;
  }
  const auto results = Json(dir / "out/cds_original/results.json");
  int sampled = 0;
  for (const auto& inc : results["replicates"][0]["cycles"][0]["vezin_increments"]) {
    if (!(inc["sample_kg"].get<double>() > 0.0)) continue;
    ++sampled;
    const std::string name =
        "dem_vezin_cycle1_pass" + std::to_string(inc["index"].get<int>() + 1) + "_";
    EXPECT_TRUE(std::any_of(frames.begin(), frames.end(), [&](const fs::path& f) {
      return f.filename().string().rfind(name, 0) == 0;
    })) << name;
  }
  EXPECT_GT(sampled, 0);
  const fs::path frame = frames[frames.size() / 2];
  std::istringstream text(cli::Slurp(frame));
  long points = -1, polygons = -1, size = -1;
  std::vector<std::vector<long>> polys;
  for (std::string line; std::getline(text, line);) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    if (word == "POINTS") l >> points;
    if (word == "POLYGONS") {
      l >> polygons >> size;
      for (long k = 0; k < polygons && std::getline(text, line); ++k) {
        std::istringstream p(line);
        long n = 0;
        p >> n;
        std::vector<long> ids(static_cast<std::size_t>(n));
        for (auto& id : ids) p >> id;
        polys.push_back(ids);
      }
    }
  }
  ASSERT_GE(polygons, 8) << frame;
  ASSERT_EQ(static_cast<long>(polys.size()), polygons);
  long total = 0;
  for (const auto& p : polys) {
    EXPECT_GE(p.size(), 3u);
    total += static_cast<long>(p.size()) + 1;
    for (long id : p) EXPECT_TRUE(id >= 0 && id < points) << id;
  }
  EXPECT_EQ(total, size);
  // VTK's own legacy reader (Debian python3-vtk9) reads the same numbers.
  const cli::Outcome py = cli::RunProgram(
      "-c \"from vtkmodules.vtkIOLegacy import vtkPolyDataReader\n"
      "r = vtkPolyDataReader(); r.SetFileName('" +
          frame.string() +
          "'); r.Update(); d = r.GetOutput()\n"
          "print(r.IsFilePolyData(), d.GetNumberOfPoints(), d.GetNumberOfPolys(), "
          "d.GetPointData().GetArray('radius') is not None)\"",
      dir, "/usr/bin/python3");
  ASSERT_EQ(py.status, 0) << py.err;
  EXPECT_EQ(py.out, "1 " + std::to_string(points) + " " + std::to_string(polygons) + " True\n");
}

TEST(CliOutput, CalibrateHelpAndBadArguments) {
  const fs::path dir = cli::TempDir("calibrate");
  const std::string bin = (cli::BuildDir() / "sampleline").string();
  const cli::Outcome help = cli::RunProgram("calibrate --help", dir, bin);
  EXPECT_EQ(help.status, 0) << help.err;
  EXPECT_NE(help.out.find("designed experiment"), std::string::npos) << help.out;
  const cli::Outcome bad = cli::RunProgram("calibrate --factor rolling_scale=0.6:0.2", dir, bin);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("expected NAME=LOW:HIGH with 0 < LOW < HIGH"), std::string::npos)
      << bad.err;
  // The soft law's heap knobs are its own keys: a design of the impulse law's on it is refused.
  const cli::Outcome other_law = cli::RunProgram(
      "calibrate --law hertz_mindlin --factor rolling_scale=0.1:0.9 --out " + dir.string(), dir,
      bin);
  EXPECT_EQ(other_law.status, 2);
  EXPECT_NE(other_law.err.find("--factor rolling_scale: not read by --law hertz_mindlin"),
            std::string::npos)
      << other_law.err;
}

// A tiny design (heaps of 60 particles, about 1 s): its chosen knobs load as a scenario, a
// second start into the same folder is refused without --resume, and with --resume every run
// comes from the journal.
TEST(CliOutput, CalibrateWritesChosenKnobsAndResumesFromItsJournal) {
  const fs::path dir = cli::TempDir("calibrate_resume");
  const std::string bin = (cli::BuildDir() / "sampleline").string();
  const std::string design =
      "calibrate --heap-particles 60 --factor rolling_scale=0.1:0.9 --replicates 1 "
      "--centre-points 1 --verify-seeds 1 --seed 5 --out " +
      (dir / "out").string();
  const cli::Outcome first = cli::RunProgram(design, dir, bin);
  // Exit 1: 60-particle heaps cannot reach the 29 deg target (they have no flank); the run
  // is about the files, not the knobs.
  ASSERT_EQ(first.status, 1) << first.err;
  const cli::Outcome chosen =
      cli::RunProgram("validate " + (dir / "out" / "chosen.yaml").string(), dir, bin);
  EXPECT_EQ(chosen.status, 0) << chosen.out << chosen.err;
  const cli::Outcome again = cli::RunProgram(design, dir, bin);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("pass --resume"), std::string::npos) << again.err;
  const cli::Outcome resumed = cli::RunProgram(design + " --resume", dir, bin);
  EXPECT_EQ(resumed.status, 1) << resumed.err;
  EXPECT_NE(resumed.out.find("holds 4 run(s) of this set-up"), std::string::npos) << resumed.out;
  std::size_t from_journal = 0;
  for (std::size_t at = resumed.out.find("from the journal"); at != std::string::npos;
       at = resumed.out.find("from the journal", at + 1)) {
    ++from_journal;
  }
  EXPECT_EQ(from_journal, 4u) << resumed.out;
}

}  // namespace
