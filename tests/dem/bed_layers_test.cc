// The bed's layering at belt 2's head pulley (issue 14 item 3): particles drawn in their
// layer's band of the section, so what rides on top leaves earlier and lands farther.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "dem/head_pulley_discharge.h"
#include "dem/stream_generator.h"
#include "tests/dem/pass_fixtures.h"

namespace sampleline::dem {
namespace {

HeadPulleyDischarge Plant() {
  // Belt 2 at 0.1 m/s, the assumed 0.1 m pulley and 0.3 m drop (dem_config.h).
  return HeadPulleyDischarge(DischargeConfig{}, plant::MaterialConfig{}, 0.3);
}

/// Area of a section below height z, by the midpoint rule across the belt (m2).
double AreaBelow(const BedSection& b, double z) {
  double area = 0.0;
  const int n = 200000;
  const double dy = 2.0 * b.half_width_m / n;
  for (int i = 0; i < n; ++i) {
    area += std::min(z, b.HeightAt(-b.half_width_m + (i + 0.5) * dy)) * dy;
  }
  return area;
}

TEST(BedLayersTest, LayersAreBandsOfEqualAreaOfTheSection) {
  const HeadPulleyDischarge d = Plant();
  // The reference 0.21 kg/s (a triangle) and 20 kg/s (fills the belt: a trapezoid).
  for (double flow : {0.21, 20.0}) {
    const BedSection b = d.Bed(flow);
    EXPECT_EQ(b.HeightBelowArea(0.0), 0.0);
    EXPECT_NEAR(b.HeightBelowArea(1.0), b.peak_height_m, 1e-15);
    for (double u : {0.1, 0.25, 0.5, 0.9}) {
      const double z = b.HeightBelowArea(u);
      // The midpoint rule over 2e5 strips: error ~1e-9 of the area.
      EXPECT_NEAR(AreaBelow(b, z), u * b.area_m2, 1e-6 * b.area_m2) << flow << " " << u;
      // The chord at z is where the section's height is z (above the edge height).
      if (z > b.edge_height_m) {
        EXPECT_NEAR(b.HeightAt(b.HalfChord(z)), z, 1e-12);
      }
    }
  }
}

TEST(BedLayersTest, TheWholeSectionAsOneBandIsTheMixedDraw) {
  // DrawInBand over [0, 1] has Draw's distribution (uniform by area, zeta a radius off
  // the belt and the surface): the means and sds of the landing x and of |y| agree within
  // 4 standard errors of their difference (20000 draws each).
  const HeadPulleyDischarge d = Plant();
  std::mt19937_64 a(1), b(2);
  const int n = 20000;
  double sx[2] = {0, 0}, sxx[2] = {0, 0}, sy[2] = {0, 0}, syy[2] = {0, 0};
  for (int i = 0; i < n; ++i) {
    const DischargePoint p[2] = {d.Draw(0.21, 0.0025, a), d.DrawInBand(0.21, 0.0025, 0.0, 1.0, b)};
    for (int k = 0; k < 2; ++k) {
      sx[k] += p[k].x_m;
      sxx[k] += p[k].x_m * p[k].x_m;
      sy[k] += std::fabs(p[k].y_m);
      syy[k] += p[k].y_m * p[k].y_m;
    }
  }
  const auto mean = [&](const double* s, int k) { return s[k] / n; };
  const auto sd = [&](const double* s, const double* ss, int k) {
    return std::sqrt(ss[k] / n - mean(s, k) * mean(s, k));
  };
  const double se_x = std::sqrt(2.0 / n) * sd(sx, sxx, 0);
  const double se_y = std::sqrt(2.0 / n) * sd(sy, syy, 0);
  EXPECT_NEAR(mean(sx, 1), mean(sx, 0), 4.0 * se_x);
  EXPECT_NEAR(mean(sy, 1), mean(sy, 0), 4.0 * se_y);
  // The sd's standard error is about sd / sqrt(2 n) for these near-uniform shapes.
  EXPECT_NEAR(sd(sx, sxx, 1), sd(sx, sxx, 0), 4.0 * sd(sx, sxx, 0) / std::sqrt(n));
}

/// Expected landing x (belt frame) of a particle of radius r drawn in band [lo, hi]:
/// the trajectory averaged over the band by quadrature (midpoint rule in the area
/// fraction and across the chord, 400 x 400).
double ExpectedX(const HeadPulleyDischarge& d, double flow, double r, double lo, double hi) {
  const BedSection b = d.Bed(flow);
  const int n = 400;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = b.HeightBelowArea(lo + (i + 0.5) * (hi - lo) / n);
    const double c = b.HalfChord(z);
    for (int k = 0; k < n; ++k) {
      const double y = -c + (k + 0.5) * 2.0 * c / n;
      const double h = b.HeightAt(y);
      const double zeta = r + (h > 0.0 ? std::min(1.0, z / h) : 0.0) * std::max(0.0, h - 2.0 * r);
      sum += d.Trajectory(zeta, y).x_m;
    }
  }
  return sum / (n * n);
}

TEST(BedLayersTest, CoarseOnTopLandFartherByTheTrajectoryDifference) {
  // Ten layers; the coarse (15 mm) all in the top one, the fines (2.5 mm) all in the
  // bottom one. The difference of their mean landing x is the trajectory's between the two
  // bands: computed by quadrature (ExpectedX), matched by 20000 draws each within 4
  // standard errors. At 0.1 m/s the bed falls off the pulley's front nearly vertically, so
  // the difference is about the bands' height difference: 13.2 mm here (> 10 mm).
  const HeadPulleyDischarge d = Plant();
  std::mt19937_64 rng(5);
  const int n = 20000;
  double coarse = 0.0, fine = 0.0, coarse2 = 0.0, fine2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double xc = d.DrawInBand(0.21, 0.0075, 0.9, 1.0, rng).x_m;
    const double xf = d.DrawInBand(0.21, 0.00125, 0.0, 0.1, rng).x_m;
    coarse += xc;
    fine += xf;
    coarse2 += xc * xc;
    fine2 += xf * xf;
  }
  coarse /= n;
  fine /= n;
  const double se = std::sqrt((coarse2 / n - coarse * coarse + fine2 / n - fine * fine) / n);
  const double expected =
      ExpectedX(d, 0.21, 0.0075, 0.9, 1.0) - ExpectedX(d, 0.21, 0.00125, 0.0, 0.1);
  EXPECT_NEAR(coarse - fine, expected, 4.0 * se);
  EXPECT_GT(expected, 0.010);
  std::printf("coarse on top land %.2f mm beyond the fines (computed %.2f mm, se %.2f mm)\n",
              1e3 * (coarse - fine), 1e3 * expected, 1e3 * se);
}

TEST(BedLayersTest, TheStreamDrawsEachClassFromItsLayerAndKeepsItsMass) {
  // Every class the same expected count, and a slow cutter (a 1.1 s window): ~20
  // particles of each class in the window.
  testing::PassSpec spec;
  spec.material = testing::EqualCountMaterial();
  spec.speed_m_per_s = 0.1;
  plant::CutterPassRequest mixed = testing::MakePass(spec);
  plant::CutterPassRequest layered = mixed;
  // Ten layers: fines (class 0) in the bottom one, the two coarsest in the top one, the
  // middle classes spread evenly.
  for (const plant::StreamSegment& seg : layered.stream.segments) {
    std::vector<plant::PerClass> bed(10, plant::PerClass(seg.flow_kg_per_s.size(), 0.0));
    for (std::size_t j = 0; j < seg.flow_kg_per_s.size(); ++j) {
      for (std::size_t k = 0; k < 10; ++k) {
        const bool here = j == 0 ? k == 0 : (j >= 3 ? k == 9 : true);
        bed[k][j] = here ? seg.flow_kg_per_s[j] / (j == 0 || j >= 3 ? 1.0 : 10.0) : 0.0;
      }
    }
    layered.stream.bed_layers_kg_per_s.push_back(bed);
  }
  StreamOptions o;
  o.model = StreamModel::kHeadPulley;
  kernel::RandomEngine r1(11), r2(11);
  const GeneratedStream a = GenerateStream(mixed, 0.0, {}, 0, r1, o);
  const GeneratedStream b = GenerateStream(layered, 0.0, {}, 0, r2, o);
  // The layering says where particles ride, not how many: the same particles and mass.
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.fed_kg, b.fed_kg);
  EXPECT_EQ(a.remainder_kg, b.remainder_kg);
  // Along the path (belt heading 0) the coarse of the top layer land beyond the fines of
  // the bottom one: the fines' highest point below the coarse's mean. (The outlet's wall
  // reflects the top layer's farthest throws, so the means differ by less than
  // CoarseOnTopLandFartherByTheTrajectoryDifference's 13.2 mm.)
  double fine_max = -1e9, coarse_mean = 0.0, mixed_coarse = 0.0;
  int coarse_n = 0, mixed_n = 0;
  for (const StreamParticle& p : b.particles) {
    if (p.class_index == 0) fine_max = std::max(fine_max, p.s_m);
    if (p.class_index >= 3) {
      coarse_mean += p.s_m;
      ++coarse_n;
    }
  }
  for (const StreamParticle& p : a.particles) {
    if (p.class_index >= 3) {
      mixed_coarse += p.s_m;
      ++mixed_n;
    }
  }
  ASSERT_GT(coarse_n, 20);
  coarse_mean /= coarse_n;
  mixed_coarse /= mixed_n;
  EXPECT_LT(fine_max, coarse_mean);
  EXPECT_GT(coarse_mean, mixed_coarse + 0.005);
  // A layer of the wrong class count is refused.
  layered.stream.bed_layers_kg_per_s[0][0].pop_back();
  kernel::RandomEngine r3(1);
  EXPECT_THROW(GenerateStream(layered, 0.0, {}, 0, r3, o), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::dem
