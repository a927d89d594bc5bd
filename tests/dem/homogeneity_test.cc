#include "tests/dem/homogeneity.h"

#include <gtest/gtest.h>

#include <vector>

namespace sampleline::dem::testing {
namespace {

TEST(HomogeneityTest, CriticalValuesMatchTheTables) {
  // Upper 0.05 / 0.01 / 0.001 points of chi-square with 2 and 4 degrees of freedom
  // (Abramowitz and Stegun, table 26.8).
  EXPECT_NEAR(ChiSquareCritical(0.05, 2), 5.991, 1e-3);
  EXPECT_NEAR(ChiSquareCritical(0.05, 4), 9.488, 1e-3);
  EXPECT_NEAR(ChiSquareCritical(0.01, 4), 13.277, 1e-3);
  EXPECT_NEAR(ChiSquareCritical(0.001, 4), 18.467, 1e-3);
}

TEST(HomogeneityTest, NoncentralityZeroIsTheCentralDistribution) {
  EXPECT_NEAR(NoncentralChiSquareCdfEven(9.488, 4, 0.0), 0.95, 1e-4);
  // Mean of the noncentral chi-square is k + lambda: for a large lambda the median is near it.
  EXPECT_NEAR(NoncentralChiSquareCdfEven(4.0 + 100.0, 4, 100.0), 0.5, 0.03);
}

TEST(HomogeneityTest, PowerAgreesWithASimulatedTable) {
  // 600 spheres per class, p = 0.48, one class at 0.8 p, alpha = 0.01: a 4000-draw binomial
  // simulation of the 2 x 5 table rejected in 82.9 % of draws (standard error 0.6 %).
  const double power = HomogeneityPower(std::vector<double>(5, 600.0), 0.48, 0.8, 0.01);
  EXPECT_NEAR(power, 0.829, 0.02);
  // No effect: the power is the level.
  EXPECT_NEAR(HomogeneityPower(std::vector<double>(5, 600.0), 0.48, 1.0, 0.01), 0.01, 1e-6);
}

TEST(HomogeneityTest, PearsonStatisticOfAKnownTable) {
  // 2 x 2: sampled {10, 20}, rejected {20, 10}: expected 15 everywhere, chi-square
  // 4 x 25 / 15 = 6.667.
  EXPECT_NEAR(PearsonChiSquare({10, 20}, {20, 10}), 100.0 / 15.0, 1e-12);
  EXPECT_EQ(PearsonChiSquare({10, 20}, {10, 20}), 0.0);
}

}  // namespace
}  // namespace sampleline::dem::testing
