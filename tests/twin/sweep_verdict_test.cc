// Sweeps tell the truth (issue 27 item 4): a point that fails its timing checks or rules is
// marked failing in sweep.csv, sweep.json, the sweep report and the terminal, and the sweep
// exits 1. Before this, the delay sweep below exited 0, its report said "all pass" beside
// the speed rule only and sweep.csv had no timing verdict (issue 27's reproduction).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/twin/cli_util.h"

namespace {

namespace fs = std::filesystem;
namespace cli = sampleline::testing;

// Rows of a CSV without quoted fields (sweep.csv has none), by header name.
std::vector<std::map<std::string, std::string>> ReadCsv(const fs::path& file) {
  std::istringstream in(cli::Slurp(file));
  std::string line;
  std::vector<std::string> head;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (head.empty()) {
      head = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < head.size() && i < cells.size(); ++i) row[head[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// The data the sweep report's page renders (its report-data script).
nlohmann::json ReportData(const fs::path& page) {
  const std::string html = cli::Slurp(page);
  const std::string open = "<script id=\"report-data\" type=\"application/json\">";
  const std::size_t at = html.find(open) + open.size();
  return nlohmann::json::parse(html.substr(at, html.find("</script>", at) - at));
}

// The vezin delay over the range on the geometric model, 1 replicate x 2 cycles. The
// burden's head reaches the vezin 125.36 s after the primary cut (cds_original, the rigid
// stream; each point's results.json: head_s 135.36 for the cut at 10 s): a delay of 130 s
// starts the vezin 4.64 s after the head, so the head check fails in both cycles and the
// vezin, starting late, takes 4 increments (under 7); at 125 s the head still comes 0.36 s
// after the start.
fs::path DelaySweep(const std::string& name) {
  const fs::path dir = cli::TempDir(name);
  fs::copy_file(cli::Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  std::ofstream(dir / "sweep.yaml")
      << "name: delay\nbase: base.yaml\nparameter: vezin.delay_s\nvalues: [100, 118, 125, 130]\n"
         "replicates: 1\nseed: 1\ncycles: 2\npass_model: geometric\n";
  return dir;
}

TEST(SweepVerdict, TheDelaySweepExits1AndMarksItsFailingPointsInEveryOutput) {
  const fs::path dir = DelaySweep("sweep_verdict");
  const cli::Outcome o =
      cli::RunProgram(std::string("sweep sweep.yaml --out out") + cli::kSpeedRuleRelaxed, dir);
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  // Terminal: which point fails and how many checks (the head and the increments of every
  // cycle, and the sampling rule on the fewest increments a cycle took,
  // min_increments_per_primary_taken).
  EXPECT_NE(o.out.find("sweep delay: 1 of 4 points fail: vezin.delay_s 130 s (3 checks)\n"),
            std::string::npos)
      << o.out;
  // 2 of 2 cycles: Clopper-Pearson [ (0.025)^(1/2), 1 ] = [15.81 %, 100 %].
  EXPECT_NE(o.out.find("timing increment_head_after_vezin_start failed 2 of 2 cycles (100 %; 95 % "
                       "interval 15.81-100 %)"),
            std::string::npos)
      << o.out;

  const auto rows = ReadCsv(dir / "out/delay/sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    const bool late = row.at("value") == "130";
    EXPECT_EQ(row.at("verdict"), late ? "fail" : "pass") << row.at("value");
    EXPECT_EQ(row.at("failed_checks"), late ? "3" : "0") << row.at("value");
    EXPECT_EQ(row.at("timing_failed"),
              late ? "increment_head_after_vezin_start 2/2;min_increments_per_primary 2/2" : "");
    EXPECT_EQ(row.at("failed increment_head_after_vezin_start"), late ? "2" : "0");
    EXPECT_EQ(row.at("checked increment_head_after_vezin_start"), "2");
    EXPECT_EQ(row.at("failure_rate increment_head_after_vezin_start"), late ? "1" : "0");
    // 0 of 2: the upper bound 1 - 0.025^(1/2) = 0.8419; 2 of 2: the lower 0.025^(1/2).
    const double bound =
        std::stod(row.at(late ? "failure_rate_low95 increment_head_after_vezin_start"
                              : "failure_rate_high95 increment_head_after_vezin_start"));
    EXPECT_NEAR(bound, late ? 0.158114 : 0.841886, 1e-6);
  }
  // Each point's row says what its own results.json says.
  for (const auto& row : rows) {
    std::ifstream f(dir / ("out/delay/vezin.delay_s=" + row.at("value")) / "results.json");
    EXPECT_EQ(nlohmann::json::parse(f)["verdict"]["overall"], row.at("verdict"));
  }

  std::ifstream sj(dir / "out/delay/sweep.json");
  const nlohmann::json sweep = nlohmann::json::parse(sj);
  EXPECT_EQ(sweep["points_failed"], 1);
  EXPECT_EQ(sweep["points"][3]["verdict"]["overall"], "fail");
  EXPECT_EQ(sweep["points"][3]["verdict"]["failed_checks"][0],
            "timing increment_head_after_vezin_start");
  EXPECT_EQ(sweep["points"][0]["verdict"]["overall"], "pass");

  // The report's data: the failing point carries "fail" (its red badge), the banner's lines
  // are the terminal's.
  const nlohmann::json page = ReportData(dir / "out/delay/report.html");
  EXPECT_EQ(page["failed_points"], 1);
  EXPECT_EQ(page["points"][3]["overall"], "fail");
  EXPECT_EQ(page["points"][2]["overall"], "pass");
  EXPECT_EQ(page["verdict_lines"][0], "1 of 4 points fail: vezin.delay_s 130 s (3 checks)");
}

// The shipped plant fails the 0.6 m/s rule at every point (issue 30): the summary says so
// once, up front, and counts the points by what fails besides it.
TEST(SweepVerdict, ARuleFailingAtEveryPointIsSaidOnceUpFront) {
  const fs::path dir = DelaySweep("sweep_everywhere");
  const cli::Outcome o = cli::RunProgram("sweep sweep.yaml --out out", dir);
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("sweep delay: 4 of 4 points fail\n  at every point: sampling rule "
                       "vezin_speed_at_most_0.6 (no value of vezin.delay_s in the sweep clears "
                       "it)\n  besides it, 1 of 4 points fail: vezin.delay_s 130 s (3 checks)\n"),
            std::string::npos)
      << o.out;
  const auto rows = ReadCsv(dir / "out/delay/sweep.csv");
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("verdict"), "fail");
    // 130 s also takes too few increments (the taken-increments rule).
    EXPECT_EQ(row.at("rules_failed"),
              row.at("value") == "130" ? "vezin_speed_at_most_0.6;min_increments_per_primary_taken"
                                       : "vezin_speed_at_most_0.6");
  }
}

TEST(SweepVerdict, ASweepWhosePointsAllPassExits0) {
  const fs::path dir = cli::TempDir("sweep_all_pass");
  fs::copy_file(cli::Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  std::ofstream(dir / "sweep.yaml")
      << "name: delay\nbase: base.yaml\nparameter: vezin.delay_s\nvalues: [100, 110]\n"
         "replicates: 1\ncycles: 1\npass_model: geometric\n";
  const cli::Outcome o =
      cli::RunProgram(std::string("sweep sweep.yaml --out out") + cli::kSpeedRuleRelaxed, dir);
  EXPECT_EQ(o.status, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("sweep delay: all 2 points pass every timing check and sampling rule"),
            std::string::npos)
      << o.out;
}

// A grid (`by:`): every pair is a point with a folder of its own; its verdict is in every
// output. Belt 2 at 8 cm/s instead of 10 brings the head later, so only 130 s with 10 cm/s
// fails the head check of the four (the head at 125.36 s, above).
TEST(SweepGrid, EveryPairIsAPointAndItsVerdictIsInEveryOutput) {
  const fs::path dir = cli::TempDir("sweep_grid");
  fs::copy_file(cli::Repo() / "scenarios/cds_original.yaml", dir / "base.yaml");
  std::ofstream(dir / "grid.yaml")
      << "name: grid\nbase: base.yaml\nparameter: vezin.delay_s\nvalues: [110, 130]\n"
         "by: {parameter: belts.belt_2.speed_cm_per_s, values: [8, 10]}\n"
         "replicates: 1\ncycles: 1\npass_model: geometric\n";
  const cli::Outcome o =
      cli::RunProgram(std::string("sweep grid.yaml --out out") + cli::kSpeedRuleRelaxed, dir);
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("sweep grid: 1 of 4 points fail: vezin.delay_s 130 s, "
                       "belts.belt_2.speed_cm_per_s 10 cm/s ("),
            std::string::npos)
      << o.out;
  const auto rows = ReadCsv(dir / "out/grid/sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    const std::string folder =
        "vezin.delay_s=" + row.at("value") + ",belts.belt_2.speed_cm_per_s=" + row.at("value_2");
    std::ifstream f(dir / "out/grid" / folder / "results.json");
    ASSERT_TRUE(f) << folder;
    EXPECT_EQ(nlohmann::json::parse(f)["verdict"]["overall"], row.at("verdict")) << folder;
    EXPECT_EQ(row.at("verdict") == "fail", row.at("value") == "130" && row.at("value_2") == "10")
        << folder;
  }
  const nlohmann::json page = ReportData(dir / "out/grid/report.html");
  EXPECT_EQ(page["kind"], "grid");
  EXPECT_EQ(page["points"].size(), 4u);
}

}  // namespace
