// Issue 30 item 3: the expected particle count of each class in every pass and composite,
// and the unresolved marking of a class whose composite expects fewer than 5 particles
// (plant_models/expected_counts.h), in the statistics, the terminal table, results.json and
// increments.csv.

#include "plant_models/expected_counts.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "plant_models/config.h"
#include "scenarios/scenario.h"
#include "twin/increments_csv.h"
#include "twin/results_json.h"
#include "twin/summary_table.h"
#include "twin/twin.h"

namespace sampleline::twin {
namespace {

namespace fs = std::filesystem;

RunResults RunOriginal(double aperture_mm) {
  scenarios::Scenario sc = scenarios::LoadScenario("scenarios/cds_original.yaml");
  sc.pass_model = "geometric";  // deterministic and fast; the counts are the feed's
  sc.line.cycles = 1;
  sc.replicates = 2;
  scenarios::SetParameter(sc, "vezin.aperture_mm", aperture_mm, "test");
  return RunScenario(sc, TwinOptions{});
}

TEST(ExpectedCounts, The15mmClassIsUnresolvedAtOneTopSize) {
  // A = 1 D = 15 mm at the inner edge: the sector is 2 asin(15 / 194.2) = 8.86 deg, 2.46 %
  // of a turn. A cycle's lot holds 5 % of 2.25 kg of 15 mm spheres (5.0 g each): 22.5
  // particles, so the composite expects about 0.5 of one (issue 30: "about 0.4"), under 5.
  const RunResults r = RunOriginal(15.0);
  ASSERT_EQ(r.class_stats.size(), 5u);
  const ClassStats& coarse = r.class_stats[4];
  EXPECT_TRUE(coarse.unresolved);
  EXPECT_GT(coarse.expected_count, 0.2);
  EXPECT_LT(coarse.expected_count, 1.0);
  // Cycles a replicate (and replicates pooled) that would expect 5: ceil(5 / count).
  EXPECT_EQ(coarse.cycles_to_resolve, plant::UnitsToResolve(coarse.expected_count_per_cycle));
  EXPECT_GE(coarse.cycles_to_resolve, 6u);
  // The fines: 25 % of 2.25 kg in 2.5 mm spheres (23 mg each) is about 24 000 particles, so
  // even 2.46 % of them is hundreds: resolved.
  EXPECT_FALSE(r.class_stats[0].unresolved);
  EXPECT_GT(r.class_stats[0].expected_count, 100.0);
  // The terminal table marks it and says what would resolve it.
  std::ostringstream table;
  PrintSummaryTable(r, table);
  EXPECT_NE(table.str().find("? unresolved: 15 mm expects"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("cycles a replicate (--cycles)"), std::string::npos);
  EXPECT_EQ(table.str().find("? unresolved: 2.5 mm"), std::string::npos) << table.str();
}

TEST(ExpectedCounts, EveryOutputCarriesThem) {
  // At the shipped 60 mm (4 D) the 15 mm class expects about 4 x as many particles as at
  // 1 D, still a few: the composite's count is the sum of its passes' counts.
  const RunResults r = RunOriginal(60.0);
  const fs::path dir = fs::temp_directory_path() / "expected_counts_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteResultsJson(r, dir / "results.json");
  WriteIncrementsCsv(r, dir / "increments.csv");
  std::ifstream in(dir / "results.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& cycle = j.at("replicates").at(0).at("cycles").at(0);
  double sum = 0.0;
  for (const auto& inc : cycle.at("vezin_increments"))
    sum += inc.at("class_expected_count").at(4).get<double>();
  EXPECT_NEAR(cycle.at("composite").at("class_expected_count").at(4).get<double>(), sum,
              1e-9 * sum);
  EXPECT_EQ(j.at("expected_counts").size(), 5u);
  EXPECT_EQ(j.at("expected_counts").at(4).at("threshold").get<double>(), 5.0);
  std::ifstream csv(dir / "increments.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",expected_count 15 mm"), std::string::npos) << header;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sampleline::twin
