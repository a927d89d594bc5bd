// Tests of the segregation fit (plant_models/fits/segregation_fit.h, segregation_trip.h,
// segregation_least_squares.h; docs/segregation.md, "Fitting the model"). This is the CI's
// reduced version of the calibration: it checks that the fit procedure recovers known
// parameters from synthetic discharge curves. Every expected number says where it comes from.

#include "plant_models/fits/segregation_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "plant_models/statistics.h"
#include "tests/plant_models/segregation_plants.h"

namespace sampleline::plant {
namespace {

// A standard normal deviate from a 64-bit Mersenne Twister by Box-Muller (written out, so
// the noise is the same with every standard library).
double Normal(std::mt19937_64& rng) {
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  const double u1 = uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// A reduced grid (20 x 6 instead of 40 x 10) keeps each model run to a few ms; the fit's
// procedure does not depend on the resolution.
SegregationConfig ReducedGrid() {
  SegregationConfig config;
  config.grid_cells = 20;
  config.grid_layers = 6;
  return config;
}

// A pile of uniform columns leaves at a constant rate: 10 columns of 0.03 m at 0.1 m/s
// take 3 s; in 0.25 s bins every bin holds 1/12 of the mass, and every class's total is
// kept to round-off (the last bin a column touches takes its remainder).
TEST(SegregationTripTest, BinsTheDischargeConservatively) {
  const std::vector<PerClass> columns(10, PerClass{0.1, 0.2});
  const DischargeCurves d = BinDischarge(columns, 0.03, 0.1, 0.25);
  ASSERT_EQ(d.mass_kg.size(), 12u);
  for (const PerClass& bin : d.mass_kg) {
    EXPECT_NEAR(bin[0], 1.0 / 12.0, 1e-14);
    EXPECT_NEAR(bin[1], 2.0 / 12.0, 1e-14);
  }
  const PerClass total = d.Total();
  EXPECT_NEAR(total[0], 1.0, 1e-14);
  EXPECT_NEAR(total[1], 2.0, 1e-14);
  // min_bins pads with empty bins.
  EXPECT_EQ(BinDischarge(columns, 0.03, 0.1, 0.25, 20).mass_kg.size(), 20u);
  EXPECT_THROW(BinDischarge(columns, 0.03, 0.1, 0.0), std::invalid_argument);
}

// Time zero is the expected front of the body (segregation_trip.h). A uniform pile of one
// particle per 0.03 m column (lambda = 33.3 per m) and a 0.03 m gap: gaps at the rate
// lambda exp(-lambda g) = 33.3 / e = 12.26 per m, so ln 2 of them lie within
// 0.693 / 12.26 = 0.0565 m ahead of the median (0.15 m from the front): zero at 0.0935 m.
// A dense pile (1000 particles per column) expects no gap at all: zero at its front.
// What crosses before zero is in bin 0.
TEST(SegregationTripTest, TimeZeroIsTheExpectedFrontOfTheBody) {
  const std::vector<PerClass> columns(10, PerClass{0.1});
  const double sparse = ExpectedBodyFront(columns, 0.03, {0.1}, 0.03);
  EXPECT_NEAR(sparse, 0.15 - std::log(2.0) / (100.0 / 3.0 * std::exp(-1.0)), 1e-12);
  EXPECT_EQ(ExpectedBodyFront(columns, 0.03, {0.0001}, 0.03), 0.0);
  EXPECT_EQ(ExpectedBodyFront({{0.0}}, 0.03, {0.001}, 0.03), 0.0);
  // Empty columns ahead of a dense pile (1000 particles a column: no gap expected in it):
  // two of 2 cm are a 4 cm stretch with no particle, a gap for certain, so the body starts
  // behind them (at 0.04 m), and a single empty column (2 cm, shorter than the 3 cm gap) is
  // no gap: the body starts at the first particle all the same.
  std::vector<PerClass> shifted(8, PerClass{1.0});
  shifted[0] = shifted[1] = PerClass{0.0};
  EXPECT_NEAR(ExpectedBodyFront(shifted, 0.02, {0.001}, 0.03), 0.04, 1e-12);
  shifted[0] = PerClass{1.0};
  EXPECT_NEAR(ExpectedBodyFront(shifted, 0.02, {0.001}, 0.03), 0.0, 1e-12);
  shifted[0] = PerClass{0.0};
  shifted[2] = PerClass{0.0};  // 0 0 0: 6 cm, the body behind all three
  EXPECT_NEAR(ExpectedBodyFront(shifted, 0.02, {0.001}, 0.03), 0.06, 1e-12);
  // Zero 0.5 s after the front at 0.1 m/s: the first 0.05 m (1/6 of the mass) and the
  // first bin's 0.25 s make bin 0 hold 0.5 / 3 + 0.25 / 3 of the mass; the other bins
  // 1/12 each; 10 bins in all (2.5 s); the total kept.
  const DischargeCurves d = BinDischarge(columns, 0.03, 0.1, 0.25, 0, 0.5);
  ASSERT_EQ(d.mass_kg.size(), 10u);
  EXPECT_NEAR(d.mass_kg[0][0], 0.75 / 3.0, 1e-14);
  for (std::size_t b = 1; b < 10; ++b) EXPECT_NEAR(d.mass_kg[b][0], 1.0 / 12.0, 1e-14) << b;
  EXPECT_NEAR(d.Total()[0], 1.0, 1e-14);
  EXPECT_THROW(BinDischarge(columns, 0.03, 0.1, 0.25, 0, -1.0), std::invalid_argument);
}

// The trip conserves every class (the model does, to 1e-12: segregation_test) and the
// discharge lasts the pile's length on belt 2 over v2: 0.316 m laid on belt 1 (config.h's
// derivation), x3.33 on belt 2 at 0.10 m/s = 10.53 s, i.e. 43 bins of 0.25 s (42.1). Coarse leave
// first: the coarsest class's mean discharge time is before the finest's.
TEST(SegregationTripTest, PlantTripDischargesTheIncrement) {
  const SegregationTrip trip = PlantTrip();
  const DischargeCurves d = SimulateDischarge(trip, ReducedGrid(), {}, 0.25);
  EXPECT_EQ(d.mass_kg.size(), 43u);
  const PerClass total = d.Total();
  for (std::size_t c = 0; c < total.size(); ++c)
    EXPECT_NEAR(total[c], trip.increment_kg[c], 1e-11 * trip.increment_kg[c]) << "class " << c;
  auto mean_time = [&](std::size_t c) {
    double t = 0.0;
    for (std::size_t b = 0; b < d.mass_kg.size(); ++b) t += (b + 0.5) * d.bin_s * d.mass_kg[b][c];
    return t / total[c];
  };
  EXPECT_LT(mean_time(total.size() - 1), mean_time(0));
}

// A straight line y = a + b x through 20 points with noise: Levenberg-Marquardt must land
// on the ordinary least-squares solution, and its covariance is the textbook one,
// s^2 / Sxx for b and s^2 (1/n + xbar^2 / Sxx) for a. The model is linear, so central
// differences are exact to round-off: 1e-8 relative.
TEST(LeastSquaresTest, StraightLineMatchesOrdinaryLeastSquares) {
  std::mt19937_64 rng(7);
  std::vector<double> x, y;
  for (int i = 0; i < 20; ++i) {
    x.push_back(0.5 * i);
    y.push_back(1.5 - 0.7 * x.back() + 0.3 * Normal(rng));
  }
  auto residuals = [&](const std::vector<double>& u) {
    std::vector<double> r;
    for (std::size_t i = 0; i < x.size(); ++i) r.push_back(y[i] - (u[0] + u[1] * x[i]));
    return r;
  };
  const LeastSquaresResult fit = LevenbergMarquardt(residuals, {10.0, 3.0});
  const double n = 20.0;
  double xbar = 0.0, ybar = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xbar += x[i] / n;
    ybar += y[i] / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - xbar) * (x[i] - xbar);
    sxy += (x[i] - xbar) * (y[i] - ybar);
  }
  const double b = sxy / sxx, a = ybar - b * xbar;
  double rss = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) rss += std::pow(y[i] - a - b * x[i], 2);
  const double s2 = rss / (n - 2.0);
  EXPECT_TRUE(fit.converged) << fit.stop_reason;
  EXPECT_NEAR(fit.u[0], a, 1e-8 * std::fabs(a));
  EXPECT_NEAR(fit.u[1], b, 1e-8 * std::fabs(b));
  EXPECT_NEAR(fit.residual_variance, s2, 1e-8 * s2);
  EXPECT_NEAR(fit.covariance[3], s2 / sxx, 1e-6 * s2 / sxx);
  EXPECT_NEAR(fit.covariance[0], s2 * (1.0 / n + xbar * xbar / sxx), 1e-6 * s2);
  EXPECT_NEAR(fit.half_width_95[1], StudentTQuantile(0.975, n - 2.0) * std::sqrt(s2 / sxx),
              1e-6 * std::sqrt(s2 / sxx));
}

TEST(LeastSquaresTest, RejectsTooFewResiduals) {
  auto two = [](const std::vector<double>& u) { return std::vector<double>{u[0], u[1]}; };
  EXPECT_THROW(LevenbergMarquardt(two, {1.0, 2.0}), std::invalid_argument);
}

TEST(SegregationFitTest, RejectsBadParameters) {
  SegregationConfig config;
  SegregationOptions options;
  EXPECT_THROW(SetSegregationParameter(config, options, "angle", 1.0), std::invalid_argument);
  EXPECT_THROW(SetSegregationParameter(config, options, "diffusion_scale", -1.0),
               std::invalid_argument);
  SegregationFitSetup setup;
  setup.parameters = {"diffusion_scale"};
  EXPECT_THROW(FitSegregation(setup, {}), std::invalid_argument);
  EXPECT_THROW(FitSegregation(setup, {{"no runs", PlantTrip(), {}}}), std::invalid_argument);
}

// Known parameters: S0 1.5 x its default (3.10 mm), k = 0.06 (default 0.042), belt creep
// 3 (default 5); the fit starts from the documented defaults.
struct Truth {
  double percolation_scale_m = 1.5 * 0.26 * 0.007945;  // feed mass-mean diameter, config.h
  double diffusion_scale = 0.06;
  double belt_surface_speed_ratio = 3.0;
};

// Synthetic runs: the model at the truth plus independent Gaussian noise of sd `sigma_kg`
// in every bin and class, `runs` runs sharing one model curve.
DischargeRuns SyntheticRuns(const SegregationTrip& trip, const Truth& truth, double bin_s,
                            double sigma_kg, int runs, std::uint64_t seed) {
  SegregationConfig config = ReducedGrid();
  SegregationOptions options;
  config.percolation_scale_m = truth.percolation_scale_m;
  config.diffusion_scale = truth.diffusion_scale;
  options.belt_surface_speed_ratio = truth.belt_surface_speed_ratio;
  const DischargeCurves clean = SimulateDischarge(trip, config, options, bin_s);
  std::mt19937_64 rng(seed);
  DischargeRuns data;
  for (int r = 0; r < runs; ++r) {
    DischargeCurves noisy = clean;
    for (PerClass& bin : noisy.mass_kg)
      for (double& m : bin) m += sigma_kg * Normal(rng);
    data.seeds.push_back(static_cast<long long>(seed) * 100 + r);
    data.runs.push_back(noisy);
  }
  return data;
}

// The CI's check of the calibration procedure (issue 14's "Done when"): from synthetic
// discharge curves at known parameters, the fit started elsewhere recovers them within its
// 95 % intervals. As the issue asks, one parameter set is fitted to both configurations,
// original and improved, at once: with one configuration alone the three parameters trade
// off against each other (correlations 0.9-0.99 of their ln, intervals ~3x wider, and with
// some noise draws the diffusion scale runs to zero, where the data no longer depend on
// it; docs/segregation.md). Noise: sd 1.5 g per 0.25 s bin and class, about one 10 mm
// particle (2830 kg/m3 * pi/6 * (10 mm)^3 = 1.48 g), the scale of a particle run's
// counting noise; the mean bin-class mass of the original plant is 2.253 kg / (43 bins * 5
// classes) = 10.5 g. Three runs per configuration, as three seeds of the particle
// experiment.
//
// Coverage: over 8 independent noise realisations, 24 intervals (3 parameters each). If
// the intervals are right, each covers with probability 0.95 and the count is
// Binomial(24, 0.95) (the three intervals of one fit are correlated, which widens the
// count's spread but not its mean); we require at least 20: P(X <= 19 | 0.95) = 0.006 for
// independent intervals (the false-failure rate). Intervals half their proper width would
// cover with probability P(|Z| < 0.98) = 0.67; then P(X >= 20 | 0.67) = 0.067: the test
// detects such intervals with power 0.93. Each estimate must also lie within 5 of its own
// standard errors (a gross failure to converge).
TEST(SegregationFitTest, RecoversKnownParametersFromSyntheticDischarge) {
  const Truth truth;
  const std::vector<double> true_values = {truth.percolation_scale_m, truth.diffusion_scale,
                                           truth.belt_surface_speed_ratio};
  SegregationFitSetup setup;
  setup.config = ReducedGrid();
  setup.parameters = {"percolation_scale_m", "diffusion_scale", "belt_surface_speed_ratio"};
  int covered = 0, intervals = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    std::vector<SegregationExperiment> experiments;
    for (bool improved : {false, true}) {
      const SegregationTrip trip = PlantTrip(improved);
      experiments.push_back({improved ? "improved" : "original", trip,
                             SyntheticRuns(trip, truth, 0.25, 0.0015, 3, 2 * seed + improved)});
    }
    const SegregationFitResult fit = FitSegregation(setup, experiments);
    EXPECT_TRUE(fit.converged) << fit.stop_reason;
    // 3 runs of each: 43 bins of the original pile (above) and the improved one's 0.294 m
    // x (0.10 / 0.015) = 1.96 m at 0.10 m/s = 19.6 s, 79 bins (config.h's derivation), and
    // the fit's two bins of margin (segregation_fit.cc), 5 classes.
    EXPECT_EQ(fit.residual_count, 3 * (43 + 2 + 79 + 2) * 5);
    // The residual sd estimates the noise's: within 10 % (its relative sd is
    // 1 / sqrt(2 * 1827) = 1.7 %: 6 sd; the 60 residuals of the margin's empty bins lower it
    // by 1.6 %).
    EXPECT_NEAR(fit.residual_sd_kg, 0.0015, 0.1 * 0.0015);
    for (std::size_t k = 0; k < true_values.size(); ++k) {
      const FittedParameter& f = fit.parameters[k];
      ++intervals;
      if (f.lower_95 <= true_values[k] && true_values[k] <= f.upper_95) ++covered;
      EXPECT_LT(std::fabs(std::log(f.estimate / true_values[k])), 5.0 * f.log_sd)
          << f.name << " seed " << seed << ": " << f.estimate << " against " << true_values[k];
      EXPECT_NE(f.start, true_values[k]);
    }
  }
  std::printf("coverage: %d of %d 95 %% intervals hold the truth\n", covered, intervals);
  EXPECT_GE(covered, 20) << covered << " of " << intervals << " intervals cover the truth";
}

}  // namespace
}  // namespace sampleline::plant
