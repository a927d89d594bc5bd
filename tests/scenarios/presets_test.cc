// The shipped presets say what the study says.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "scenarios/scenario.h"

namespace sampleline::scenarios {
namespace {

std::filesystem::path Repo() {
  const char* dir = std::getenv("SAMPLELINE_SOURCE_DIR");
  return dir ? dir : ".";
}

TEST(Presets, OriginalIsThePlantAsBuilt) {
  const Scenario s = LoadScenario(Repo() / "scenarios/cds_original.yaml");
  const plant::LineConfig defaults;
  // Every figure in the file is also the built-in default (the defaults are the plant as
  // built), so the file and the code cannot drift apart.
  EXPECT_DOUBLE_EQ(s.line.feed.total_rate_kg_per_s, defaults.feed.total_rate_kg_per_s);
  EXPECT_DOUBLE_EQ(s.line.primary.speed_m_per_s, defaults.primary.speed_m_per_s);
  EXPECT_DOUBLE_EQ(s.line.primary.aperture_m, defaults.primary.aperture_m);
  EXPECT_DOUBLE_EQ(s.line.belts.belt_1.speed_m_per_s, defaults.belts.belt_1.speed_m_per_s);
  EXPECT_DOUBLE_EQ(s.line.belts.belt_2.speed_m_per_s, defaults.belts.belt_2.speed_m_per_s);
  EXPECT_DOUBLE_EQ(s.line.vezin.aperture_m, defaults.vezin.aperture_m);
  EXPECT_DOUBLE_EQ(s.line.vezin.edge_angle_rad, defaults.vezin.edge_angle_rad);
  EXPECT_DOUBLE_EQ(s.line.vezin.cutter_speed_m_per_s, defaults.vezin.cutter_speed_m_per_s);
  ASSERT_EQ(s.line.material.classes.size(), defaults.material.classes.size());
  for (std::size_t i = 0; i < defaults.material.classes.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.line.material.classes[i].diameter_m,
                     defaults.material.classes[i].diameter_m);
    EXPECT_DOUBLE_EQ(s.line.material.classes[i].mass_fraction,
                     defaults.material.classes[i].mass_fraction);
  }
  // The study's figures, in SI.
  EXPECT_DOUBLE_EQ(s.line.feed.total_rate_kg_per_s, 73.0 / 3.6);
  EXPECT_DOUBLE_EQ(s.line.vezin.start_delay_s, 120.0);
  EXPECT_DOUBLE_EQ(s.line.vezin.run_duration_s, 120.0);
  EXPECT_EQ(s.replicates, 3);
}

TEST(Presets, ImprovedChangesExactlyThePlantsThreeSettings) {
  const Scenario o = LoadScenario(Repo() / "scenarios/cds_original.yaml");
  const Scenario i = LoadScenario(Repo() / "scenarios/cds_improved.yaml");
  EXPECT_DOUBLE_EQ(i.line.primary.speed_m_per_s, 0.34);
  EXPECT_DOUBLE_EQ(i.line.belts.belt_1.speed_m_per_s, 0.015);
  EXPECT_DOUBLE_EQ(i.line.feed.total_rate_kg_per_s, 60.0 / 3.6);
  EXPECT_DOUBLE_EQ(i.line.primary.aperture_m, o.line.primary.aperture_m);
  EXPECT_DOUBLE_EQ(i.line.vezin.cutter_speed_m_per_s, o.line.vezin.cutter_speed_m_per_s);
  EXPECT_DOUBLE_EQ(i.line.belts.belt_2.speed_m_per_s, o.line.belts.belt_2.speed_m_per_s);
}

TEST(Presets, StudySweepsHoldTheStudysLevels) {
  const auto sweeps = LoadSweeps(Repo() / "scenarios/study/all.yaml");
  ASSERT_EQ(sweeps.size(), 4u);
  // The study's table, one parameter per column.
  EXPECT_EQ(sweeps[0].parameter, "vezin.aperture_mm");
  EXPECT_EQ(sweeps[0].values, (std::vector<double>{15, 22.5, 30, 45, 60}));
  EXPECT_EQ(sweeps[1].parameter, "vezin.cutter_speed_cm_per_s");
  EXPECT_EQ(sweeps[1].values, (std::vector<double>{45, 60, 75, 90, 105}));
  EXPECT_EQ(sweeps[2].parameter, "vezin.edge_angle_deg");
  EXPECT_EQ(sweeps[2].values, (std::vector<double>{1, 20, 35, 50, 70}));
  EXPECT_EQ(sweeps[3].parameter, "feed.feed_rate_t_per_h");
  EXPECT_EQ(sweeps[3].values, (std::vector<double>{60, 73, 90, 105, 120}));
  int runs = 0;
  for (const auto& s : sweeps) {
    EXPECT_EQ(s.replicates, 3);  // triplicate
    runs += static_cast<int>(s.values.size()) * s.replicates;
    // Every sweep runs on the plant as built (the base is the original preset).
    EXPECT_EQ(s.base.line.name, "cds_original");
  }
  EXPECT_EQ(runs, 60);  // 5 levels x 4 parameters x 3 replicates
}

TEST(Presets, SweepWithABadValueFailsBeforeAnyRun) {
  const auto dir = std::filesystem::temp_directory_path() / "sampleline_sweep_test";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(Repo() / "scenarios/cds_original.yaml", dir / "base.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  {
    std::ofstream f(dir / "bad.yaml");
    f << "name: bad\nbase: base.yaml\nparameter: vezin.aperture_mm\nvalues: [30, -5]\n";
  }
  try {
    LoadSweeps(dir / "bad.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "bad.yaml").string() +
                  ":4:14: vezin.aperture_mm: out of range (value -5; allowed: a number >= 1 "
                  "and <= 1000 (mm))");
  }
}

}  // namespace
}  // namespace sampleline::scenarios
