#include "dem/lab/heap_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace sampleline::dem {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A cone of 2.5 mm grains resting on its surface: every grain's top on z = h - tan(a) r
// (packed densely enough that every cell of the 3.75 mm x 8-sector grid holds some), with
// the interior filled below the surface so the rings hold buried grains too.
std::vector<SettledGrain> Cone(double angle_rad, double radius_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double rg = 1.25e-3;
  const double h = radius_m * std::tan(angle_rad);
  std::vector<SettledGrain> out;
  for (int i = 0; i < 6000; ++i) {
    const double r = radius_m * std::sqrt(unit(rng));
    const double phi = 2.0 * std::numbers::pi * unit(rng);
    const double top = h - std::tan(angle_rad) * r;
    const double depth = i % 2 == 0 ? 0.0 : unit(rng) * top;  // half at the surface
    out.push_back({r * std::cos(phi), r * std::sin(phi), std::max(rg, top - rg - depth), rg});
  }
  return out;
}

TEST(HeapSurfaceTest, AConeGivesItsAngle) {
  // A heap-sized cone (radius 56 mm: 2000 of the plant's particles at 29 deg). The cells'
  // highest tops lie at each cell's inner edge, a constant offset along the flank that does
  // not change the slope: within 0.5 deg (the cells' sampling of 6000 random points).
  for (double a : {20.0, 29.0, 40.0}) {
    const HeapSurface s = MeasureHeapSurface(Cone(a * kDeg, 0.056, 3), {});
    EXPECT_NEAR(s.angle_rad / kDeg, a, 0.5) << a;
    EXPECT_EQ(s.sector_angle_rad.size(), 8u) << a;
    EXPECT_LT(s.standard_error_rad / kDeg, 0.5) << a;
    // Height 56 mm x tan(a); the highest ring sits within one ring width of the apex.
    EXPECT_NEAR(s.height_m, 0.056 * std::tan(a * kDeg), 3.75e-3 * std::tan(a * kDeg) + 1e-4);
    EXPECT_GE(s.fitted_rings.size(), 5u) << a;
  }
}

TEST(HeapSurfaceTest, ACoarseSphereOnTheFlankMovesOneCellNotTheAngle) {
  // Three 15 mm spheres resting on the outer flank of a 29 deg cone (tops 15 mm above the
  // bed), in different rings and sectors: each is one cell of eight in its ring, so the
  // ring medians do not see them (within the 0.5 deg of the clean cone); the highest particle
  // per ring (the estimator of 2026-12-15) does: its line bends by more than 2 deg (measured
  // here: see the printout).
  const double a = 29.0 * kDeg;
  std::vector<SettledGrain> g = Cone(a, 0.056, 3);
  const double h = 0.056 * std::tan(a);
  const double coarse[][2] = {{0.027, 0.3}, {0.031, 2.5}, {0.035, 4.4}};
  for (const auto& c : coarse) {
    const double r = c[0];
    g.push_back({r * std::cos(c[1]), r * std::sin(c[1]), h - std::tan(a) * r + 7.5e-3, 7.5e-3});
  }
  const HeapSurface s = MeasureHeapSurface(g, {});
  std::printf("with three coarse spheres: median-ring cone %.2f deg, ring max %.2f deg\n",
              s.angle_rad / kDeg, s.ring_max_angle_rad / kDeg);
  EXPECT_NEAR(s.angle_rad / kDeg, 29.0, 0.5);
  EXPECT_GT(std::fabs(s.ring_max_angle_rad / kDeg - 29.0), 2.0);
}

TEST(HeapSurfaceTest, AFlatBedHasNoFlank) {
  // A single layer of grains: height one grain, under the 5 mm foot height: no band, angle
  // 0 and no sector angles (what "no flank" means, rather than a fitted 0 deg slope).
  std::vector<SettledGrain> g;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) g.push_back({i * 2.5e-3, j * 2.5e-3, 1.25e-3, 1.25e-3});
  }
  const HeapSurface s = MeasureHeapSurface(g, {});
  EXPECT_EQ(s.angle_rad, 0.0);
  EXPECT_TRUE(s.fitted_rings.empty());
  EXPECT_TRUE(s.sector_angle_rad.empty());
}

TEST(HeapSurfaceTest, BadOptionsAreRejected) {
  HeapSurfaceOptions o;
  o.sectors = 0;
  EXPECT_THROW(MeasureHeapSurface({}, o), std::invalid_argument);
  o = {};
  o.band_low = 0.8;
  o.band_high = 0.2;
  EXPECT_THROW(MeasureHeapSurface({}, o), std::invalid_argument);
  o = {};
  o.ring_width_m = 0.0;
  EXPECT_THROW(MeasureHeapSurface({}, o), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::dem
