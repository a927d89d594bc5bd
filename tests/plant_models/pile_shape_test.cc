#include "plant_models/pile/pile_shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace sampleline::plant {
namespace {

constexpr double kRepose = 29.0 * std::numbers::pi / 180.0;

TEST(BurdenShape, StillBeltGivesTheConeOfRepose) {
  // No belt travel: a cone, V = (pi / 3) tan(phi) r^3, so r = (3 V / (pi tan phi))^(1/3);
  // 1.325 L (the original increment) gives r = 0.1318 m and a 0.264 m burden.
  const double v = 2.2531 / 1700.0;
  const BurdenShape s = ShapeBurden(v, kRepose, 0.0, 3.5, 0.30, 40);
  const double r = std::cbrt(3.0 * v / (std::numbers::pi * std::tan(kRepose)));
  EXPECT_NEAR(s.radius_m, r, 1e-12);
  EXPECT_NEAR(s.length_m, 2.0 * r, 1e-12);
  EXPECT_FALSE(s.full_width);
}

TEST(BurdenShape, MovingBeltDrawsARidgeAndConservesVolume) {
  // Original settings (config.h): l = 0.03 m/s * 3.5 s = 0.105 m; the volume equation
  // (pi / 3) tan(phi) r^3 + tan(phi) r^2 l = V must hold for the returned r, and the
  // burden is 2 r + l long with its front r + l ahead of the landing point.
  const double v = 2.2531 / 1700.0;
  const BurdenShape s = ShapeBurden(v, kRepose, 0.03, 3.5, 0.30, 40);
  const double t = std::tan(kRepose);
  const double r = s.radius_m;
  EXPECT_NEAR(std::numbers::pi / 3.0 * t * r * r * r + t * r * r * 0.105, v, 1e-12 * v);
  EXPECT_NEAR(s.length_m, 2.0 * r + 0.105, 1e-12);
  EXPECT_NEAR(s.front_offset_m, r + 0.105, 1e-12);
  EXPECT_NEAR(r, 0.1054, 5e-4);  // the figure config.h's derivation uses
}

TEST(BurdenShape, ColumnsSumToOneAndAreSymmetric) {
  // Two half cones joined by a ridge: mirror-symmetric, so column i and column n-1-i
  // carry the same mass; the ridge columns carry the most.
  const BurdenShape s = ShapeBurden(1.3e-3, kRepose, 0.03, 3.5, 0.30, 40);
  const double total = std::accumulate(s.column_fraction.begin(), s.column_fraction.end(), 0.0);
  EXPECT_NEAR(total, 1.0, 1e-14);
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_NEAR(s.column_fraction[i], s.column_fraction[39 - i], 1e-12);
  }
  EXPECT_LT(s.column_fraction.front(), s.column_fraction[19]);
}

TEST(BurdenShape, TooWideForTheBeltSpreadsAcrossIt) {
  // 20 L cannot form a cone within 0.30 m (r would be about 0.29 m): a full-width prism, whose
  // long section h (l + h / tan phi) = V / b.
  const double v = 0.020;
  const BurdenShape s = ShapeBurden(v, kRepose, 0.03, 3.5, 0.30, 40);
  EXPECT_TRUE(s.full_width);
  const double h = s.height_m;
  EXPECT_NEAR(h * (0.105 + h / std::tan(kRepose)), v / 0.30, 1e-12);
}

TEST(BurdenShape, DistributeColumnsConservesEveryClass) {
  const BurdenShape s = ShapeBurden(1.3e-3, kRepose, 0.03, 3.5, 0.30, 17);
  const PerClass m = {0.5, 0.5, 0.7, 0.3, 0.1};
  const auto cols = DistributeColumns(s, m);
  for (std::size_t j = 0; j < m.size(); ++j) {
    double sum = 0.0;
    for (const auto& c : cols) sum += c[j];
    EXPECT_NEAR(sum, m[j], 1e-15);
  }
  EXPECT_THROW(ShapeBurden(0.0, kRepose, 0.03, 3.5, 0.3, 10), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
