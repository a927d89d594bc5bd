// The pile as whole particles around the segregation model's mean (issue 14 item 4):
// determinism per seed, exact class totals, the multinomial's variance at phi = 1 (a test
// with its power stated), and the overdispersion estimator recovering known factors.

#include "plant_models/pile/pile_realisation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "plant_models/pile/pile_shape.h"
#include "plant_models/pile/segregation.h"
#include "tests/plant_models/pile_overdispersion.h"

namespace sampleline::plant {
namespace {

/// The original plant's pile at belt 2's head, as the line carries it (belts.cc; config.h
/// derives the durations: 2.253 kg laid over 3.5 s at 0.03 m/s, belt 1 for 13 s, transfer
/// x 10/3 in 0.5 s, belt 2 for 106 s).
PileCells PlantPile() {
  const LineConfig line;
  const MaterialConfig& mat = line.material;
  PerClass kg;
  for (const SizeClass& c : mat.classes) kg.push_back(2.253 * c.mass_fraction);
  const BurdenShape shape = ShapeBurden(2.253 / mat.bulk_density_kg_per_m3, mat.repose_angle_rad,
                                        0.03, 3.5, 0.30, line.belts.segregation.grid_cells);
  PileSegregation pile(line.belts.segregation, mat);
  pile.Lay(shape.length_m, 0.30, DistributeColumns(shape, kg));
  pile.FormHeap(3.5);
  const double shear = pile.parameters().belt_shear_rate_1_per_s;
  pile.Evolve(13.0, shear);
  pile.Transfer(0.10 / 0.03, 0.5);
  pile.Evolve(106.0, shear);
  PileCells cells(static_cast<std::size_t>(pile.columns()));
  for (int i = 0; i < pile.columns(); ++i) {
    for (int k = 0; k < pile.layers(); ++k) cells[i].push_back(pile.CellMass(i, k));
  }
  return cells;
}

PerClass ClassTotals(const PileCells& f) {
  PerClass out(f.front().front().size(), 0.0);
  for (const auto& column : f) {
    for (const PerClass& cell : column) {
      for (std::size_t j = 0; j < cell.size(); ++j) out[j] += cell[j];
    }
  }
  return out;
}

/// Column sums (the discharge's columns) of a field.
std::vector<PerClass> Columns(const PileCells& f) {
  std::vector<PerClass> out;
  for (const auto& column : f) {
    PerClass sum(column.front().size(), 0.0);
    for (const PerClass& cell : column) {
      for (std::size_t j = 0; j < cell.size(); ++j) sum[j] += cell[j];
    }
    out.push_back(sum);
  }
  return out;
}

const std::vector<double>& Masses() {
  static const std::vector<double> m = ClassParticleMasses(MaterialConfig{});
  return m;
}

const PileCells& Mean() {
  static const PileCells mean = PlantPile();
  return mean;
}

TEST(PileRealisationTest, SameSeedSamePileOtherSeedsDiffer) {
  kernel::RandomEngine a(7), b(7), c(8);
  const PileCells x = RealisePile(Mean(), Masses(), 1.0, a);
  EXPECT_EQ(x, RealisePile(Mean(), Masses(), 1.0, b));
  const PileCells y = RealisePile(Mean(), Masses(), 1.0, c);
  EXPECT_NE(x, y);
  // Zero: no draw, the mean itself bit for bit (every replicate's pile as before).
  kernel::RandomEngine d(9);
  EXPECT_EQ(RealisePile(Mean(), Masses(), 0.0, d), Mean());
}

TEST(PileRealisationTest, EveryClassKeepsTheMeanFieldsMassInWholeParticles) {
  const PerClass mean = ClassTotals(Mean());
  for (double phi : {0.5, 1.0, 3.0, 1e6}) {
    kernel::RandomEngine rng(3);
    const PileCells x = RealisePile(Mean(), Masses(), phi, rng);
    const PerClass total = ClassTotals(x);
    for (std::size_t j = 0; j < mean.size(); ++j) {
      // The last rounding goes into the class's fullest cell: equal to a few ulps of the
      // total (the sum is re-added in another order here).
      EXPECT_NEAR(total[j], mean[j], 4e-16 * mean[j]) << phi << " class " << j;
      for (const auto& column : x) {
        for (const PerClass& cell : column) EXPECT_GE(cell[j], 0.0);
      }
    }
  }
  // At phi = 1 every cell holds whole particles plus its share of the sub-particle
  // remainder R = M - floor(M / m) m: (cell - p R) / m is a whole number.
  kernel::RandomEngine rng(4);
  const PileCells x = RealisePile(Mean(), Masses(), 1.0, rng);
  for (std::size_t j = 0; j < mean.size(); ++j) {
    const double m = Masses()[j];
    const double remainder = mean[j] - std::floor(mean[j] / m) * m;
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (std::size_t k = 0; k < x[i].size(); ++k) {
        const double n = (x[i][k][j] - Mean()[i][k][j] / mean[j] * remainder) / m;
        EXPECT_NEAR(n, std::round(n), 1e-6) << "class " << j << " cell " << i << "," << k;
      }
    }
  }
}

// Pearson's X^2 of one realisation's column counts of class j against the mean field's
// column probabilities p_i (columns with p_i > 0).
struct Pearson {
  double x2 = 0.0;
  double mean = 0.0;      // E[X^2] under Multinomial(N, p): B - 1
  double variance = 0.0;  // Var[X^2]: 2 (B - 1) + (sum 1 / p_i - B^2 - 2 B + 2) / N
};
Pearson ColumnPearson(const std::vector<PerClass>& realised, const std::vector<PerClass>& mean,
                      std::size_t j) {
  const double m = Masses()[j];
  double total = 0.0;
  for (const PerClass& c : mean) total += c[j];
  const double particles = std::floor(total / m);
  const double remainder = total - particles * m;
  Pearson out;
  double b = 0.0;
  double inverse_p = 0.0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    const double p = mean[i][j] / total;
    if (p <= 0.0) continue;
    // Whole particles at phi >= 1; below 1 the count includes the evenly laid share.
    const double n = (realised[i][j] - p * remainder) / m;
    const double e = particles * p;
    out.x2 += (n - e) * (n - e) / e;
    b += 1.0;
    inverse_p += 1.0 / p;
  }
  out.mean = b - 1.0;
  // The exact variance of Pearson's statistic for a multinomial with known p (Haldane
  // 1937; Read & Cressie 1988, eq. 5.5): the toes' sparse columns make the second term
  // large for the coarse classes (class 5: 22 particles over 40 columns).
  out.variance = 2.0 * (b - 1.0) + (inverse_p - b * b - 2.0 * b + 2.0) / particles;
  return out;
}

// The pooled ratio sum X^2 / sum E[X^2] over R realisations and the 5 classes, with its
// standard deviation under phi = 1.
struct Ratio {
  double value = 0.0;
  double sd = 0.0;
};
Ratio ColumnVarianceRatio(double phi, int realisations, std::uint64_t seed) {
  const std::vector<PerClass> mean = Columns(Mean());
  double x2 = 0.0, e = 0.0, var = 0.0;
  kernel::RandomEngine rng(seed);
  for (int r = 0; r < realisations; ++r) {
    const std::vector<PerClass> x = Columns(RealisePile(Mean(), Masses(), phi, rng));
    for (std::size_t j = 0; j < Masses().size(); ++j) {
      const Pearson p = ColumnPearson(x, mean, j);
      x2 += p.x2;
      e += p.mean;
      var += p.variance;
    }
  }
  return {x2 / e, std::sqrt(var) / e};
}

TEST(PileRealisationTest, ColumnCountsHaveTheMultinomialsVarianceAtFactorOne) {
  // 200 realisations of the plant's pile; per class the column counts' Pearson X^2 has
  // mean B - 1 and the exact variance above under Multinomial(N, p). The pooled ratio
  // X^2 / E[X^2] (the variance over the multinomial's, averaged over columns) must be 1
  // within 4 of its standard deviations (false-failure rate 6e-5, normal by the CLT over
  // 1000 terms). Its sd here is 0.0108 (computed from the formula, printed below).
  const Ratio at1 = ColumnVarianceRatio(1.0, 200, 21);
  EXPECT_NEAR(at1.value, 1.0, 4.0 * at1.sd) << "sd " << at1.sd;
  EXPECT_LT(at1.sd, 0.02);
  // Power: a pile 20 % more variable than the multinomial's (phi = 1.2) has the ratio at
  // ~1.2 (its sd ~1.2 x 0.0108), beyond the acceptance band's edge at 1 + 4 sd = 1.043:
  // the test tells them apart with power Phi((0.2 - 0.043) / 0.013) = 1 - 1e-33; against
  // phi = 1.1, Phi((0.1 - 0.043) / 0.0119) = 0.999999.
  // The same statistic on such a pile:
  const Ratio at12 = ColumnVarianceRatio(1.2, 200, 22);
  EXPECT_GT(at12.value, 1.0 + 4.0 * at1.sd);
  EXPECT_NEAR(at12.value, 1.2, 5.0 * 1.2 * at1.sd);
  // Below 1 (packing): round(phi N) particles drawn, the ratio phi.
  const Ratio at05 = ColumnVarianceRatio(0.5, 200, 23);
  EXPECT_NEAR(at05.value, 0.5, 4.0 * 0.5 * at1.sd);
  std::printf("ratio at 1: %.4f (sd %.4f), at 1.2: %.4f, at 0.5: %.4f\n", at1.value, at1.sd,
              at12.value, at05.value);
}

/// Runs of a synthetic configuration: `seeds` draws at `phi` of a field of 8 bins with
/// large counts (50 to 200.3 particles expected per bin and class), so Pearson's
/// chi-square approximation holds.
std::vector<std::vector<PerClass>> SyntheticRuns(double phi, int seeds, std::uint64_t seed) {
  PileCells mean(8);
  for (int b = 0; b < 8; ++b) {
    // Class j more and more concentrated towards the front (bin 0) with size.
    PerClass cell;
    for (std::size_t j = 0; j < 5; ++j) {
      cell.push_back(Masses()[j] * (200.0 * std::exp(-0.05 * static_cast<double>(j * b)) + 0.3));
    }
    mean[static_cast<std::size_t>(b)].push_back(cell);
  }
  kernel::RandomEngine rng(seed);
  std::vector<std::vector<PerClass>> runs;
  for (int s = 0; s < seeds; ++s) runs.push_back(Columns(RealisePile(mean, Masses(), phi, rng)));
  return runs;
}

TEST(PileOverdispersionTest, RecoversTheFactorItWasDrawnWith) {
  // 6 seeds x 8 bins x 5 classes: 5 x 7 x 5 = 175 degrees of freedom; the 95 % interval of
  // X^2 / df spans about +-21 % (chi-square quantiles). Each of the 12 draws (4 factors,
  // 3 data sets each) must hold its factor: the chance that all 12 do is 0.95^12 = 0.54
  // if the intervals are right, so the test asks for at least 10 (binomial: P(<= 9 of 12)
  // = 0.02), and every estimate within 40 % (3.8 sd) of its factor.
  int held = 0;
  for (double phi : {1.0, 1.5, 3.0, 0.6}) {
    for (std::uint64_t seed : {31, 32, 33}) {
      const OverdispersionEstimate e =
          EstimateOverdispersion(SyntheticRuns(phi, 6, seed), Masses());
      EXPECT_EQ(e.degrees_of_freedom, 175);
      EXPECT_EQ(e.classes_used, 5);
      EXPECT_EQ(e.sparse_cells, 0);
      EXPECT_LT(e.lower, e.factor);
      EXPECT_GT(e.upper, e.factor);
      EXPECT_NEAR(e.factor, phi, 0.4 * phi) << seed;
      held += (e.lower <= phi && phi <= e.upper) ? 1 : 0;
    }
  }
  EXPECT_GE(held, 10);
}

TEST(PileOverdispersionTest, RejectsBadInput) {
  const auto runs = SyntheticRuns(1.0, 3, 1);
  EXPECT_THROW(EstimateOverdispersion({runs[0]}, Masses()), std::invalid_argument);
  EXPECT_THROW(EstimateOverdispersion(runs, Masses(), 1.0), std::invalid_argument);
  auto ragged = runs;
  ragged[1].pop_back();
  EXPECT_THROW(EstimateOverdispersion(ragged, Masses()), std::invalid_argument);
  auto negative = runs;
  negative[0][0][0] = -1.0;
  EXPECT_THROW(EstimateOverdispersion(negative, Masses()), std::invalid_argument);
  kernel::RandomEngine rng(1);
  EXPECT_THROW(RealisePile(Mean(), Masses(), -1.0, rng), std::invalid_argument);
  EXPECT_THROW(RealisePile(Mean(), {1.0}, 1.0, rng), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
