// The run budget (twin/run_budget.h, docs/reliability.md): issue 17 item 5's scenarios are
// refused before any work with the keys that cause them, the shipped scenarios pass, the
// estimate bounds what a real run does, and the run-time caps stop a run cleanly.

#include "twin/run_budget.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "messaging/log_file.h"
#include "twin/twin.h"

namespace sampleline::twin {
namespace {

namespace fs = std::filesystem;

fs::path Repo() { return std::getenv("SAMPLELINE_SOURCE_DIR"); }
fs::path Regression(const std::string& name) {
  return Repo() / "tests/fuzz/regressions/scenario_loader" / name;
}

// A scratch folder of this process, removed with everything in it at the end of scope.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("sampleline_budget_" + name + "_" + std::to_string(getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& part) const { return path_ / part; }

 private:
  fs::path path_;
};

// How `file` is refused: by the loader (its ranges) or by the budget.
struct Refused {
  bool by_loader = false;
  std::string key, what, value;
};
Refused Refusal(const fs::path& file, const RunCaps& caps = {}) {
  scenarios::Scenario sc;
  try {
    sc = scenarios::LoadScenario(file);
  } catch (const scenarios::ScenarioError& e) {
    return {true, e.key(), e.what(), e.value()};
  }
  try {
    CheckRunBudget(sc, caps);
  } catch (const scenarios::ScenarioError& e) {
    return {false, e.key(), e.what(), e.value()};
  }
  ADD_FAILURE() << file << " was not refused";
  return {};
}

struct Reproducer {
  const char* file;
  const char* key;   // a key the refusal must name
  const char* flag;  // the cap it passes, when the budget refuses it
};

std::string ParamName(const ::testing::TestParamInfo<Reproducer>& info) {
  std::string name = fs::path(info.param.file).stem().string();
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

class Item5 : public ::testing::TestWithParam<Reproducer> {};

// Issue 17 item 5: each ran without end (or wrote GB of log); each is refused with exit 2
// (ScenarioError) at validate and run, naming the key: by the schema's ranges now, and by
// the budget where a range lets it through.
TEST_P(Item5, RefusedBeforeRunningNamingTheKey) {
  const Reproducer& r = GetParam();
  const Refused e = Refusal(Regression(r.file));
  EXPECT_NE(e.key.find(r.key), std::string::npos) << e.what;
  if (!e.by_loader) {
    EXPECT_NE(e.what.find(r.flag), std::string::npos) << e.what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Reproducers, Item5,
    ::testing::Values(
        Reproducer{"item5_first_cut_1e9.yaml", "primary.first_cut_s", "--max-events"},
        Reproducer{"item5_state_sample_period_1e-300.yaml", "state_sample_period_s",
                   "--max-events"},
        Reproducer{"item5_grid_cells_2000.yaml", "belts.segregation.grid_cells", "--max-ode-work"},
        Reproducer{"item5_belt_shear_rate_10000.yaml", "belts.segregation.belt_shear_rate_1_per_s",
                   "--max-ode-work"},
        Reproducer{"item5_vezin_run_1e9.yaml", "vezin.run_s", "--max-events"},
        Reproducer{"item5_drag_1e6.yaml", "vezin.rotor.drag_n_m_s", "--max-ode-work"},
        Reproducer{"item5_belt_1_speed_1e-9.yaml", "belts.belt_1.speed_cm_per_s", "--max-events"},
        Reproducer{"item5_belt_2_speed_1e-9.yaml", "belts.belt_2.speed_cm_per_s", "--max-events"}),
    ParamName);

class InRange : public ::testing::TestWithParam<Reproducer> {};

// Values inside the schema's ranges whose combination is still too much: the budget
// refuses them at the default caps (as docs/reliability.md says), naming the key and the
// cap. Three of them were checked under lowered caps after b2adec0 raised --max-ode-work
// 30-fold and left state samples out of runs only logged, so the test passed while
// `validate` let them through (issue 33 finding 7); they are now sized for the defaults.
TEST_P(InRange, RefusedByTheBudget) {
  const Reproducer& r = GetParam();
  const Refused e = Refusal(Regression(r.file));
  EXPECT_FALSE(e.by_loader) << e.what;
  EXPECT_NE(e.key.find(r.key), std::string::npos) << e.what;
  EXPECT_NE(e.what.find(r.flag), std::string::npos) << e.what;
  EXPECT_NE(e.value.find("estimate"), std::string::npos) << e.what;
}

INSTANTIATE_TEST_SUITE_P(
    Budget, InRange,
    ::testing::Values(
        Reproducer{"budget_cycles_10000_day_interval.yaml", "primary.cut_interval_s",
                   "--max-events"},
        Reproducer{"budget_first_cut_day_sample_1ms.yaml", "state_sample_period_s", "--max-events"},
        Reproducer{"budget_rotor_stiff_100_cycles.yaml", "vezin.rotor.drag_n_m_s",
                   "--max-ode-work"},
        Reproducer{"budget_pile_fine_grid_100_cycles.yaml", "belts.segregation.grid_cells",
                   "--max-ode-work"},
        Reproducer{"budget_replicates_1000_state_samples.yaml", "replicates", "--max-log-mb"},
        Reproducer{"budget_vezin_run_day.yaml", "vezin.run_s", "--max-events"}),
    ParamName);

// The budget holds whatever the ranges are: item 5's values set straight into the
// configuration (past the schema) are refused by it.
TEST(RunBudget, HoldsPastTheSchemaRanges) {
  const scenarios::Scenario base = scenarios::LoadScenario(Repo() / "scenarios/cds_original.yaml");
  const std::vector<std::pair<const char*, std::function<void(plant::LineConfig&)>>> cases = {
      {"primary.first_cut_s", [](auto& c) { c.primary.first_cut_s = 1e9; }},
      {"state_sample_period_s", [](auto& c) { c.state_sample_period_s = 1e-300; }},
      // One cycle of it is now about 2 minutes (docs/performance.md): ten are refused.
      {"belts.segregation.grid_cells",
       [](auto& c) {
         c.belts.segregation.grid_cells = 2000;
         c.cycles = 10;
       }},
      {"belts.segregation.belt_shear_rate_1_per_s",
       [](auto& c) { c.belts.segregation.belt_shear_rate_1_per_s = 1e4; }},
      {"vezin.run_s", [](auto& c) { c.vezin.run_duration_s = 1e9; }},
      {"vezin.rotor.drag_n_m_s", [](auto& c) { c.vezin.rotor_drag_n_m_s = 1e6; }},
      {"belts.belt_1.speed_cm_per_s", [](auto& c) { c.belts.belt_1.speed_m_per_s = 1e-11; }},
      {"belts.belt_2.speed_cm_per_s", [](auto& c) { c.belts.belt_2.speed_m_per_s = 1e-11; }},
  };
  for (const auto& [key, set] : cases) {
    scenarios::Scenario sc = base;
    sc.state_samples = "on";  // state samples count (a run that is only logged has none)
    set(sc.line);
    try {
      CheckRunBudget(sc, {});
      ADD_FAILURE() << key << " was not refused";
    } catch (const scenarios::ScenarioError& e) {
      EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
    }
  }
}

TEST(RunBudget, ShippedScenariosAndStudiesPass) {
  for (const char* f : {"scenarios/cds_original.yaml", "scenarios/cds_improved.yaml"}) {
    EXPECT_NO_THROW(CheckRunBudget(scenarios::LoadScenario(Repo() / f), {})) << f;
  }
  for (const auto& entry : fs::directory_iterator(Repo() / "scenarios/study")) {
    for (const auto& spec : scenarios::LoadSweeps(entry.path())) {
      EXPECT_NO_THROW(CheckSweepBudget(spec, {})) << entry.path();
    }
  }
}

TEST(RunBudget, SweepPointsAreChecked) {
  // tests/fuzz/regressions/sweep_loader/budget_sweep_cycles_10000.yaml, with its base found
  // here: 10 000 cycles of 600 s, 6e6 s simulated, 1.8e8 events over its 3 replicates.
  const ScratchDir dir("sweep");
  {
    std::ofstream out(dir / "sweep.yaml");
    out << "name: s\nbase: " << (Repo() / "scenarios/cds_original.yaml").string()
        << "\nparameter: cycles\nvalues: [1, 10000]\n";
  }
  const auto specs = scenarios::LoadSweeps(dir / "sweep.yaml");
  ASSERT_EQ(specs.size(), 1u);
  try {
    CheckSweepBudget(specs[0], {});
    FAIL() << "the point cycles = 10000 was not refused";
  } catch (const scenarios::ScenarioError& e) {
    EXPECT_NE(e.key().find("cycles"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-events"), std::string::npos) << e.what();
  }
}

TEST(RunBudget, CapsAreConfigurable) {
  // cds_original is far inside the defaults and refused by caps below its estimate.
  const scenarios::Scenario sc = scenarios::LoadScenario(Repo() / "scenarios/cds_original.yaml");
  const RunEstimate est = EstimateRun(sc, {});
  RunCaps caps;
  caps.max_events = est.events.value / 2;
  EXPECT_THROW(CheckRunBudget(sc, caps), scenarios::ScenarioError);
  caps = {};
  caps.max_log_bytes = est.log_bytes.value / 2;
  EXPECT_THROW(CheckRunBudget(sc, caps), scenarios::ScenarioError);
  caps = {};
  caps.max_ode_work = est.ode_work.value / 2;
  EXPECT_THROW(CheckRunBudget(sc, caps), scenarios::ScenarioError);
  // Without a log (a sweep), the log cap does not apply.
  caps = {};
  caps.max_log_bytes = 1;
  caps.logging = false;
  EXPECT_NO_THROW(CheckRunBudget(sc, caps));
}

// The estimate is an upper bound of the events and log bytes of a real run, and not a
// loose one: within a factor 3 of the measured figures. Its terms are the scheduled events
// and the publisher's messages over the line's horizon (620 s for cds_original: the last
// cut, the vezin window, the sensor timeout, the reject return and a 300 s margin); the run
// itself ends at 252 s, when its one cycle is complete.
TEST(RunBudget, EstimateBoundsARealRun) {
  scenarios::Scenario sc = scenarios::LoadScenario(Repo() / "scenarios/cds_original.yaml");
  sc.replicates = 1;
  const RunEstimate est = EstimateRun(sc, {});
  const ScratchDir dir("bounds");
  TwinOptions options;
  options.log_dir = dir.path();
  const RunResults r = RunScenario(sc, options);
  ASSERT_EQ(r.replicates.size(), 1u);
  const auto& rep = r.replicates[0];
  ASSERT_TRUE(rep.error.empty()) << rep.error;
  const double events = static_cast<double>(rep.line.stats.events_dispatched);
  const double bytes = static_cast<double>(fs::file_size(rep.log_file));
  EXPECT_LE(events, est.events.value);
  EXPECT_GE(events, est.events.value / 3);
  EXPECT_LE(bytes, est.log_bytes.value);
  EXPECT_GE(bytes, est.log_bytes.value / 3);
  EXPECT_LE(rep.line.stats.end_time.seconds(), est.simulated_s);
}

// --max-log-mb at run time: the replicate stops at the cap, says so, and the log holds
// every event before it (readable, under the cap).
TEST(RunBudget, LogCapStopsTheRunAndKeepsTheLog) {
  scenarios::Scenario sc = scenarios::LoadScenario(Repo() / "scenarios/cds_original.yaml");
  sc.replicates = 2;
  sc.state_samples = "on";  // the 1.3 MB below; a run only logged leaves them out
  const ScratchDir dir("logcap");
  TwinOptions options;
  options.log_dir = dir.path();
  options.max_log_bytes = 200000;  // cds_original writes 1.3 MB per replicate
  const RunResults r = RunScenario(sc, options);
  ASSERT_EQ(r.replicates.size(), 2u);
  double total = 0.0;
  for (const auto& rep : r.replicates) {
    EXPECT_NE(rep.error.find("--max-log-mb"), std::string::npos) << rep.error;
    EXPECT_NE(rep.error.find("simulation stopped at"), std::string::npos) << rep.error;
    total += static_cast<double>(fs::file_size(rep.log_file));
    const auto records = messaging::ReadAllRecords(rep.log_file);
    if (rep.index == 0) {
      EXPECT_GT(records.size(), 100u);
    }
  }
  EXPECT_LE(total, options.max_log_bytes);  // the cap holds over both replicates
  EXPECT_LT(r.replicates[0].line.stats.end_time.seconds(), 100.0);
}

// --max-events at run time: the backstop for what the estimate cannot see.
TEST(RunBudget, EventCapStopsTheRun) {
  scenarios::Scenario sc = scenarios::LoadScenario(Repo() / "scenarios/cds_original.yaml");
  sc.replicates = 1;
  TwinOptions options;
  options.max_events = 1000;  // cds_original dispatches about 7000
  const RunResults r = RunScenario(sc, options);
  ASSERT_EQ(r.replicates.size(), 1u);
  EXPECT_NE(r.replicates[0].error.find("--max-events"), std::string::npos) << r.replicates[0].error;
  EXPECT_LT(r.replicates[0].line.stats.end_time.seconds(), 200.0);
}

TEST(RunBudget, FreeDiskIsChecked) {
  RunEstimate est;
  est.log_bytes.value = 1e18;  // more than any disk
  RunCaps caps;
  caps.max_log_bytes = 1e18;
  try {
    CheckFreeDisk(fs::temp_directory_path(), est, caps);
    FAIL() << "not refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("free disk space"), std::string::npos) << e.what();
  }
  est.log_bytes.value = 1e3;
  EXPECT_NO_THROW(CheckFreeDisk(fs::temp_directory_path(), est, caps));
}

// Every budget reproducer, as a user meets it: `validate` at the default caps exits 2 and
// says which cap (a new reproducer is held by this test without being listed).
TEST(RunBudget, ValidateRefusesEveryBudgetReproducer) {
  const fs::path bin = fs::path(std::getenv("SAMPLELINE_BINARY_DIR")) / "sampleline";
  const ScratchDir dir("reproducers");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(Regression(""))) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("budget_", 0) != 0) continue;
    ++files;
    const fs::path said = dir / (name + ".txt");
    const int status = std::system(
        (bin.string() + " validate " + entry.path().string() + " >" + said.string() + " 2>&1")
            .c_str());
    ASSERT_TRUE(WIFEXITED(status)) << name;
    EXPECT_EQ(WEXITSTATUS(status), 2) << name;
    std::stringstream read;
    read << std::ifstream(said).rdbuf();
    const std::string text = read.str();
    EXPECT_NE(text.find("run budget exceeded"), std::string::npos) << name << ": " << text;
    EXPECT_NE(text.find("(--max-"), std::string::npos) << name << ": " << text;
  }
  EXPECT_EQ(files, 6);  // the six of docs/reliability.md's table
}

// The command line: validate and run refuse with exit 2 and write nothing.
TEST(RunBudget, CommandLineRefusesWithExit2) {
  const fs::path bin = fs::path(std::getenv("SAMPLELINE_BINARY_DIR")) / "sampleline";
  const ScratchDir dir("cli");
  const std::string file = Regression("budget_first_cut_day_sample_1ms.yaml").string();
  for (const std::string& command :
       {bin.string() + " validate " + file,
        bin.string() + " run " + file + " --out " + (dir / "out").string()}) {
    const int status = std::system((command + " >/dev/null 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(status)) << command;
    EXPECT_EQ(WEXITSTATUS(status), 2) << command;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  // Raised caps let it through validate (2.6e8 events, 1.3e5 MB of log estimated for its 3
  // replicates).
  const int status = std::system(
      (bin.string() + " validate " + file + " --max-events 1e9 --max-log-mb 1e6 >/dev/null 2>&1")
          .c_str());
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace sampleline::twin
