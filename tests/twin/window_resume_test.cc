// A window stopped early keeps what finished and resumes (issue 27 item 7; twin/window.h,
// twin/window_folder.h): stopped after its second setting, it returns those two with the
// edges it had not found named; run again on the same folder it takes the two from their
// results.json and ends with the window of a run never stopped; a setting of another
// configuration, or one whose results.json is marked partial, is never taken. The stop is
// requested by code between settings (deterministic); the signals are tested on the program
// (interrupted_run_test.cc). One cycle a setting and a coarse search (four settings) keep it
// cheap.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "scenarios/scenario.h"
#include "tests/twin/cli_util.h"
#include "twin/window.h"
#include "twin/window_folder.h"

namespace sampleline::twin {
namespace {

namespace fs = std::filesystem;

scenarios::Scenario Original() {
  scenarios::Scenario sc = scenarios::LoadScenario("scenarios/cds_original.yaml");
  sc.pass_model = "geometric";
  return sc;
}

// vezin.delay_s over 100-130 s: the closed forms' high edge is 125.36 s (the burden's head,
// docs/window.md), the low one below the range. A 0.6 s tolerance (2 % of the range) and
// one cycle: the centre, 125.36 and 125.96 s at the high edge (the first step out, 0.6 s, is
// already the tolerance), 100 s at the low edge (the range's end); four settings.
WindowOptions Coarse(const fs::path& dir) {
  WindowOptions o;
  o.key = "vezin.delay_s";
  o.range_low = 100;
  o.range_high = 130;
  o.cycles = 1;
  o.grid = 61;
  o.tolerance_of_range = 0.02;
  o.dir = dir;
  return o;
}

TEST(WindowResume, StoppedAfterTwoSettingsItKeepsThemAndARerunFinishesTheSameWindow) {
  const fs::path dir = testing::TempDir("window_resume");
  const scenarios::Scenario sc = Original();
  StopRequest stop;
  WindowOptions o = Coarse(dir / "stopped");
  o.stop = &stop;
  int settings = 0;
  o.on_setting = [&](double) {
    if (++settings == 2) stop.Request(SIGINT);
  };
  const WindowResult stopped = FindWindow(sc, o);
  EXPECT_EQ(stopped.interrupted, "interrupted by SIGINT");
  EXPECT_EQ(stopped.settings.size(), 2u);
  EXPECT_TRUE(stopped.found);  // the centre held
  // --jobs 1 searches the high edge first: it stopped in it, and the low one never began.
  EXPECT_FALSE(stopped.high.complete);
  EXPECT_FALSE(stopped.low.complete);

  WindowOptions again = Coarse(dir / "stopped");
  const WindowResult resumed = FindWindow(sc, again);
  EXPECT_TRUE(resumed.interrupted.empty());
  EXPECT_EQ(resumed.resumed, 2);
  const WindowResult fresh = FindWindow(sc, Coarse(dir / "fresh"));
  ASSERT_EQ(fresh.settings.size(), 4u);
  ASSERT_EQ(resumed.settings.size(), fresh.settings.size());
  for (std::size_t k = 0; k < fresh.settings.size(); ++k) {
    EXPECT_EQ(resumed.settings[k].value, fresh.settings[k].value);
    EXPECT_EQ(resumed.settings[k].holds, fresh.settings[k].holds);
    EXPECT_EQ(resumed.settings[k].worst_check, fresh.settings[k].worst_check);
    EXPECT_EQ(resumed.settings[k].worst_rate, fresh.settings[k].worst_rate);
  }
  for (const auto& [r, f] : {std::pair{&resumed.low, &fresh.low}, {&resumed.high, &fresh.high}}) {
    EXPECT_TRUE(r->complete && f->complete);
    EXPECT_EQ(r->inside, f->inside);
    EXPECT_EQ(r->outside, f->outside);
    EXPECT_EQ(r->at_range_end, f->at_range_end);
    EXPECT_EQ(r->limiting_check, f->limiting_check);
  }
  EXPECT_TRUE(fresh.low.at_range_end);
  EXPECT_FALSE(fresh.high.at_range_end);

  // The same folder asked for two cycles a setting holds settings of another configuration.
  WindowOptions longer = Coarse(dir / "stopped");
  longer.cycles = 2;
  try {
    FindWindow(sc, longer);
    ADD_FAILURE() << "a setting of one cycle was taken for one of two";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("of another configuration (cycles: 1 -> 2)"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(WindowResume, ASettingMarkedPartialIsNotTaken) {
  const fs::path dir = testing::TempDir("window_partial_setting");
  const scenarios::Scenario sc = Original();
  WindowOptions o = Coarse(dir);
  StopRequest stop;
  o.stop = &stop;
  o.on_setting = [&](double) { stop.Request(SIGTERM); };  // after the centre
  ASSERT_EQ(FindWindow(sc, o).settings.size(), 1u);
  fs::path file;
  for (const auto& e : fs::directory_iterator(dir))
    if (fs::exists(e.path() / "results.json")) file = e.path() / "results.json";
  ASSERT_FALSE(file.empty());
  const auto request_of = [&](double value) {
    scenarios::Scenario at = sc;
    scenarios::SetParameter(at, o.key, value, "test");
    const TwinOptions to = WindowRunOptions(o);
    return WindowSettingRequest{RunFingerprintOf(at, to),
                                scenarios::ResolveParameters(ScenarioAsRun(at, to))};
  };
  EXPECT_EQ(FinishedWindowSettings(dir, o.key, request_of).size(), 1u);
  // As a stop in the middle of the setting leaves it (results_json.cc, run_partial.h).
  nlohmann::json j = nlohmann::json::parse(testing::Slurp(file));
  j["partial"] = {{"reason", "interrupted by SIGTERM"}};
  std::ofstream(file) << j.dump();
  EXPECT_TRUE(FinishedWindowSettings(dir, o.key, request_of).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sampleline::twin
