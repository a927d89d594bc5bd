// The trajectory spread at the transfer from belt 1 onto belt 2 (issue 14 item 3): the
// pile's segregated layers thrown off belt 1's head pulley with the HeadPulleyDischarge
// physics, each class's mean landing point along belt 2, against the pile's length there.
// The figures are in docs/segregation.md ("Trajectory segregation at the pulleys"); the
// test holds them to their analytic bounds.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dem/head_pulley_discharge.h"
#include "plant_models/pile/pile_shape.h"
#include "plant_models/pile/segregation.h"

namespace sampleline::dem {
namespace {

struct TransferSpread {
  std::vector<double> landing_m;        // per class: mass-mean landing x past the pulley axis
  double pile_on_belt_2_m = 0.0;        // the pile's length once stretched onto belt 2
  double peak_m = 0.0;                  // the highest column's section at belt 1's head
  std::vector<double> mean_position_m;  // per class, in the pile on belt 2 (segregation)
};

// The pile at belt 1's head as the line carries it (belts.cc): laid by the primary
// cutter's discharge (3.5 s), heaped, ridden (L1 - front offset) / v1 on belt 1; then
// each cell's class mass thrown off the pulley from its layer's band of its column's
// section (the same section as the segregation model's: equal-area layers of a triangle
// at the angle of repose on the 0.3 m belt), the band's mean landing x by quadrature.
TransferSpread Spread(double increment_kg, double v1) {
  const plant::LineConfig line;
  const plant::MaterialConfig& mat = line.material;
  plant::PerClass kg;
  for (const plant::SizeClass& c : mat.classes) kg.push_back(increment_kg * c.mass_fraction);
  const double width = line.belts.belt_1.width_m;
  const plant::BurdenShape shape = plant::ShapeBurden(
      increment_kg / mat.bulk_density_kg_per_m3, mat.repose_angle_rad, v1,
      line.primary.discharge_duration_s, width, line.belts.segregation.grid_cells);
  plant::PileSegregation pile(line.belts.segregation, mat);
  pile.Lay(shape.length_m, width, plant::DistributeColumns(shape, kg));
  pile.FormHeap(line.primary.discharge_duration_s);
  pile.Evolve((line.belts.belt_1.length_m - shape.front_offset_m) / v1,
              pile.parameters().belt_shear_rate_1_per_s);
  // Belt 1's head pulley: assumed the same 0.1 m drum as belt 2's (dem_config.h); the
  // drop onto belt 2 assumed 0.3 m (the study gives none; at these speeds the throw is
  // under 0.1 mm, so the drop hardly matters).
  DischargeConfig c;
  c.belt_speed_m_per_s = v1;
  c.belt_width_m = width;
  const HeadPulleyDischarge pulley(c, mat, 0.3);
  const double dx = pile.length_m() / pile.columns();
  TransferSpread out;
  out.landing_m.assign(mat.classes.size(), 0.0);
  const plant::PerClass total = pile.TotalMass();
  const int nz = pile.layers();
  const int q = 40;  // quadrature points per direction in a band
  const std::vector<plant::PerClass> columns = pile.ColumnMass();
  for (int i = 0; i < pile.columns(); ++i) {
    double column_kg = 0.0;
    for (double m : columns[static_cast<std::size_t>(i)]) column_kg += m;
    const double flow = column_kg * v1 / dx;  // the section A = M / (rho dx)
    const BedSection b = pulley.Bed(flow);
    out.peak_m = std::max(out.peak_m, b.peak_height_m);
    for (int k = 0; k < nz; ++k) {
      const plant::PerClass cell = pile.CellMass(i, k);
      for (std::size_t j = 0; j < cell.size(); ++j) {
        if (cell[j] <= 0.0) continue;
        const double r = 0.5 * mat.classes[j].diameter_m;
        double x = 0.0;
        for (int a = 0; a < q; ++a) {
          const double z = b.HeightBelowArea((k + (a + 0.5) / q) / nz);
          const double half = b.HalfChord(z);
          for (int e = 0; e < q; ++e) {
            const double y = -half + (e + 0.5) * 2.0 * half / q;
            const double h = b.HeightAt(y);
            const double zeta =
                r + (h > 0.0 ? std::min(1.0, z / h) : 0.0) * std::max(0.0, h - 2.0 * r);
            x += pulley.Trajectory(zeta, y).x_m;
          }
        }
        out.landing_m[j] += cell[j] / total[j] * x / (q * q);
      }
    }
  }
  pile.Transfer(line.belts.belt_2.speed_m_per_s / v1, line.belts.transfer_time_s);
  out.pile_on_belt_2_m = pile.length_m();
  out.mean_position_m = pile.ClassMeanPosition();
  return out;
}

TEST(TransferTrajectoryTest, LandingSpreadBySizeIsSmallAgainstThePileOnBelt2) {
  // Original (2.253 kg, belt 1 at 3 cm/s) and improved (2.451 kg, 1.5 cm/s), the study.
  for (const auto& [kg, v1] : {std::pair{2.253, 0.03}, std::pair{2.451, 0.015}}) {
    const TransferSpread s = Spread(kg, v1);
    const auto [lo, hi] = std::minmax_element(s.landing_m.begin(), s.landing_m.end());
    const double spread = *hi - *lo;
    // How far apart segregation itself puts the finest and the coarsest class's means.
    const double separation = std::fabs(s.mean_position_m.back() - s.mean_position_m.front());
    std::printf("v1 %.3f m/s: landing x per class (mm):", v1);
    for (double x : s.landing_m) std::printf(" %.2f", 1e3 * x);
    std::printf(
        "; spread %.2f mm, peak %.1f mm, pile on belt 2 %.3f m (%.2f %%), class mean "
        "positions there (mm):",
        1e3 * spread, 1e3 * s.peak_m, s.pile_on_belt_2_m, 100.0 * spread / s.pile_on_belt_2_m);
    for (double x : s.mean_position_m) std::printf(" %.1f", 1e3 * x);
    std::printf(" (fine-coarse %.1f mm: the spread is %.1f %% of it)\n", 1e3 * separation,
                100.0 * spread / separation);
    // Coarse ride higher (the segregated pile), so the coarsest class lands farthest.
    EXPECT_EQ(hi - s.landing_m.begin(), static_cast<long>(s.landing_m.size()) - 1);
    // At these speeds omega^2 R / g < 1e-4: the bed leaves at the pulley's front and falls
    // nearly vertically, so a particle lands about its height above the belt beyond the
    // axis + R: the spread between class means is at most the section's peak height.
    EXPECT_GT(spread, 0.0);
    EXPECT_LT(spread, s.peak_m);
    // Against the pile stretched onto belt 2 (>= 1 m) the spread is below 2 %.
    EXPECT_LT(spread, 0.02 * s.pile_on_belt_2_m);
  }
}

}  // namespace
}  // namespace sampleline::dem
