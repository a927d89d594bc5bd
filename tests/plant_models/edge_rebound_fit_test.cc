#include "plant_models/fits/edge_rebound_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace sampleline::plant {
namespace {

const std::vector<double> kDiameters = {0.0025, 0.0063, 0.010, 0.0133};  // m
const std::vector<double> kFractions = {0.25, 0.25, 0.30, 0.20};         // of the fed mass
const std::vector<double> kApertures = {0.015, 0.0225, 0.030, 0.045, 0.060};

// A cutter with parallel edges under the edge-rebound rule (geometric_pass.h): class j's
// share of the stream is (A - f d_j) / (A + w) of its flow, so its extraction is
// (A - f d_j) / sum_k x_k (A - f d_k) (x: the fed mass fractions), the known answer the
// fit must recover.
std::vector<std::optional<double>> ParallelEdgeExtraction(double a, double f) {
  double mean = 0.0;
  for (std::size_t k = 0; k < kDiameters.size(); ++k)
    mean += kFractions[k] * (a - f * kDiameters[k]);
  std::vector<std::optional<double>> e;
  for (double d : kDiameters) e.push_back(100.0 * (a - f * d) / mean);
  return e;
}

// Draws whose fed and sampled mass scatter by `cv` (a normal factor per class and draw)
// around the parallel-edge cutter with rebound `f` at 1 kg/s for a 0.2 s window.
std::vector<ApertureRuns> SyntheticRuns(double f, int draws, double cv, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<ApertureRuns> runs;
  for (double a : kApertures) {
    ApertureRuns r;
    r.aperture_m = a;
    for (int i = 0; i < draws; ++i) {
      PerClass fed, sample;
      for (std::size_t k = 0; k < kDiameters.size(); ++k) {
        const double fed_kg = 0.2 * kFractions[k];
        fed.push_back(fed_kg * (1.0 + cv * z(rng)));
        sample.push_back(fed_kg * (a - f * kDiameters[k]) / (a + 0.04) * (1.0 + cv * z(rng)));
      }
      r.fed_kg.push_back(fed);
      r.sample_kg.push_back(sample);
    }
    runs.push_back(r);
  }
  return runs;
}

const GeometricExtraction kModel = [](std::size_t a, double f) {
  return ParallelEdgeExtraction(kApertures[a], f);
};

TEST(EdgeReboundFit, PooledExtractionIsTheSummedRatioWithTheJackknifeError) {
  // Three draws of two classes, by hand: summed sample {3, 3} over summed fed {6, 3} gives
  // E = (3/6) / (6/9) = 75 % and (3/6) / (3/9) = 150 %.
  const std::vector<PerClass> fed = {{2, 1}, {2, 1}, {2, 1}};
  const std::vector<PerClass> sample = {{1, 1}, {1, 0.5}, {1, 1.5}};
  const auto e = PooledExtraction(fed, sample);
  ASSERT_TRUE(e[0] && e[1]);
  EXPECT_NEAR(e[0]->value_pct, 75.0, 1e-12);
  EXPECT_NEAR(e[1]->value_pct, 150.0, 1e-12);
  // Leave-one-out for class 0: without draw 1 (sample {2, 2.5}): (2/4)/(4.5/6) = 66.67;
  // without draw 2 ({2, 2}): 75; without draw 3 ({2, 1.5}): (2/4)/(3.5/6) = 85.71.
  const double t[] = {(2.0 / 4) / (4.5 / 6) * 100, 75.0, (2.0 / 4) / (3.5 / 6) * 100};
  const double mean = (t[0] + t[1] + t[2]) / 3.0;
  double ss = 0.0;
  for (double x : t) ss += (x - mean) * (x - mean);
  EXPECT_NEAR(e[0]->se_pct, std::sqrt(2.0 / 3.0 * ss), 1e-12);
  EXPECT_EQ(e[0]->draws, 3);
  EXPECT_THROW(PooledExtraction(fed, {{1, 1}}), std::invalid_argument);
}

TEST(EdgeReboundFit, RecoversAKnownFractionWithAnIntervalThatHoldsIt) {
  // Data from f = 0.4 with 10 % scatter per draw and 50 draws. The interval is a 95 % one,
  // so a seeded realisation misses it with probability 0.05; this seed is fixed, and the
  // width bound comes from the data's information: 20 cells with se ~2 %, the cell that
  // moves most (13.3 mm at 15 mm) changes ~25 points over df = 0.3.
  const EdgeReboundFit fit = FitEdgeRebound(SyntheticRuns(0.4, 50, 0.10, 11), kModel);
  EXPECT_LE(fit.low, 0.4);
  EXPECT_GE(fit.high, 0.4);
  EXPECT_LT(fit.high - fit.low, 0.15);
  EXPECT_NEAR(fit.f, 0.4, 0.05);
  EXPECT_EQ(fit.dof, 19);  // 5 apertures x 4 classes - 1
  // The model is the data's: chi2 is of its own size, p not small.
  EXPECT_GT(fit.p_value, 0.01);
  EXPECT_FALSE(fit.low_at_bound);
  EXPECT_FALSE(fit.high_at_bound);
}

TEST(EdgeReboundFit, NoReboundIsFoundAtTheLowerBound) {
  // f = 0 is the centre-of-gravity rule: the fit sits at the bound, its interval from 0.
  const EdgeReboundFit fit = FitEdgeRebound(SyntheticRuns(0.0, 50, 0.10, 12), kModel);
  EXPECT_TRUE(fit.low_at_bound);
  EXPECT_EQ(fit.low, 0.0);
  EXPECT_LT(fit.f, 0.05);
}

TEST(EdgeReboundFit, AModelThatCannotDescribeTheDataIsRejected) {
  // The fines 20 % over what any f gives at every aperture (a bias the rebound rule has no
  // term for): with se ~2 % per cell, chi2 grows by ~5 x (20 / 2)^2 and p vanishes.
  std::vector<ApertureRuns> runs = SyntheticRuns(0.4, 50, 0.10, 13);
  for (auto& r : runs)
    for (auto& s : r.sample_kg) s[0] *= 1.2;
  const EdgeReboundFit fit = FitEdgeRebound(runs, kModel);
  EXPECT_LT(fit.p_value, 1e-6);
}

TEST(EdgeReboundFit, BlocksFitEachPartAloneAndTheirSpreadBracketsTheTruth) {
  // 4 blocks of 25 draws from f = 0.4: each block's fit is the full fit's on its own draws,
  // so the blocks' f scatter around 0.4 by about the one-block profile error (~0.07, twice
  // the 100-draw fit's); the t interval (3 dof, t = 3.18) then holds 0.4.
  const std::vector<ApertureRuns> runs = SyntheticRuns(0.4, 100, 0.10, 15);
  const EdgeReboundBlocks b = FitEdgeReboundBlocks(runs, kModel, 4);
  ASSERT_EQ(b.f.size(), 4u);
  std::vector<ApertureRuns> first;
  for (const auto& a : runs) {
    first.push_back({a.aperture_m,
                     {a.fed_kg.begin(), a.fed_kg.begin() + 25},
                     {a.sample_kg.begin(), a.sample_kg.begin() + 25}});
  }
  EXPECT_EQ(b.f[0], FitEdgeRebound(first, kModel).f);
  EXPECT_LE(b.low, 0.4);
  EXPECT_GE(b.high, 0.4);
  EXPECT_GT(b.se, 0.0);
  EXPECT_THROW(FitEdgeReboundBlocks(runs, kModel, 1), std::invalid_argument);
  EXPECT_THROW(FitEdgeReboundBlocks(runs, kModel, 60), std::invalid_argument);
}

TEST(EdgeReboundFit, CellsWithoutSpreadOrExtractionAreExcludedAndTooFewThrow) {
  std::vector<ApertureRuns> runs = SyntheticRuns(0.4, 10, 0.10, 14);
  for (auto& r : runs)
    for (auto& s : r.sample_kg) s[3] = 0.0;  // the coarse class never sampled: se 0
  const EdgeReboundFit fit = FitEdgeRebound(runs, kModel);
  EXPECT_EQ(fit.dof, 14);  // 5 x 3 usable cells - 1
  for (const auto& cell : fit.cells) {
    EXPECT_EQ(cell.used, cell.cls != 3);
    EXPECT_TRUE(cell.measured);  // 0 % is an extraction: sampled never, fed always
  }
  std::vector<ApertureRuns> one = {runs.front()};
  for (auto& s : one.front().sample_kg) s = {0.0, 0.0, 0.0, 1.0};
  EXPECT_THROW(FitEdgeRebound(one, kModel), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
