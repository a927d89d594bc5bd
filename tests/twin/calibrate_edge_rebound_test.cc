// `sampleline calibrate edge-rebound` on a small case (twin/cli/calibrate_edge_rebound.h): the
// particle passes are real particles, a seed gives the same runs bit for bit, and the
// geometric model's side of the fit is the centre-of-gravity rule at f = 0.

#include "twin/cli/calibrate_edge_rebound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "plant_models/config.h"
#include "scenarios/scenario.h"

namespace sampleline::twin {
namespace {

scenarios::Scenario BuiltInPlant() {
  return scenarios::LoadScenarioText("name: t\n", "<test>", {});
}

EdgeReboundOptions Small() {
  EdgeReboundOptions o;
  o.draws = 4;
  o.blocks = 2;
  o.apertures_m = {0.030, 0.060};
  return o;
}

TEST(CalibrateEdgeReboundTest, RunsRealParticlesDeterministicallyAndFitsBothModels) {
  const scenarios::Scenario scenario = BuiltInPlant();
  const EdgeReboundCalibration a = RunEdgeReboundCalibration(scenario, Small());
  const std::size_t classes = scenario.line.material.classes.size();
  ASSERT_EQ(a.runs.size(), 2u);
  const plant::PerClass particle_kg = plant::ClassParticleMasses(scenario.line.material);
  for (const plant::ApertureRuns& r : a.runs) {
    ASSERT_EQ(r.fed_kg.size(), 4u);
    plant::PerClass fed(classes, 0.0), sample(classes, 0.0);
    for (std::size_t i = 0; i < 4; ++i) {
      ASSERT_EQ(r.sample_kg[i].size(), classes);
      for (std::size_t c = 0; c < classes; ++c) {
        fed[c] += r.fed_kg[i][c];
        sample[c] += r.sample_kg[i][c];
        // Real particles (issue 12 item 2): a class's sample is a whole number of particles.
        const double n = r.sample_kg[i][c] / particle_kg[c];
        EXPECT_NEAR(n, std::round(n), 1e-9) << "class " << c;
      }
    }
    // A pass may sample the remainder an earlier one carried, so one draw's sample can
    // exceed its fed; the draws together cannot (the first starts with no remainder).
    for (std::size_t c = 0; c < classes; ++c) EXPECT_LE(sample[c], fed[c]) << "class " << c;
  }
  ASSERT_EQ(a.fit.cells.size(), 2 * classes);
  for (const plant::EdgeReboundCell& cell : a.fit.cells) {
    // At 30 and 60 mm every class is narrower than the opening over the whole stream depth
    // (a(r) >= A > d), so at f = 0 the centre-of-gravity rule takes each class in its
    // proportion: 100 %.
    EXPECT_NEAR(cell.geometric_at_zero_pct, 100.0, 1e-9);
  }
  EXPECT_GE(a.fit.f, 0.0);
  EXPECT_LE(a.fit.f, 1.0);
  EXPECT_LE(a.fit.low, a.fit.f);
  EXPECT_GE(a.fit.high, a.fit.f);
  ASSERT_TRUE(a.blocks.has_value());
  EXPECT_EQ(a.blocks->f.size(), 2u);
  const EdgeReboundCalibration b = RunEdgeReboundCalibration(scenario, Small());
  for (std::size_t k = 0; k < a.runs.size(); ++k) {
    EXPECT_EQ(a.runs[k].sample_kg, b.runs[k].sample_kg);
    EXPECT_EQ(a.runs[k].fed_kg, b.runs[k].fed_kg);
  }
  EXPECT_NE(EdgeReboundMarkdown(a, "t").find("| 60.0 | 15.0 |"), std::string::npos);
}

TEST(CalibrateEdgeReboundTest, RefusesOneDrawANonPositiveApertureAndBlocksTooSmall) {
  const scenarios::Scenario scenario = BuiltInPlant();
  EdgeReboundOptions o = Small();
  o.draws = 1;
  EXPECT_THROW(RunEdgeReboundCalibration(scenario, o), std::invalid_argument);
  o = Small();
  o.apertures_m = {0.0};
  EXPECT_THROW(RunEdgeReboundCalibration(scenario, o), std::invalid_argument);
  o = Small();
  o.blocks = 3;  // 4 draws cannot make 3 blocks of 2
  EXPECT_THROW(RunEdgeReboundCalibration(scenario, o), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::twin
