#include "plant_models/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace sampleline::plant {
namespace {

TEST(Statistics, StudentTQuantileMatchesTables) {
  // Printed tables: t(0.975, 2) = 4.303 (the study), t(0.975, 10) = 2.228,
  // t(0.975, 1) = 12.706; and the normal limit 1.960 for large dof.
  EXPECT_NEAR(StudentTQuantile(0.975, 2), 4.303, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 10), 2.228, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.706, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 1e6), 1.960, 5e-4);
  EXPECT_THROW(StudentTQuantile(1.0, 2), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(0.5, 0), std::invalid_argument);
}

TEST(Statistics, TriplicateByHand) {
  // Replicates 98, 100, 105 %: mean 101; deviations -3, -1, 4; sum of squares 26;
  // s^2 = 26 / 2 = 13; s = 3.60555; half-width = 4.303 * 3.60555 / sqrt(3) = 8.957.
  const std::vector<double> v = {98.0, 100.0, 105.0};
  const ReplicateStats s = ComputeReplicateStats(v);
  EXPECT_EQ(s.n, 3);
  EXPECT_NEAR(s.mean, 101.0, 1e-12);
  ASSERT_TRUE(s.variance && s.stddev && s.half_width);
  EXPECT_NEAR(*s.variance, 13.0, 1e-12);
  EXPECT_NEAR(*s.stddev, std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(*s.half_width, 4.303 * std::sqrt(13.0) / std::sqrt(3.0), 2e-3);
  EXPECT_NEAR(*s.low(), 101.0 - *s.half_width, 1e-12);
  EXPECT_NEAR(*s.high(), 101.0 + *s.half_width, 1e-12);
}

TEST(Statistics, SingleValueHasNoSpread) {
  // With n = 1 there is no n - 1 spread: s, s^2 and the interval are undefined.
  const std::vector<double> v = {99.0};
  const ReplicateStats s = ComputeReplicateStats(v);
  EXPECT_EQ(s.mean, 99.0);
  EXPECT_FALSE(s.stddev.has_value());
  EXPECT_FALSE(s.half_width.has_value());
  EXPECT_THROW(ComputeReplicateStats(std::vector<double>{}), std::invalid_argument);
}

TEST(Statistics, ExtractionStatsSkipMissingValues) {
  // Class 0 has three values (mean 100, s = 2 for 98, 100, 102); class 1 has two (one
  // replicate had no extraction for it): mean of 90 and 110 = 100, s = 14.142; class 2
  // has none: no statistics at all.
  const std::vector<Extraction> reps = {{98.0, 90.0, std::nullopt},
                                        {100.0, std::nullopt, std::nullopt},
                                        {102.0, 110.0, std::nullopt}};
  const auto stats = ExtractionStats(reps);
  ASSERT_EQ(stats.size(), 3u);
  ASSERT_TRUE(stats[0]);
  EXPECT_EQ(stats[0]->n, 3);
  EXPECT_NEAR(*stats[0]->stddev, 2.0, 1e-12);
  ASSERT_TRUE(stats[1]);
  EXPECT_EQ(stats[1]->n, 2);
  EXPECT_NEAR(stats[1]->mean, 100.0, 1e-12);
  EXPECT_NEAR(*stats[1]->stddev, std::sqrt(200.0), 1e-12);
  EXPECT_FALSE(stats[2].has_value());
}

TEST(Statistics, IntervalOfAnExtractionIsTruncatedAtZero) {
  // Issue 15: with n = 2 the lower limit went to -62.65 %. Replicates 10 % and 30 %:
  // mean 20, s = sqrt(((-10)^2 + 10^2) / 1) = 14.142, t(0.975, 1) = 12.706, half-width
  // 12.706 * 14.142 / sqrt(2) = 127.06: the symmetric lower limit -107.06 is impossible
  // for a mass ratio, so it is cut at the floor 0; the upper limit stays 147.06.
  const std::vector<double> v = {10.0, 30.0};
  const ReplicateStats s = ComputeReplicateStats(v, 0.95, /*floor=*/0.0);
  ASSERT_TRUE(s.half_width && s.low() && s.high());
  EXPECT_NEAR(*s.half_width, 127.06, 0.01);
  EXPECT_EQ(*s.low(), 0.0);
  EXPECT_TRUE(s.low_truncated());
  EXPECT_NEAR(*s.high(), 20.0 + *s.half_width, 1e-12);
  // Unbounded by default, as before: the symmetric limit.
  const ReplicateStats u = ComputeReplicateStats(v);
  EXPECT_NEAR(*u.low(), 20.0 - *u.half_width, 1e-12);
  EXPECT_FALSE(u.low_truncated());
  // A value below the floor is an error, not a statistic.
  EXPECT_THROW(ComputeReplicateStats(std::vector<double>{-1.0, 2.0}, 0.95, 0.0),
               std::invalid_argument);
  // ExtractionStats bounds every class at 0.
  const auto e = ExtractionStats({{10.0}, {30.0}});
  ASSERT_TRUE(e[0]);
  EXPECT_EQ(*e[0]->low(), 0.0);
}

}  // namespace
}  // namespace sampleline::plant
