// The spread test of `calibrate segregation` (twin/analysis/segregation_fit_plot.h,
// CompareWithSpread): its p-values are calibrated under its null (runs of Poisson particle counts
// around the model) for a dense and a sparse class, and it rejects a model that is off.

#include "twin/analysis/segregation_fit_plot.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace sampleline::twin {
namespace {

// 12 bins, two classes: a dense one (200 particles of 1 g per bin) and a sparse one (0.5
// particles of 10 g per bin, as the coarse classes of the particle runs).
plant::DischargeCurves Model() {
  plant::DischargeCurves m;
  m.bin_s = 0.25;
  m.mass_kg.assign(12, plant::PerClass{0.200, 0.005});
  return m;
}

const plant::PerClass kParticleKg = {0.001, 0.010};

plant::DischargeRuns PoissonRuns(const plant::DischargeCurves& around, std::mt19937_64& rng) {
  plant::DischargeRuns data;
  for (int r = 0; r < 3; ++r) {
    plant::DischargeCurves run = around;
    for (auto& bin : run.mass_kg) {
      for (std::size_t c = 0; c < bin.size(); ++c) {
        bin[c] = kParticleKg[c] *
                 static_cast<double>(std::poisson_distribution<long>(bin[c] / kParticleKg[c])(rng));
      }
    }
    data.seeds.push_back(r);
    data.runs.push_back(run);
  }
  return data;
}

// Under the null, p < 0.05 in about 5 % of data sets: over 100, the count is Binomial(100,
// 0.05) (mean 5); we accept 0-12 (P(X > 12) = 0.002). For the sparse class too, where an F
// distribution's p-values were far too small (docs/segregation.md).
TEST(SpreadComparisonTest, PValuesAreCalibratedUnderTheNull) {
  std::mt19937_64 rng(17);
  int pooled = 0, sparse = 0, dense = 0;
  for (int set = 0; set < 100; ++set) {
    const SpreadComparison s =
        CompareWithSpread(PoissonRuns(Model(), rng), Model(), kParticleKg, 400, set + 1);
    pooled += s.p_value < 0.05;
    dense += s.class_p_value[0] < 0.05;
    sparse += s.class_p_value[1] < 0.05;
  }
  // And not too few: a test whose p-values were all near 1 would also pass the bound above;
  // the three counts (mean 15 together) fall below 3 with probability under 1e-4.
  EXPECT_GE(pooled + dense + sparse, 3);
  std::printf("p < 0.05 in %d (pooled), %d (dense), %d (sparse) of 100 null data sets\n", pooled,
              dense, sparse);
  EXPECT_LE(pooled, 12);
  EXPECT_LE(dense, 12);
  EXPECT_LE(sparse, 12);
}

// A model 10 % low in the dense class's middle six bins (20 particles against the runs'
// Poisson sd of 14 per run, 8 per mean of three): rejected (p at the floor 1 / 401).
TEST(SpreadComparisonTest, RejectsAModelThatIsOff) {
  std::mt19937_64 rng(3);
  const plant::DischargeRuns data = PoissonRuns(Model(), rng);
  plant::DischargeCurves off = Model();
  for (std::size_t b = 3; b < 9; ++b) off.mass_kg[b][0] *= 0.9;
  const SpreadComparison s = CompareWithSpread(data, off, kParticleKg, 400, 1);
  EXPECT_LT(s.class_p_value[0], 0.01) << s.class_variance_ratio[0];
  EXPECT_FALSE(s.WithinSpread());
  const SpreadComparison right = CompareWithSpread(data, Model(), kParticleKg, 400, 1);
  EXPECT_EQ(right.runs, 3);
  EXPECT_EQ(right.cells, 24);
}

}  // namespace
}  // namespace sampleline::twin
