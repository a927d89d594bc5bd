// `sampleline calibrate edge-rebound` on a small case (twin/cli/calibrate_edge_rebound.h): the
// particle passes are real particles, a seed gives the same runs bit for bit, and the
// geometric model's side of the fit is the centre-of-gravity rule at f = 0.

#include "twin/cli/calibrate_edge_rebound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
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
  // The fit is what its definition says (plant_models/fits/edge_rebound_fit.h): chi2 is the
  // sum over the used cells of ((E_particles - E_geometric(f)) / se)^2 at the fitted f, with
  // cells - 1 degrees of freedom and chi2's upper tail as the p-value; no point of the
  // profile lies below it; the profile is inside the 95 % interval exactly where it is
  // within chi2 + 3.841 (the 95 % quantile of chi-square with one degree of freedom).
  double chi2 = 0.0;
  int used = 0;
  for (const plant::EdgeReboundCell& cell : a.fit.cells) {
    if (!cell.used) continue;
    ++used;
    const double r = (cell.particles_pct - cell.geometric_at_fit_pct) / cell.se_pct;
    chi2 += r * r;
  }
  ASSERT_GE(used, 2);
  EXPECT_NEAR(a.fit.chi2, chi2, 1e-9 * std::max(1.0, chi2));
  EXPECT_EQ(a.fit.dof, used - 1);
  const double p =
      boost::math::cdf(boost::math::complement(boost::math::chi_squared(a.fit.dof), a.fit.chi2));
  EXPECT_NEAR(a.fit.p_value, p, 1e-12);
  ASSERT_EQ(a.fit.profile_f.size(), a.fit.profile_chi2.size());
  ASSERT_GT(a.fit.profile_f.size(), 10u);
  const double level = a.fit.chi2 + 3.841458820694124;
  for (std::size_t k = 0; k < a.fit.profile_f.size(); ++k) {
    const double f = a.fit.profile_f[k], c2 = a.fit.profile_chi2[k];
    EXPECT_GE(c2, a.fit.chi2 - 1e-9) << "f " << f;
    // The ends are found by bisection to a small tolerance: test points clear of them.
    if (f < a.fit.low - 1e-3 || f > a.fit.high + 1e-3) {
      EXPECT_GT(c2, level) << "f " << f << " is outside the interval";
    } else if (f > a.fit.low + 1e-3 && f < a.fit.high - 1e-3) {
      EXPECT_LE(c2, level) << "f " << f << " is inside the interval";
    }
  }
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
