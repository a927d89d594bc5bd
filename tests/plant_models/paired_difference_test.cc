#include "plant_models/paired_difference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace sampleline::plant {
namespace {

// Paired normal samples with a known mean difference and sd of the differences: base
// ~ N(100, 10), whatif = base + N(mu, sigma). Box-Muller on the raw engine output, so the
// numbers do not depend on the library's normal_distribution.
struct PairedSample {
  std::vector<double> base, whatif;
};
PairedSample DrawPairs(std::mt19937_64& rng, int n, double mu, double sigma) {
  const auto unit = [&rng] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  const auto normal = [&unit] {
    return std::sqrt(-2.0 * std::log(unit())) * std::cos(2.0 * std::numbers::pi * unit());
  };
  PairedSample s;
  for (int i = 0; i < n; ++i) {
    s.base.push_back(100.0 + 10.0 * normal());
    s.whatif.push_back(s.base.back() + mu + sigma * normal());
  }
  return s;
}

TEST(PairedDifference, IntervalIsTheExactTHalfWidthOfTheDifferences) {
  std::mt19937_64 rng(27);
  const PairedSample s = DrawPairs(rng, 8, 3.0, 2.0);
  // Computed here from the differences: mean, sd with n - 1, and the half-width
  // t(0.975, 7) s / sqrt(8) with t(0.975, 7) = 2.364624 (printed tables give 2.365, e.g.
  // the NIST/SEMATECH e-Handbook's table of t critical values; 2.3646242516 by root-finding
  // the incomplete beta function in mpmath).
  double sum = 0.0;
  for (int i = 0; i < 8; ++i) sum += s.whatif[i] - s.base[i];
  const double mean = sum / 8.0;
  double squares = 0.0;
  for (int i = 0; i < 8; ++i) squares += std::pow(s.whatif[i] - s.base[i] - mean, 2);
  const double sd = std::sqrt(squares / 7.0);
  const double half = 2.3646242516 * sd / std::sqrt(8.0);
  const PairedDifference d = ComparePaired(s.base, s.whatif);
  EXPECT_EQ(d.n, 8);
  ASSERT_TRUE(d.mean && d.stddev && d.half_width && d.p_value);
  EXPECT_NEAR(*d.mean, mean, 1e-12);
  EXPECT_NEAR(*d.stddev, sd, 1e-12);
  EXPECT_NEAR(*d.half_width, half, 1e-9 * half);
  EXPECT_NEAR(*d.low(), mean - half, 1e-9);
  EXPECT_NEAR(*d.high(), mean + half, 1e-9);
}

TEST(PairedDifference, IntervalCoversTheKnownMeanDifference95PercentOfTheTime) {
  // 4000 experiments of 5 pairs, mean difference 3, sd of the differences 2: a 95 %
  // interval covers 3 in a share within 0.95 -+ 3 sqrt(0.95 0.05 / 4000) = -+ 0.010 (three
  // binomial standard errors). A z-interval (1.96 in place of t(0.975, 4) = 2.776) would
  // cover about 88 %; the baseline's own spread (sd 10) would give wider, over-covering
  // intervals if the pairing were lost. Significant at 5 %: the test's power at n = 5,
  // effect 1.5 sd, is 0.62 (PairedTestPower; checked against G*Power's method below).
  std::mt19937_64 rng(1460);
  int covered = 0, significant = 0;
  const int experiments = 4000;
  for (int e = 0; e < experiments; ++e) {
    const PairedSample s = DrawPairs(rng, 5, 3.0, 2.0);
    const PairedDifference d = ComparePaired(s.base, s.whatif);
    if (*d.low() <= 3.0 && 3.0 <= *d.high()) ++covered;
    if (*d.significant()) ++significant;
  }
  EXPECT_NEAR(covered / static_cast<double>(experiments), 0.95, 0.010);
  const double power = PairedTestPower(5, 3.0, 2.0);
  EXPECT_NEAR(significant / static_cast<double>(experiments), power,
              3.0 * std::sqrt(power * (1.0 - power) / experiments));
}

TEST(PairedDifference, PValueMatchesTheClosedFormsOfOneAndTwoDegreesOfFreedom) {
  // n = 2: t has 1 dof, F(t) = 1/2 + atan(t) / pi, so p = 1 - 2 atan(|t|) / pi.
  // Differences 1 and 3: mean 2, s = sqrt(2), t = 2 / (sqrt(2) / sqrt(2)) = 2.
  const std::vector<double> base2 = {10.0, 20.0}, whatif2 = {11.0, 23.0};
  const PairedDifference d2 = ComparePaired(base2, whatif2);
  EXPECT_NEAR(*d2.p_value, 1.0 - 2.0 * std::atan(2.0) / std::numbers::pi, 1e-12);
  EXPECT_FALSE(*d2.significant());  // p = 0.295
  // n = 3: 2 dof, F(t) = 1/2 + t / (2 sqrt(2 + t^2)), so p = 1 - |t| / sqrt(2 + t^2).
  // Differences -5, -6, -7: mean -6, s = 1, t = -6 / (1 / sqrt(3)) = -6 sqrt(3).
  const std::vector<double> base3 = {50.0, 60.0, 70.0}, whatif3 = {45.0, 54.0, 63.0};
  const PairedDifference d3 = ComparePaired(base3, whatif3);
  const double t = 6.0 * std::sqrt(3.0);
  EXPECT_NEAR(*d3.p_value, 1.0 - t / std::sqrt(2.0 + t * t), 1e-12);
  EXPECT_TRUE(*d3.significant());  // p = 0.0089
}

TEST(PairedDifference, IdenticalRunsDifferByExactlyNothing) {
  // A what-if equal to its baseline: every difference is 0, so mean, sd and the interval
  // are exactly 0, the difference is not significant and any replicate count resolves.
  const std::vector<double> v = {97.5, 103.25, 88.0};
  const PairedDifference d = ComparePaired(v, v);
  EXPECT_EQ(*d.mean, 0.0);
  EXPECT_EQ(*d.stddev, 0.0);
  EXPECT_EQ(*d.low(), 0.0);
  EXPECT_EQ(*d.high(), 0.0);
  EXPECT_EQ(*d.p_value, 1.0);
  EXPECT_FALSE(*d.significant());
  const ReplicatesNeeded r = ReplicatesToResolve(5.0, d.stddev);
  EXPECT_EQ(r.kind, ReplicatesNeeded::Kind::kAny);
  EXPECT_EQ(r.Text(), "any");
}

TEST(PairedDifference, AConstantShiftIsCertain) {
  // Every pair differs by 2.5 exactly: no spread, interval [2.5, 2.5], p = 0.
  const std::vector<double> base = {90.0, 95.0, 100.0}, whatif = {92.5, 97.5, 102.5};
  const PairedDifference d = ComparePaired(base, whatif);
  EXPECT_EQ(*d.mean, 2.5);
  EXPECT_EQ(*d.half_width, 0.0);
  EXPECT_EQ(*d.p_value, 0.0);
  EXPECT_TRUE(*d.significant());
}

TEST(PairedDifference, FewerThanTwoPairsAreNotEstimable) {
  const std::vector<double> one = {99.0}, other = {101.0};
  const PairedDifference d = ComparePaired(one, other);
  EXPECT_EQ(d.n, 1);
  EXPECT_EQ(*d.mean, 2.0);
  EXPECT_FALSE(d.stddev || d.half_width || d.p_value || d.significant() || d.low());
  const ReplicatesNeeded r = ReplicatesToResolve(5.0, d.stddev);
  EXPECT_EQ(r.kind, ReplicatesNeeded::Kind::kNotEstimable);
  EXPECT_EQ(r.Text(), "not estimable");
  const std::vector<double> none;
  EXPECT_FALSE(ComparePaired(none, none).mean);
}

TEST(PairedDifference, ReplicatesNeededMatchTextbookPowerTables) {
  // The one-sample (paired) t test, two-sided 5 %, power 0.8, effect size d = delta / s:
  // G*Power 3 (Faul et al. 2007, "Means: difference from constant") and R's
  // power.t.test(type = "paired") give n = 34 for d = 0.5 (power 0.8078), 15 for d = 0.8
  // (0.8213) and 10 for d = 1 (0.8031); one fewer falls short (0.7954, 0.7901, 0.7480).
  // (Cohen's medium and large effects; the powers checked here by integrating the
  // noncentral t over the chi-square in mpmath.)
  EXPECT_EQ(ReplicatesToResolve(5.0, 10.0).n, 34);
  EXPECT_EQ(ReplicatesToResolve(4.0, 5.0).n, 15);
  EXPECT_EQ(ReplicatesToResolve(5.0, 5.0).n, 10);
  EXPECT_EQ(ReplicatesToResolve(5.0, 5.0).Text(), "10");
  EXPECT_NEAR(PairedTestPower(34, 0.5, 1.0), 0.8078, 5e-4);
  EXPECT_NEAR(PairedTestPower(33, 0.5, 1.0), 0.7954, 5e-4);
  EXPECT_NEAR(PairedTestPower(10, 1.0, 1.0), 0.8031, 5e-4);
  EXPECT_NEAR(PairedTestPower(9, 1.0, 1.0), 0.7480, 5e-4);
  // Guenther (1981), The American Statistician 35(4) 243: n ~ ((z_.975 + z_.8) / d)^2 +
  // z_.975^2 / 2 = 7.849 / d^2 + 1.92; for d = 0.1, 786.8; the exact answer is 787 (power
  // 0.80010 at 787, 0.79960 at 786 by the same mpmath integration).
  const ReplicatesNeeded small = ReplicatesToResolve(1.0, 10.0);
  EXPECT_EQ(small.n, 787);
  EXPECT_NEAR(small.n, 7.849 / 0.01 + 1.92, 1.0);
}

TEST(PairedDifference, AHugeSpreadSaysMoreThanTheCap) {
  // d = 1e-3 needs about 7.85e6 pairs, past the search's cap.
  const ReplicatesNeeded r = ReplicatesToResolve(0.01, 10.0);
  EXPECT_EQ(r.kind, ReplicatesNeeded::Kind::kMoreThan);
  EXPECT_EQ(r.Text(), "more than " + std::to_string(kMaxReplicatesNeeded));
}

TEST(PairedDifference, BadInputIsRefused) {
  const std::vector<double> two = {1.0, 2.0}, three = {1.0, 2.0, 3.0};
  EXPECT_THROW(ComparePaired(two, three), std::invalid_argument);
  const std::vector<double> nan = {1.0, std::nan("")};
  EXPECT_THROW(ComparePaired(two, nan), std::invalid_argument);
  EXPECT_THROW(ReplicatesToResolve(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(ReplicatesToResolve(5.0, -1.0), std::invalid_argument);
  EXPECT_THROW(PairedTestPower(1, 1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
