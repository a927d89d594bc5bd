// `sampleline window` (issue 27 item 3) on vezin.delay_s for the shipped original plant: the
// edges it simulates agree with the timing geometry's closed forms (plant::PredictCycle: the
// burden's head and tail into the vezin feed from the belts' lengths and speeds) within one
// vezin turn (an increment's worth of the pile passing: one cycle's pile variability in the
// count of increments), each edge names the check that limits it, and the speed rule that
// fails whatever the delay is reported up front.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "plant_models/checks/checks.h"
#include "scenarios/scenario.h"
#include "tests/twin/cli_util.h"

namespace {

namespace fs = std::filesystem;
namespace cli = sampleline::testing;

nlohmann::json WindowJson(const fs::path& dir) {
  std::ifstream f(dir / "out/cds_original_window_vezin.delay_s/window.json");
  return nlohmann::json::parse(f);
}

TEST(Window, VezinDelayEdgesAgreeWithTheClosedFormsAndNameTheirChecks) {
  const fs::path scenario = cli::Repo() / "scenarios/cds_original.yaml";
  const auto sc = sampleline::scenarios::LoadScenario(scenario);
  const auto prediction = sampleline::plant::PredictCycle(sc.line);
  // The closed forms: the head check holds while the vezin starts before the head, the tail
  // check while it stops after the tail.
  const double high = prediction.head_after_cut_s;
  const double low = prediction.tail_after_cut_s - sc.line.vezin.run_duration_s;
  const double turn_s = prediction.turn_s;

  const fs::path dir = cli::TempDir("window");
  const cli::Outcome o = cli::RunProgram(
      "window '" + scenario.string() + "' --key vezin.delay_s --range 0:200 --cycles 4 --out out",
      dir);
  // Exit 1: the speed rule fails at every delay (issue 30).
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("no value of vezin.delay_s in 0-200 s clears sampling rule "
                       "vezin_speed_at_most_0.6: it does not depend on it"),
            std::string::npos)
      << o.out;
  const nlohmann::json w = WindowJson(dir);
  EXPECT_EQ(w["independent"].size(), 1u);
  EXPECT_TRUE(w["independent"][0]["constant"].get<bool>());
  ASSERT_TRUE(w["window_found"].get<bool>()) << o.out;
  // The bracket is the closed forms' (to the bisection's bit).
  EXPECT_NEAR(w["high"]["predicted"].get<double>(), high, 1e-6);
  EXPECT_NEAR(w["low"]["predicted"].get<double>(), low, 1e-6);
  EXPECT_EQ(w["high"]["predicted_check"], "timing increment_head_after_vezin_start");
  EXPECT_EQ(w["low"]["predicted_check"], "timing increment_tail_before_vezin_stop");
  // The simulated edges: within one vezin turn of the closed forms, the last holding and the
  // first failing setting on either side of the edge, each limited by a timing check.
  for (const char* edge : {"low", "high"}) {
    const auto& e = w[edge];
    EXPECT_FALSE(e["at_range_end"].get<bool>()) << edge;
    EXPECT_NEAR(e["inside"].get<double>(), e["predicted"].get<double>(), turn_s) << edge;
    EXPECT_NEAR(e["outside"].get<double>(), e["predicted"].get<double>(), turn_s) << edge;
    // The bisection's tolerance: 1e-4 of the 200 s range.
    EXPECT_LE(std::abs(e["outside"].get<double>() - e["inside"].get<double>()), 0.02 + 1e-9);
    EXPECT_EQ(e["limiting_check"].get<std::string>().rfind("timing ", 0), 0u) << edge;
  }
  EXPECT_LT(w["low"]["inside"].get<double>(), w["high"]["inside"].get<double>());
  // Every simulated setting inside holds, every one outside fails.
  for (const auto& p : w["points"]) {
    const double v = p["value"].get<double>();
    const bool in = v >= w["low"]["inside"].get<double>() && v <= w["high"]["inside"].get<double>();
    EXPECT_EQ(p["overall"], in ? "pass" : "fail") << v;
  }
  EXPECT_TRUE(fs::exists(dir / "out/cds_original_window_vezin.delay_s/report.html"));
}

TEST(Window, WithTheSpeedRuleRelaxedAWindowExits0) {
  const fs::path dir = cli::TempDir("window_relaxed");
  const cli::Outcome o =
      cli::RunProgram("window '" + (cli::Repo() / "scenarios/cds_original.yaml").string() +
                          "' --key vezin.delay_s --cycles 4" + cli::kSpeedRuleRelaxed,
                      dir);
  EXPECT_EQ(o.status, 0) << o.out << o.err;
  // The default range, half to twice the 120 s delay: 60 s is inside the window.
  EXPECT_NE(o.out.find("simulated: from 60 s (holds to the range's end)"), std::string::npos)
      << o.out;
}

// No silent overwrite (issue 27 item 8): a window of another request refuses the folder
// (exit 2) and names the way out; the same request runs again; --force replaces it.
TEST(Window, AnotherRequestRefusesTheFolderUnlessForced) {
  const fs::path dir = cli::TempDir("window_folder");
  const std::string run = "window '" + (cli::Repo() / "scenarios/cds_original.yaml").string() +
                          "' --key vezin.delay_s --range 100:130 --out out --cycles ";
  ASSERT_EQ(cli::RunProgram(run + "2", dir).status, 1);
  EXPECT_EQ(cli::RunProgram(run + "2", dir).status, 1);  // the same request
  const cli::Outcome other = cli::RunProgram(run + "3", dir);
  EXPECT_EQ(other.status, 2) << other.out << other.err;
  EXPECT_NE(other.err.find("holds the window of another configuration or search"),
            std::string::npos)
      << other.err;
  EXPECT_NE(other.err.find("add --force to replace it"), std::string::npos) << other.err;
  EXPECT_EQ(cli::RunProgram(run + "3 --force", dir).status, 1);
  EXPECT_EQ(WindowJson(dir)["cycles"], 3);
}

TEST(Window, BadInputExits2AndSaysWhatIsAllowed) {
  const fs::path dir = cli::TempDir("window_bad");
  const std::string scenario = "'" + (cli::Repo() / "scenarios/cds_original.yaml").string() + "'";
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"--key vezin.delay", "did you mean 'vezin.delay_s'?"},
           {"--key name", "not a numeric scenario parameter"},
           {"--key vezin.delay_s --range 130:100", "--range: the range is empty"},
           {"--key vezin.delay_s --range 1,2", "--range: expected A:B"}}) {
    const cli::Outcome o = cli::RunProgram("window " + scenario + " " + args, dir);
    EXPECT_EQ(o.status, 2) << args << "\n" << o.out << o.err;
    EXPECT_NE(o.err.find(says), std::string::npos) << args << "\n" << o.err;
  }
}

}  // namespace
