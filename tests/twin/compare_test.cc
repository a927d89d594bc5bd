// `sampleline compare BASE WHATIF` (issue 27 item 1) on tiny geometric runs (3 replicates x
// 1 cycle, a fluctuating feed and a drawn pile, so that replicates differ): the table and
// compare.json, the exact zero of a what-if equal to its baseline, the common random
// numbers upstream of a vezin-only change, a what-if that fails first, `run --baseline`,
// and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/twin/cli_util.h"

namespace {

namespace fs = std::filesystem;
namespace cli = sampleline::testing;
using nlohmann::json;

// The feed fluctuates (its phase per feeder drawn from the seed) and each replicate draws
// its own pile (overdispersion 1, the default): replicates differ, so the paired
// statistics have a spread to work on.
// The shipped plant's 0.6 m/s rule relaxed (cli_util.h: its vezin meets the stream's outer
// edge at 0.635 m/s), so that the baseline passes and a what-if's failure is its own.
const std::string kTiny =
    "replicates: 3\ncycles: 1\npass_model: geometric\n"
    "feed: {rate_fluctuation_pct: 20, rate_fluctuation_period_s: 700, "
    "composition_drift_pct: 5}\n" +
    std::string(cli::kSpeedRuleRelaxedYaml);

void Write(const fs::path& file, const std::string& text) {
  std::ofstream f(file);
  f << text;
}

json Json(const fs::path& file) {
  std::ifstream f(file);
  return json::parse(f);
}

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

std::string LastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.rfind('\n') + 1);
}

// A folder with base.yaml and whatif.yaml (the base plus `change`).
fs::path Pair(const std::string& name, const std::string& change) {
  const fs::path dir = cli::TempDir(name);
  Write(dir / "base.yaml", "name: base\n" + kTiny);
  Write(dir / "whatif.yaml", "name: whatif\n" + kTiny + change);
  return dir;
}

TEST(Compare, AWhatIfEqualToItsBaselineDiffersByExactlyZero) {
  const fs::path dir = Pair("compare_same", "");
  const cli::Outcome o = cli::RunProgram("compare base.yaml whatif.yaml --out out", dir);
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  EXPECT_EQ(FirstLine(o.out).rfind("Compare: baseline base", 0), 0u) << o.out;
  EXPECT_EQ(LastLine(o.out).rfind("Overall: pass", 0), 0u) << o.out;
  for (const char* row : {"difference, rep. 3", "mean difference", "95% lower limit",
                          "p (two-sided)", "significant at 5 %", "replicates needed"}) {
    EXPECT_NE(o.out.find(row), std::string::npos) << row << "\n" << o.out;
  }
  const json j = Json(dir / "out/compare.json");
  ASSERT_EQ(j["classes"].size(), 5u);  // the default material's five classes
  for (const json& k : j["classes"]) {
    // Common random numbers: the same seeds and streams give the same numbers, so every
    // replicate's difference is 0 exactly (not merely small), and so are the interval's
    // limits; p = 1, not significant, any replicate count resolves 5 points.
    ASSERT_EQ(k["differences"].size(), 3u);
    for (const json& d : k["differences"]) EXPECT_EQ(d.get<double>(), 0.0) << k;
    EXPECT_EQ(k["difference"]["mean"].get<double>(), 0.0);
    EXPECT_EQ(k["difference"]["low"].get<double>(), 0.0);
    EXPECT_EQ(k["difference"]["high"].get<double>(), 0.0);
    EXPECT_EQ(k["difference"]["p_value"].get<double>(), 1.0);
    EXPECT_FALSE(k["difference"]["significant"].get<bool>());
    EXPECT_EQ(k["replicates_needed"]["text"], "any");
    // The runs themselves differ between replicates: the zero is the pairing's, not a
    // run without spread.
    EXPECT_GT(k["base"]["std"].get<double>(), 0.0) << k;
  }
  EXPECT_EQ(j["upstream"]["cycles"], 3);
  EXPECT_EQ(j["upstream"]["primary_identical"], 3);
  EXPECT_EQ(j["upstream"]["pile_identical"], 3);
  EXPECT_TRUE(j["new_failures"].empty());
  EXPECT_EQ(j["overall"], "pass");
  // Each run in its own folder, written by `run`'s writer.
  EXPECT_TRUE(fs::exists(dir / "out/base/results.json"));
  EXPECT_TRUE(fs::exists(dir / "out/whatif/report.html"));
  const std::string page = cli::Slurp(dir / "out/compare.html");
  EXPECT_NE(page.find("\"kind\":\"compare\""), std::string::npos);
}

// Per replicate, the composite extraction of class `j` in a run's results.json.
std::vector<double> Composites(const json& results, std::size_t j) {
  std::vector<double> v;
  for (const json& rep : results["replicates"]) {
    v.push_back(rep["composite_extraction_pct"][j].get<double>());
  }
  return v;
}

TEST(Compare, VezinDelayWhatIfSeesTheSameFeedAndPileAndItsIntervalIsTheTInterval) {
  // The vezin starts 10 s earlier: nothing upstream of it changes. The what-if file's own
  // seed (7) is replaced by the baseline's (1), and the output says so.
  const fs::path dir = Pair("compare_delay", "vezin: {delay_s: 110}\nseed: 7\n");
  const cli::Outcome o = cli::RunProgram("compare base.yaml whatif.yaml --out out", dir);
  ASSERT_LE(o.status, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("Note: whatif.yaml: its seed 7 replaced by the baseline's 1"),
            std::string::npos)
      << o.out;
  const json base = Json(dir / "out/base/results.json");
  const json whatif = Json(dir / "out/whatif/results.json");
  ASSERT_EQ(base["replicates"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const json& cb = base["replicates"][i]["cycles"][0];
    const json& cw = whatif["replicates"][i]["cycles"][0];
    // What the runs record upstream of the vezin, to the bit: the primary increment of
    // every class (the feed's fluctuation and drift at the cut) and the burden's head and
    // tail into the vezin feed (the pile's draw sets the body front).
    EXPECT_EQ(cb["mass_balance"]["class_fed_kg"], cw["mass_balance"]["class_fed_kg"]) << i;
    EXPECT_EQ(cb["timeline"]["primary_cut_s"], cw["timeline"]["primary_cut_s"]) << i;
    EXPECT_EQ(cb["timeline"]["pile_head_s"], cw["timeline"]["pile_head_s"]) << i;
    EXPECT_EQ(cb["timeline"]["pile_tail_s"], cw["timeline"]["pile_tail_s"]) << i;
    // The change took effect downstream: the vezin started 10 s earlier.
    EXPECT_NEAR(cb["timeline"]["vezin_start_s"].get<double>() -
                    cw["timeline"]["vezin_start_s"].get<double>(),
                10.0, 1e-6);
  }
  // Those figures do carry the draws: another replicate (another seed) has another feed
  // and another pile, so matching them is no accident of a fixed input.
  const json& r1 = base["replicates"][0]["cycles"][0];
  const json& r2 = base["replicates"][1]["cycles"][0];
  EXPECT_NE(r1["mass_balance"]["class_fed_kg"], r2["mass_balance"]["class_fed_kg"]);
  EXPECT_NE(r1["timeline"]["pile_head_s"], r2["timeline"]["pile_head_s"]);
  const json j = Json(dir / "out/compare.json");
  EXPECT_EQ(j["upstream"]["primary_identical"], 3);
  EXPECT_EQ(j["upstream"]["pile_identical"], 3);
  // The paired statistics from the two results.json files, computed here: mean and sd of
  // the three differences, half-width t(0.975, 2) s / sqrt(3) with t(0.975, 2) = 4.3027
  // (printed tables: 4.303).
  for (std::size_t k = 0; k < 5; ++k) {
    const std::vector<double> b = Composites(base, k), w = Composites(whatif, k);
    const double d[3] = {w[0] - b[0], w[1] - b[1], w[2] - b[2]};
    const double mean = (d[0] + d[1] + d[2]) / 3.0;
    double squares = 0.0;
    for (const double x : d) squares += (x - mean) * (x - mean);
    const double sd = std::sqrt(squares / 2.0);
    const json& diff = j["classes"][k]["difference"];
    EXPECT_NEAR(diff["mean"].get<double>(), mean, 1e-9) << k;
    EXPECT_NEAR(diff["std"].get<double>(), sd, 1e-9) << k;
    EXPECT_NEAR(diff["half_width"].get<double>(), 4.3027 * sd / std::sqrt(3.0), 1e-4 * sd + 1e-12)
        << k;
    EXPECT_EQ(j["classes"][k]["differences"][1].get<double>(), d[1]) << k;
  }
}

TEST(Compare, AWhatIfThatFailsWhereTheBaselinePassesSaysSoFirst) {
  // The vezin starts 150 s after the cut: the burden has gone by (cli_output_test's late
  // vezin), the cycle takes no increment, and the run fails; the baseline passes.
  const fs::path dir = Pair("compare_late", "vezin: {delay_s: 150}\n");
  const cli::Outcome o = cli::RunProgram("compare base.yaml whatif.yaml --out out", dir);
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  EXPECT_EQ(FirstLine(o.out).rfind("WHAT-IF FAILS WHERE THE BASELINE PASSES: ", 0), 0u) << o.out;
  EXPECT_NE(FirstLine(o.out).find("increments"), std::string::npos) << o.out;
  EXPECT_EQ(LastLine(o.out), "Overall: FAIL: the what-if failed (baseline pass, what-if fail)")
      << o.out;
  const json j = Json(dir / "out/compare.json");
  EXPECT_EQ(j["overall"], "fail");
  ASSERT_FALSE(j["new_failures"].empty());
  EXPECT_EQ(j["headline"], FirstLine(o.out));
  EXPECT_EQ(j["whatif"]["verdict"]["overall"], "fail");
  EXPECT_EQ(j["base"]["verdict"]["overall"], "pass");
  // The timing counts are each run's results.json's, rule by rule: the checks of every
  // cycle of every replicate (each cycle's `checks`: the timing and the overflow checks), by
  // verdict, as results.json's cycle_check_rates counts them (twin/check_rates.h).
  for (const char* side : {"base", "whatif"}) {
    const json results = Json(dir / "out" / side / "results.json");
    int failed = 0;
    ASSERT_EQ(j[side]["timing"].size(), results["cycle_check_rates"]["by_check"].size()) << side;
    for (std::size_t k = 0; k < j[side]["timing"].size(); ++k) {
      const json& mine = j[side]["timing"][k];
      const json& theirs = results["cycle_check_rates"]["by_check"][k];
      for (const char* key : {"rule", "passed", "warned", "failed", "checked"})
        EXPECT_EQ(mine[key], theirs[key]) << side << " " << key;
    }
    for (const json& rule : j[side]["timing"]) {
      int pass = 0, warn = 0, fail = 0;
      for (const json& rep : results["replicates"]) {
        for (const json& cycle : rep["cycles"]) {
          for (const json& check : cycle["checks"]) {
            if (check["rule"] != rule["rule"]) continue;
            const std::string v = check["verdict"];
            (v == "pass" ? pass : v == "warn" ? warn : fail) += 1;
          }
        }
      }
      EXPECT_EQ(rule["passed"], pass) << side << " " << rule;
      EXPECT_EQ(rule["warned"], warn) << side << " " << rule;
      EXPECT_EQ(rule["failed"], fail) << side << " " << rule;
      EXPECT_EQ(rule["checked"], pass + warn + fail) << side << " " << rule;
      failed += fail;
    }
    EXPECT_EQ(j[side]["timing_failed"], failed) << side;
  }
  // Each of the 3 cycles took no increment: the increment-count check failed in each.
  for (const json& rule : j["whatif"]["timing"]) {
    if (rule["rule"] == "min_increments_per_primary") {
      EXPECT_EQ(rule["failed"], 3) << rule;
    }
  }
}

TEST(Compare, OneReplicateIsNotEstimableAndRunBaselineIsTheSameComparison) {
  const fs::path dir = Pair("compare_one", "vezin: {delay_s: 110}\n");
  const cli::Outcome o =
      cli::RunProgram("run whatif.yaml --baseline base.yaml --replicates 1 --out out", dir);
  ASSERT_LE(o.status, 1) << o.out << o.err;
  const json j = Json(dir / "out/base_vs_whatif/compare.json");
  for (const json& k : j["classes"]) {
    // One pair: a difference, but no sd, interval, p or replicates needed (never a number).
    EXPECT_TRUE(k["difference"]["mean"].is_number());
    EXPECT_TRUE(k["difference"]["half_width"].is_null());
    EXPECT_TRUE(k["difference"]["significant"].is_null());
    EXPECT_EQ(k["replicates_needed"]["text"], "not estimable");
    EXPECT_TRUE(k["replicates_needed"]["n"].is_null());
  }
  EXPECT_NE(o.out.find("not estimable"), std::string::npos) << o.out;
}

TEST(Compare, BadInputExits2AndAnotherConfigurationIsNotReplaced) {
  const fs::path dir = Pair("compare_bad", "vezin: {delay_s: 110}\n");
  Write(dir / "coarse.yaml",
        "name: coarse\n" + kTiny +
            "material: {top_size_mm: 20, classes: [{size_mm: 5, mass_fraction_pct: 50}, "
            "{size_mm: 20, mass_fraction_pct: 50}]}\n");
  cli::Outcome o = cli::RunProgram("compare base.yaml coarse.yaml --out out", dir);
  EXPECT_EQ(o.status, 2) << o.out << o.err;
  EXPECT_NE(o.err.find("material.classes"), std::string::npos) << o.err;
  o = cli::RunProgram("compare base.yaml whatif.yaml --resolve 0 --out out", dir);
  EXPECT_EQ(o.status, 2) << o.err;
  o = cli::RunProgram("run whatif.yaml --resolve 3 --out out", dir);  // needs --baseline
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("--baseline"), std::string::npos) << o.err;
  // A comparison into a folder that holds another configuration's runs is refused before
  // anything runs, naming the key that differs.
  ASSERT_LE(cli::RunProgram("compare base.yaml whatif.yaml --out out", dir).status, 1);
  o = cli::RunProgram("compare base.yaml whatif.yaml --set vezin.run_s=100 --out out", dir);
  EXPECT_EQ(o.status, 2) << o.out << o.err;
  EXPECT_NE(o.err.find("vezin.run_s"), std::string::npos) << o.err;
  EXPECT_TRUE(fs::exists(dir / "out/compare.json"));  // the earlier comparison is kept
}

}  // namespace
