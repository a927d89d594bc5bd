// The transfer's landing spread (plant_models/pile/segregation_landing.h) and its measurement
// (plant_models/fits/landing_kernel_fit.h): docs/segregation.md, "The transfer's landing spread".

#include "plant_models/pile/segregation_landing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "plant_models/fits/landing_kernel_fit.h"
#include "plant_models/fits/segregation_trip.h"
#include "plant_models/pile/pile_shape.h"
#include "plant_models/pile/segregation.h"

namespace sampleline::plant {
namespace {

// The plant's five classes (config.h defaults): 2.5, 6.3, 10, 13.3, 15 mm.
std::vector<double> Diameters() {
  std::vector<double> d;
  for (const SizeClass& c : MaterialConfig{}.classes) d.push_back(c.diameter_m);
  return d;
}

struct Moments {
  double mass = 0.0, mean = 0.0, variance = 0.0;
};

// Mass, mean and variance of one class over equal columns (column centres), in the pile
// coordinate x from the landed front.
Moments ClassMoments(const std::vector<PerClass>& columns, double column_m, std::size_t c) {
  Moments m;
  for (std::size_t i = 0; i < columns.size(); ++i) m.mass += columns[i][c];
  for (std::size_t i = 0; i < columns.size(); ++i) {
    m.mean += columns[i][c] * (static_cast<double>(i) + 0.5) * column_m / m.mass;
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const double x = (static_cast<double>(i) + 0.5) * column_m - m.mean;
    m.variance += columns[i][c] * x * x / m.mass;
  }
  return m;
}

TEST(LandingSpreadTest, AZeroKernelIsTheRigidStream) {
  const std::vector<PerClass> columns = {{1, 2, 3, 4, 5}, {0, 1, 0, 1, 0}, {5, 4, 3, 2, 1}};
  const LandedPile landed = LandColumns(columns, 0.3, Diameters(), 0.0079, {});
  EXPECT_EQ(landed.front_advance_m, 0.0);
  EXPECT_EQ(landed.length_m, 0.3);
  // Each column's mass stays home, to round-off (the overlap of a column with its
  // neighbours is a difference of equal lengths).
  for (std::size_t i = 0; i < columns.size(); ++i)
    for (std::size_t c = 0; c < 5; ++c) EXPECT_NEAR(landed.columns[i][c], columns[i][c], 1e-14);
  EXPECT_FALSE(LandingKernel{}.Active());
}

TEST(LandingSpreadTest, AShiftMovesEveryColumnRigidly) {
  // Only a shift, towards the head, of half the pile (0.15 m): the landed pile is 0.45 m
  // long, its front 0.15 m ahead, in three columns of 0.15 m.
  const std::vector<PerClass> columns = {{1, 0, 0, 0, 0}, {0, 2, 0, 0, 0}, {0, 0, 3, 0, 0}};
  LandingKernel k;
  k.shift_m = 0.3 / 2.0;
  const LandedPile landed = LandColumns(columns, 0.3, Diameters(), 0.0079, k);
  EXPECT_DOUBLE_EQ(landed.front_advance_m, 0.15);
  EXPECT_DOUBLE_EQ(landed.length_m, 0.45);
  // The source columns [0.15, 0.25], [0.25, 0.35], [0.35, 0.45] of the landed frame moved
  // 0.15 ahead: [0, 0.1], [0.1, 0.2], [0.2, 0.3]; the landed columns are [0, 0.15], ...
  // so column 0's mass lands in landed column 0, column 1's is split 1/2 : 1/2 between
  // landed columns 0 and 1, column 2's lands in column 1.
  EXPECT_DOUBLE_EQ(landed.columns[0][0], 1.0);
  EXPECT_NEAR(landed.columns[0][1], 1.0, 1e-12);
  EXPECT_NEAR(landed.columns[1][1], 1.0, 1e-12);
  EXPECT_NEAR(landed.columns[1][2], 3.0, 1e-12);
  EXPECT_NEAR(landed.columns[2][2], 0.0, 1e-12);
}

// The family and the Laplace kernel's asymmetry (1: symmetric; 1.35 as measured).
class LandingFamilyTest : public ::testing::TestWithParam<std::pair<LandingFamily, double>> {};

TEST_P(LandingFamilyTest, TheKernelAddsItsMeanAndVariance) {
  // One class laid uniformly over 0.2 m (variance L^2 / 12), 40 columns, landed with a
  // shift of -35 mm and an sd of 130 mm (about the measured kernel). The convolution of
  // independent displacements adds means and variances exactly; on the landed columns the
  // variance read from column centres carries Sheppard's dx'^2 / 12 on top (the mass is
  // spread within a column). Mass is kept to round-off.
  const int n = 40;
  const double length = 0.2;
  std::vector<PerClass> columns(n, PerClass(5, 0.0));
  for (auto& c : columns) c[0] = 0.01;
  LandingKernel k;
  k.family = GetParam().first;
  k.asymmetry = GetParam().second;
  k.shift_m = -0.035;
  k.spread_m = 0.130;
  const double d_ref = Diameters()[0];  // the class itself: sd = spread
  const LandedPile landed = LandColumns(columns, length, Diameters(), d_ref, k);
  const double dx_new = landed.length_m / n;
  const Moments m = ClassMoments(landed.columns, dx_new, 0);
  EXPECT_NEAR(m.mass, 0.4, 1e-15);
  // The source's centre in the landed frame is advance + L / 2; a shift mu moves it by -mu
  // in x (towards the front is -x).
  EXPECT_NEAR(m.mean, landed.front_advance_m + 0.5 * length - k.shift_m, 1e-4 * landed.length_m);
  const double expected = length * length / 12.0 + k.spread_m * k.spread_m + dx_new * dx_new / 12.0;
  // The kernel's tails beyond the reach (normal: 4 sd, 6e-5 of the mass in both tails;
  // Laplace: 7 tail scales, e^-7 = 9e-4 of it) are folded back, which shrinks the variance
  // by at most the tails' share of it (normal: ~1e-3; Laplace: e^-7 (49 + 14 + 2) / 2 =
  // 3.0 % for the symmetric kernel).
  const double tolerance = k.family == LandingFamily::kNormal ? 0.003 : 0.04;
  EXPECT_NEAR(m.variance / expected, 1.0, tolerance);
  // The landed pile reaches the kernel's reach beyond the shifted ends.
  EXPECT_NEAR(landed.front_advance_m, -0.035 + k.ReachAhead(0.130), 1e-15);
  EXPECT_NEAR(landed.length_m, length + k.ReachAhead(0.130) + k.ReachBehind(0.130), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(BothFamilies, LandingFamilyTest,
                         ::testing::Values(std::pair{LandingFamily::kNormal, 1.0},
                                           std::pair{LandingFamily::kLaplace, 1.0},
                                           std::pair{LandingFamily::kLaplace, 1.35}));

TEST(LandingSpreadTest, EachClassHasItsOwnShiftAndSpread) {
  LandingKernel k;
  k.spread_m = 0.1;
  k.spread_exponent = -0.5;
  k.shift_m = -0.03;
  k.shift_per_ln_d_m = 0.01;
  const double d_ref = 0.0079;
  EXPECT_NEAR(k.Spread(0.0079 * 4.0, d_ref), 0.05, 1e-15);  // 0.1 * 4^-0.5
  EXPECT_NEAR(k.Shift(0.0079 * std::exp(2.0), d_ref), -0.01, 1e-15);
  EXPECT_TRUE(k.Active());
  LandingKernel bad;
  bad.spread_m = -1.0;
  EXPECT_THROW(LandColumns({{1, 1, 1, 1, 1}}, 0.1, Diameters(), d_ref, bad), std::invalid_argument);
  EXPECT_THROW(LandColumns({{1, 1}}, 0.1, Diameters(), d_ref, k), std::invalid_argument);
  EXPECT_THROW(LandColumns({}, 0.1, Diameters(), d_ref, k), std::invalid_argument);
}

TEST(LandingSpreadTest, TransferWithAKernelLandsEveryClassAndMixesTheDepth) {
  const MaterialConfig material;
  SegregationConfig config;
  config.grid_cells = 20;
  config.grid_layers = 6;
  config.landing_spread_m = 0.1;
  config.landing_shift_m = -0.03;
  config.landing_laplace = false;
  PileSegregation pile(config, material);
  std::vector<PerClass> laid(8, PerClass(5, 0.0));
  for (int i = 0; i < 8; ++i)
    for (int c = 0; c < 5; ++c) laid[i][c] = 0.01 * (1 + i) * material.classes[c].mass_fraction;
  pile.Lay(0.2, 0.3, laid);
  pile.FormHeap(3.5);  // builds a vertical structure the landing then destroys
  const PerClass before = pile.TotalMass();
  const double advance = pile.Transfer(10.0 / 3.0, 0.5);
  const PerClass after = pile.TotalMass();
  for (int c = 0; c < 5; ++c) EXPECT_NEAR(after[c], before[c], 1e-14 * before[c]) << c;
  // Every class: the same kernel here (no size laws), so the front reaches mu + 4 sd ahead.
  EXPECT_NEAR(advance, -0.03 + 0.4, 1e-12);
  EXPECT_NEAR(pile.length_m(), 0.2 * 10.0 / 3.0 + 0.8, 1e-12);
  for (int i = 0; i < pile.columns(); ++i) {
    const PerClass bottom = pile.CellMass(i, 0);
    for (int k = 1; k < pile.layers(); ++k) {
      const PerClass cell = pile.CellMass(i, k);
      for (int c = 0; c < 5; ++c) EXPECT_DOUBLE_EQ(cell[c], bottom[c]);
    }
  }
  EXPECT_EQ(pile.cvode_steps() > 0, true);  // the heap's pour ran; the landing needs none
}

// The original plant's trip (segregation_trip.h) with a kernel whose size law throws the
// classes metres apart (shift per ln d 2 m, the schema's bound): the landed pile is mostly
// near-empty cells, where CVODE's round-off on belt 2 left masses of -1e-20 kg that the
// pile's particle draw refused (RealisePile: "cell masses must be >= 0"; found by
// Extremes.EveryBoundIsRejectedWithALocationOrRuns with the measured kernel on). Every
// cell is a mass after the belt, and every class keeps its total.
TEST(LandingSpreadTest, AFarThrownPileKeepsEveryCellAMassOnTheBelt) {
  LineConfig line;
  SegregationConfig& config = line.belts.segregation;
  config.landing_spread_m = 0.1252;  // the measured kernel (docs/segregation.md)
  config.landing_spread_exponent = -0.248;
  config.landing_shift_m = -0.0394;
  config.landing_asymmetry = 1.34;
  for (double per_ln_d : {-2.0, 2.0}) {
    config.landing_shift_per_ln_d_m = per_ln_d;
    const SegregationTrip trip = SegregationTrip::Nominal(line);
    const BeltConfig& b1 = trip.belts.belt_1;
    const BeltConfig& b2 = trip.belts.belt_2;
    double mass = 0.0;
    for (double m : trip.increment_kg) mass += m;
    const BurdenShape shape = ShapeBurden(
        mass / trip.material.bulk_density_kg_per_m3, trip.material.repose_angle_rad,
        b1.speed_m_per_s, trip.primary.discharge_duration_s, b1.width_m, config.grid_cells);
    PileSegregation pile(config, trip.material);
    pile.Lay(shape.length_m, b1.width_m, DistributeColumns(shape, trip.increment_kg));
    pile.FormHeap(trip.primary.discharge_duration_s);
    const double shear = pile.parameters().belt_shear_rate_1_per_s;
    pile.Evolve((b1.length_m - shape.front_offset_m) / b1.speed_m_per_s, shear);
    pile.Transfer(b2.speed_m_per_s / b1.speed_m_per_s, trip.belts.transfer_time_s);
    pile.Evolve(b2.length_m / b2.speed_m_per_s, shear);
    PerClass total(trip.increment_kg.size(), 0.0);
    for (int i = 0; i < pile.columns(); ++i) {
      for (int k = 0; k < pile.layers(); ++k) {
        const PerClass cell = pile.CellMass(i, k);
        for (std::size_t c = 0; c < cell.size(); ++c) {
          EXPECT_GE(cell[c], 0.0) << "column " << i << " layer " << k << " class " << c;
          total[c] += cell[c];
        }
      }
    }
    for (std::size_t c = 0; c < total.size(); ++c) {
      EXPECT_NEAR(total[c], trip.increment_kg[c], 1e-12 * trip.increment_kg[c]) << c;
    }
  }
}

TEST(LandingKernelFitTest, RecoversTheLawsItWasDrawnWith) {
  // Grains drawn from the kernel's laws (spread 130 mm at d_ref, exponent -0.2, shift
  // -40 mm, +10 mm per ln d), the class counts of two 0.05 runs of each plant (1170, 70,
  // 23, 5, 1 grains per run), 4 runs: over 40 data sets each 95 % interval must hold its
  // truth in at least 33 (expected 38; P(X <= 32) = 0.003 for Binomial(40, 0.95)).
  const std::vector<double> d = Diameters();
  const double d_ref = 0.0079;
  const int per_run[5] = {1170, 70, 23, 5, 1};
  LandingKernel truth{LandingFamily::kNormal, 0.130, -0.2, -0.040, 0.010};
  std::mt19937_64 rng(7);
  int held[4] = {0, 0, 0, 0};
  const int sets = 40;
  for (int set = 0; set < sets; ++set) {
    std::vector<LandingSample> samples;
    for (int run = 0; run < 4; ++run) {
      for (int c = 0; c < 5; ++c) {
        std::normal_distribution<double> kernel(truth.Shift(d[c], d_ref),
                                                truth.Spread(d[c], d_ref));
        for (int g = 0; g < per_run[c]; ++g) samples.push_back({run, c, kernel(rng)});
      }
    }
    const LandingKernelFit fit = FitLandingKernel(samples, d, d_ref);
    ASSERT_TRUE(fit.shift.slope_fitted && fit.spread.slope_fitted);
    EXPECT_EQ(fit.kernel.family, LandingFamily::kNormal);  // drawn from normal kernels
    held[0] += fit.shift.a_lo <= truth.shift_m && truth.shift_m <= fit.shift.a_hi;
    held[1] += fit.shift.b_lo <= truth.shift_per_ln_d_m && truth.shift_per_ln_d_m <= fit.shift.b_hi;
    held[2] +=
        fit.spread.a_lo <= std::log(truth.spread_m) && std::log(truth.spread_m) <= fit.spread.a_hi;
    held[3] += fit.spread.b_lo <= truth.spread_exponent && truth.spread_exponent <= fit.spread.b_hi;
    EXPECT_EQ(fit.classes[0].grains, 4 * 1170);
    EXPECT_EQ(fit.classes[4].runs, 4);
  }
  for (int k = 0; k < 4; ++k) EXPECT_GE(held[k], 33) << "law parameter " << k;
}

TEST(LandingKernelFitTest, ChoosesTheFamilyTheGrainsFollow) {
  // 2000 grains of a Laplace distribution (sd 130 mm; the difference of two exponentials of
  // scale 130 / sqrt 2 mm): the Laplace log-likelihood exceeds the normal one by the
  // difference of the two entropies per grain, 1/2 ln(2 pi e sigma^2) - (1 + ln 2 beta) =
  // 0.0724, times n = 145 in expectation (we ask for 50); the normal draws of the test above
  // choose normal. The sd's bound: 5 of its standard errors, sigma sqrt((kurtosis - 1) /
  // (4 n)) with the Laplace kurtosis 6.
  std::mt19937_64 rng(3);
  std::exponential_distribution<double> e(std::sqrt(2.0) / 0.130);
  std::vector<LandingSample> samples;
  for (int g = 0; g < 2000; ++g) samples.push_back({g % 4, 0, e(rng) - e(rng)});
  const LandingKernelFit fit = FitLandingKernel(samples, Diameters(), 0.0079);
  EXPECT_EQ(fit.kernel.family, LandingFamily::kLaplace);
  EXPECT_GT(fit.laplace_log_likelihood - fit.normal_log_likelihood, 50.0);
  // Symmetric draws: the asymmetry's interval holds 1 (it is 95 % for independent grains,
  // which these are).
  EXPECT_LE(fit.asymmetry_lo, 1.0);
  EXPECT_GE(fit.asymmetry_hi, 1.0);
  // Asymmetric draws (tail scales b+ = 100 mm ahead, b- = 135 mm behind: a grain goes ahead
  // of the mode with probability b+ / (b+ + b-)): the interval holds 1.35, not 1.
  std::exponential_distribution<double> ahead(1.0 / 0.100), behind(1.0 / 0.135);
  std::bernoulli_distribution forward(0.100 / 0.235);
  samples.clear();
  for (int g = 0; g < 4000; ++g) {
    samples.push_back({g % 4, 0, forward(rng) ? ahead(rng) : -behind(rng)});
  }
  const LandingKernelFit skewed = FitLandingKernel(samples, Diameters(), 0.0079);
  EXPECT_LE(skewed.asymmetry_lo, 1.35);
  EXPECT_GE(skewed.asymmetry_hi, 1.35);
  EXPECT_GT(skewed.asymmetry_lo, 1.0);
  EXPECT_NEAR(fit.classes[0].sd_m, 0.130, 0.130 * 5.0 * std::sqrt(5.0 / 4.0 / 2000.0));
}

TEST(LandingKernelFitTest, RunsThatDisagreeWidenTheMeansError) {
  // Two runs whose grains sit at -10 and +10 mm (sd within a run 1 mm, 100 grains each):
  // the independent-grain error of the mean is 10 mm / sqrt(200) = 0.7 mm, the runs'
  // (cluster) error sqrt(2 / 1 x 2 x (100 x 10 mm)^2) / 200 = 10 mm; the larger is taken.
  std::vector<LandingSample> samples;
  for (int g = 0; g < 100; ++g) {
    const double e = (g % 2 ? 1e-3 : -1e-3);
    samples.push_back({1, 0, -0.010 + e});
    samples.push_back({2, 0, 0.010 + e});
  }
  const LandingKernelFit fit = FitLandingKernel(samples, Diameters(), 0.0079);
  EXPECT_NEAR(fit.classes[0].mean_m, 0.0, 1e-15);
  EXPECT_NEAR(fit.classes[0].mean_se_m, 0.010, 1e-6);
  EXPECT_FALSE(fit.shift.slope_fitted);  // one class: the slope is 0, not fitted
  EXPECT_EQ(fit.kernel.shift_per_ln_d_m, 0.0);
  EXPECT_THROW(FitLandingKernel({{1, 0, 0.0}}, Diameters(), 0.0079), std::invalid_argument);
  EXPECT_THROW(FitLandingKernel({{1, 7, 0.0}}, Diameters(), 0.0079), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
