#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "dem/size_spread_pass_model.h"
#include "plant_models/stations/geometric_pass.h"
#include "tests/dem/pass_fixtures.h"

namespace sampleline::dem {
namespace {

TEST(SizeSpreadTest, SubClassesKeepEachClassesMassAndMeanParticleMass) {
  const plant::MaterialConfig m;
  const SizeSpreadConfig spread{0.2, 4};
  const std::vector<SubClass> subs = SplitClasses(m, spread);
  ASSERT_EQ(subs.size(), 4 * m.classes.size());
  for (std::size_t j = 0; j < m.classes.size(); ++j) {
    const double d = m.classes[j].diameter_m;
    double share = 0.0;
    double count = 0.0;  // particles per unit mass of the class, ~ sum w_k / d_k^3
    for (const auto& s : subs) {
      if (s.parent != static_cast<int>(j)) continue;
      share += s.mass_share;
      count += s.mass_share / std::pow(s.diameter_m, 3);
      EXPECT_GE(s.diameter_m, 0.8 * d);
      EXPECT_LE(s.diameter_m, 1.2 * d);
    }
    EXPECT_NEAR(share, 1.0, 1e-12);
    // Uniform by number over [a, b]: mean d^3 = (b^4 - a^4) / (4 (b - a)); the sub-classes
    // hold the class's mass in spheres of that mean mass, so their count is the same.
    const double a = 0.8 * d;
    const double b = 1.2 * d;
    const double mean_d3 = (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));
    EXPECT_NEAR(count * mean_d3, 1.0, 1e-12);
  }
  // No spread: the classes as they are (the study's one size per class).
  const auto none = SplitClasses(m, SizeSpreadConfig{});
  ASSERT_EQ(none.size(), m.classes.size());
  EXPECT_EQ(none[2].diameter_m, m.classes[2].diameter_m);
  EXPECT_THROW(SplitClasses(m, SizeSpreadConfig{1.0, 3}), std::invalid_argument);
  EXPECT_THROW(SplitClasses(m, SizeSpreadConfig{0.1, 0}), std::invalid_argument);
}

TEST(SizeSpreadTest, FoldedPassConservesEachClassesMassExactly) {
  // Any pass model under the wrapper: the geometric one (deterministic, fast) sees 3 x 5
  // sub-classes; folded back, fed = sample + reject + held per parent class, and the fed
  // mass is the parent's flow integral.
  testing::PassSpec spec;
  const plant::CutterPassRequest r = testing::MakePass(spec);
  SizeSpreadPassModel model(std::make_unique<plant::GeometricPassModel>(), {0.15, 3});
  const plant::CutterPassResult out = model.Pass(r);
  ASSERT_EQ(out.fed_kg.size(), r.material.classes.size());
  const double window = r.window_end_s - r.window_start_s;
  for (std::size_t j = 0; j < out.fed_kg.size(); ++j) {
    EXPECT_NEAR(out.fed_kg[j], spec.flow_kg_per_s * r.material.classes[j].mass_fraction * window,
                1e-15);
    EXPECT_NEAR(out.fed_kg[j],
                out.sample_kg[j] + out.reject_kg[j] + out.resting_kg[j] + out.in_flight_kg[j],
                1e-15);
  }
}

}  // namespace
}  // namespace sampleline::dem
