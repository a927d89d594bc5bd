#include "plant_models/failure_rate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace sampleline::plant {
namespace {

// P(X >= k) and P(X <= k) for X ~ Binomial(n, p), summed term by term (the definition the
// Clopper-Pearson bounds solve, computed here without Beta functions).
double TailAtLeast(int k, int n, double p) {
  double sum = 0.0;
  for (int i = k; i <= n; ++i)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                    i * std::log(p) + (n - i) * std::log1p(-p));
  return sum;
}
double TailAtMost(int k, int n, double p) { return 1.0 - TailAtLeast(k + 1, n, p); }

TEST(FailureRate, BoundsSolveTheBinomialTailsTheyAreDefinedBy) {
  for (const auto& [k, n] : {std::pair{1, 10}, {2, 200}, {5, 40}, {37, 50}, {199, 200}}) {
    const FailureRate r = FailureRateOf(k, n);
    // Each bound leaves alpha / 2 = 0.025 on its side.
    EXPECT_NEAR(TailAtLeast(k, n, r.lower), 0.025, 1e-9) << k << " of " << n;
    EXPECT_NEAR(TailAtMost(k, n, r.upper), 0.025, 1e-9) << k << " of " << n;
    EXPECT_LT(r.lower, r.rate());
    EXPECT_GT(r.upper, r.rate());
  }
}

TEST(FailureRate, TextbookValueAndTheClosedFormsAtTheEnds) {
  // 1 of 10: [0.0025, 0.4450], the interval tabulated by Clopper & Pearson (1934) and
  // quoted by Brown, Cai & DasGupta (2001).
  const FailureRate one = FailureRateOf(1, 10);
  EXPECT_NEAR(one.lower, 0.00253, 1e-5);
  EXPECT_NEAR(one.upper, 0.44502, 1e-5);
  // 0 of n: [0, 1 - (alpha/2)^(1/n)]; 0 of 200 is under 1.83 % (the "rule of three" gives
  // 3/n = 1.5 % one-sided).
  const FailureRate none = FailureRateOf(0, 200);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 1.0 - std::pow(0.025, 1.0 / 200.0), 1e-12);
  EXPECT_EQ(none.rate(), 0.0);
  // n of n: [(alpha/2)^(1/n), 1].
  const FailureRate all = FailureRateOf(30, 30);
  EXPECT_NEAR(all.lower, std::pow(0.025, 1.0 / 30.0), 1e-12);
  EXPECT_EQ(all.upper, 1.0);
  // Nothing checked says nothing: [0, 1].
  const FailureRate nothing = FailureRateOf(0, 0);
  EXPECT_EQ(nothing.lower, 0.0);
  EXPECT_EQ(nothing.upper, 1.0);
  EXPECT_EQ(nothing.rate(), 0.0);
}

TEST(FailureRate, CoversTheTrueRateAtLeastAsOftenAsStated) {
  // 4000 runs of 200 cycles at a true rate of 1 % (the 200-cycle run's order, issue 27):
  // an exact interval covers at least 95 %; the sample's own standard error of 0.34 %
  // allows the estimate to be 1 point short of that (three standard errors).
  std::mt19937_64 rng(27);
  std::binomial_distribution<int> cycles(200, 0.01);
  int covered = 0;
  constexpr int kRuns = 4000;
  for (int i = 0; i < kRuns; ++i) {
    const FailureRate r = FailureRateOf(cycles(rng), 200);
    covered += r.lower <= 0.01 && 0.01 <= r.upper;
  }
  EXPECT_GE(covered / static_cast<double>(kRuns), 0.95 - 3.0 * std::sqrt(0.95 * 0.05 / kRuns));
}

TEST(FailureRate, RefusesImpossibleCounts) {
  EXPECT_THROW(FailureRateOf(3, 2), std::invalid_argument);
  EXPECT_THROW(FailureRateOf(-1, 2), std::invalid_argument);
  EXPECT_THROW(FailureRateOf(1, 2, 1.0), std::invalid_argument);
  EXPECT_THROW(FailureRateOf(1, 2, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
