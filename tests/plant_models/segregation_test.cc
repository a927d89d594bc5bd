// Tests of the pile segregation model (plant_models/pile/segregation.h, docs/segregation.md).
// Every expected number says where it comes from.

#include "plant_models/pile/segregation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "plant_models/pile/pile_shape.h"

namespace sampleline::plant {
namespace {

// The plant's primary increment: Q * A_p / V = (73 t/h = 20.28 kg/s) * 0.05 m / 0.45 m/s
// = 2.253 kg (the study's station 2).
constexpr double kIncrementKg = 73.0 / 3.6 * 0.05 / 0.45;

// A pile as the cutter's discharge lays it on belt 1: 12 columns over 0.12 m, the first
// and last three ramping up and down (the repose slopes at the pile's ends), each column
// with the feed make-up.
std::vector<PerClass> PlantPile(const MaterialConfig& material, int n = 12) {
  std::vector<double> shape(n);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    shape[i] = std::min({1.0, (i + 0.5) / 3.0, (n - i - 0.5) / 3.0});
    sum += shape[i];
  }
  std::vector<PerClass> columns(n, PerClass(material.classes.size()));
  for (int i = 0; i < n; ++i)
    for (std::size_t c = 0; c < material.classes.size(); ++c)
      columns[i][c] = kIncrementKg * shape[i] / sum * material.classes[c].mass_fraction;
  return columns;
}

// The default trip (the study, config.h defaults): heap formation under the discharge
// chute (one transfer time), belt 1 (0.60 m at 0.03 m/s = 20 s), the transfer onto belt 2
// (0.10 / 0.03 times faster), belt 2 (10.2 m at 0.10 m/s = 102 s).
void DefaultTrip(PileSegregation& pile) {
  const SampleBeltsConfig belts;
  const double shear = pile.parameters().belt_shear_rate_1_per_s;
  pile.FormHeap(belts.transfer_time_s);
  pile.Evolve(belts.belt_1.length_m / belts.belt_1.speed_m_per_s, shear);
  pile.Transfer(belts.belt_2.speed_m_per_s / belts.belt_1.speed_m_per_s, belts.transfer_time_s);
  pile.Evolve(belts.belt_2.length_m / belts.belt_2.speed_m_per_s, shear);
}

std::vector<double> AllCells(const PileSegregation& pile) {
  std::vector<double> out;
  for (int i = 0; i < pile.columns(); ++i)
    for (int k = 0; k < pile.layers(); ++k)
      for (double m : pile.CellMass(i, k)) out.push_back(m);
  return out;
}

double Sum(const PerClass& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

TEST(PileSegregationTest, ResolvesDocumentedDefaults) {
  const MaterialConfig material;
  const SegregationParameters p = PileSegregation::ResolveParameters({}, material);
  // Feed mass-mean diameter: 0.25*2.5 + 0.25*6.3 + 0.30*10 + 0.15*13.3 + 0.05*15 mm.
  const double mean_d = 0.007945;
  EXPECT_NEAR(p.mean_diameter_m, mean_d, 1e-12);
  // S0 = 0.26 * d_mean (Schlick et al. 2015 coefficient, docs "Parameters").
  EXPECT_NEAR(p.percolation_scale_m, 0.26 * mean_d, 1e-12);
  // k = 0.042 (Fan et al. 2014).
  EXPECT_DOUBLE_EQ(p.diffusion_scale, 0.042);
  // Belt: the documented calibration 0.05 1/s; transfer: I * sqrt(g / d) with I = 0.3.
  EXPECT_DOUBLE_EQ(p.belt_shear_rate_1_per_s, 0.05);
  EXPECT_NEAR(p.transfer_shear_rate_1_per_s, 0.3 * std::sqrt(9.81 / mean_d), 1e-9);
  // A configured value wins over the default.
  SegregationConfig config;
  config.percolation_scale_m = 0.001;
  config.diffusion_scale = 0.1;
  EXPECT_DOUBLE_EQ(PileSegregation::ResolveParameters(config, material).percolation_scale_m, 0.001);
  EXPECT_DOUBLE_EQ(PileSegregation::ResolveParameters(config, material).diffusion_scale, 0.1);
}

TEST(PileSegregationTest, RejectsBadInput) {
  const MaterialConfig material;
  SegregationConfig bad;
  bad.grid_cells = 0;
  EXPECT_THROW(PileSegregation(bad, material), std::invalid_argument);
  bad = {};
  bad.diffusion_scale = -1.0;
  EXPECT_THROW(PileSegregation(bad, material), std::invalid_argument);
  PileSegregation pile({}, material);
  EXPECT_THROW(pile.Evolve(1.0, 0.1), std::logic_error);  // before Lay
  EXPECT_THROW(pile.Lay(0.0, 0.3, PlantPile(material)), std::invalid_argument);
  EXPECT_THROW(pile.Lay(0.1, 0.3, {PerClass(3, 1.0)}), std::invalid_argument);  // 3 != 5
  EXPECT_THROW(pile.Lay(0.1, 0.3, {PerClass{1.0, -1.0, 0.0, 0.0, 0.0}}), std::invalid_argument);
  pile.Lay(0.12, 0.3, PlantPile(material));
  EXPECT_THROW(pile.Evolve(-1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(pile.Evolve(1.0, -0.1), std::invalid_argument);
  EXPECT_THROW(pile.Transfer(0.0, 0.5), std::invalid_argument);
}

TEST(PileSegregationTest, LayRemapsColumnsConservatively) {
  const MaterialConfig material;
  PileSegregation pile({}, material);
  const auto laid = PlantPile(material, 7);  // 7 input columns onto the 40 grid columns
  pile.Lay(0.12, 0.3, laid);
  EXPECT_EQ(pile.columns(), 40);
  const PerClass total = pile.TotalMass();
  for (std::size_t c = 0; c < total.size(); ++c) {
    double expected = 0.0;
    for (const auto& col : laid) expected += col[c];
    EXPECT_NEAR(total[c], expected, 1e-14 * expected);  // conservation, round-off only
  }
  // Each input column has the feed make-up, so every grid column (a blend of input
  // columns) has it too, up to round-off.
  for (const auto& col : pile.ColumnMass()) {
    const double m = Sum(col);
    for (std::size_t c = 0; c < col.size(); ++c)
      EXPECT_NEAR(col[c] / m, material.classes[c].mass_fraction, 1e-13);
  }
}

TEST(PileSegregationTest, CrossSectionFollowsTheAngleOfRepose) {
  const MaterialConfig material;
  const double tan_repose = std::tan(material.repose_angle_rad);
  SegregationConfig config;
  config.grid_cells = 2;
  PileSegregation pile(config, material);
  const double length = 1.0, width = 0.3;
  // Column 0: 5 kg over 0.5 m: section area A = 5 / 1700 / 0.5 = 5.88e-3 m^2, below the
  // belt-wide triangle's w^2 tan(29 deg) / 4 = 1.247e-2 m^2: a triangle, h = sqrt(A tan).
  // Column 1: 20 kg: A = 2.353e-2 m^2 > 1.247e-2: the belt-wide triangle (h = w tan / 2)
  // on a belt-wide rectangle of height (A - A_max) / w.
  pile.Lay(length, width, {PerClass{5.0, 0, 0, 0, 0}, PerClass{20.0, 0, 0, 0, 0}});
  const double a0 = 5.0 / 1700.0 / 0.5, a1 = 20.0 / 1700.0 / 0.5;
  const double a_max = width * width * tan_repose / 4.0;
  EXPECT_NEAR(pile.ColumnHeight(0), std::sqrt(a0 * tan_repose), 1e-12);
  EXPECT_NEAR(pile.ColumnHeight(1), width * tan_repose / 2.0 + (a1 - a_max) / width, 1e-12);
  // A transfer that stretches the pile 4x quarters the section: the triangle's height
  // halves (h ~ sqrt(A)).
  const double h0 = pile.ColumnHeight(0);
  pile.Transfer(4.0, 0.0);
  EXPECT_NEAR(pile.length_m(), 4.0 * length, 1e-15);
  EXPECT_NEAR(pile.ColumnHeight(0), h0 / 2.0, 1e-12);
}

// Conservation: every flux is added to one cell and taken from its neighbour, and the
// pile's boundary carries none, so the ODE conserves each class exactly; CVODE's linear
// multistep updates conserve linear invariants up to round-off. 1e-12 relative leaves a
// margin of ~1e3 over the accumulated round-off of ~1e3 steps on ~2e3 cells.
TEST(PileSegregationTest, ConservesEveryClassThroughTheTrip) {
  const MaterialConfig material;
  for (bool bdf : {false, true}) {
    SegregationOptions options;
    options.bdf_banded = bdf;
    SegregationConfig config;
    if (bdf) {  // the banded LU is ~10x dearer: a coarser grid keeps the test quick
      config.grid_cells = 20;
      config.grid_layers = 6;
    }
    PileSegregation pile(config, material, options);
    pile.Lay(0.12, 0.3, PlantPile(material));
    const PerClass before = pile.TotalMass();
    DefaultTrip(pile);
    const PerClass after = pile.TotalMass();
    for (std::size_t c = 0; c < before.size(); ++c)
      EXPECT_NEAR(after[c], before[c], 1e-12 * before[c]) << "class " << c << " bdf " << bdf;
    EXPECT_GT(pile.cvode_steps(), 0);
  }
}

// Each cell's total is invariant too (the pile keeps its shape): percolation swaps equal
// volumes, diffusion of concentrations that sum to 1 (they are normalised by the cell's
// current total) moves no net volume, and the circulation is divergence-free with upwind
// concentrations summing to 1. So the sum of a cell's derivatives is zero for any state,
// a linear invariant kept to round-off: 1e-12 of the mean cell mass, as for the classes.
TEST(PileSegregationTest, KeepsEachCellsVolume) {
  const MaterialConfig material;
  PileSegregation pile({}, material);
  pile.Lay(0.12, 0.3, PlantPile(material));
  std::vector<double> before;
  for (int i = 0; i < pile.columns(); ++i)
    for (int k = 0; k < pile.layers(); ++k) before.push_back(Sum(pile.CellMass(i, k)));
  DefaultTrip(pile);
  const double mean_cell = kIncrementKg / (pile.columns() * pile.layers());
  int j = 0;
  for (int i = 0; i < pile.columns(); ++i)
    for (int k = 0; k < pile.layers(); ++k, ++j)
      EXPECT_NEAR(Sum(pile.CellMass(i, k)), before[j], 1e-12 * mean_cell);
}

// One size: with every class the same diameter, ln(d_b / d_a) = 0, so no percolation.
// The laid make-up is the same in every cell, so diffusion (driven by concentration
// differences) and the divergence-free circulation (carrying the same concentrations in
// and out) have nothing to move: the exact solution is the laid field, and every
// derivative is zero up to round-off. BDF damps round-off (it is stable for this
// dissipative system at any step), so the field stays to 1e-12 relative (the bound the
// conservation test uses). Adams runs at steps where the transport's fastest modes sit at
// the edge of its stability region; there round-off grows until the local error test
// (rtol 1e-6, atol 1e-9 of the mean cell mass) catches it, so it is bounded by the
// tolerance: 1e-5 relative over the trip's few hundred steps.
TEST(PileSegregationTest, SingleSizeDoesNotSegregate) {
  MaterialConfig material;
  for (auto& c : material.classes) c.diameter_m = 0.010;
  for (bool bdf : {true, false}) {
    SegregationOptions options;
    options.bdf_banded = bdf;
    SegregationConfig config;
    if (bdf) {  // as in the conservation test: a coarser grid for the dearer solver
      config.grid_cells = 20;
      config.grid_layers = 6;
    }
    PileSegregation pile(config, material, options);
    pile.Lay(0.12, 0.3, PlantPile(material));
    const auto before = AllCells(pile);
    DefaultTrip(pile);
    const auto after = AllCells(pile);
    ASSERT_EQ(before.size(), after.size());
    const double tolerance = bdf ? 1e-12 : 1e-5;
    for (std::size_t j = 0; j < before.size(); ++j)
      EXPECT_NEAR(after[j], before[j], tolerance * before[j]) << "entry " << j << " bdf " << bdf;
  }

  // One class: its concentration is exactly 1 in every cell, so every flux cancels
  // exactly and the field stays to round-off with either integrator.
  MaterialConfig single;
  single.classes = {{0.010, 1.0}};
  PileSegregation one({}, single);
  one.Lay(0.12, 0.3, PlantPile(single));
  const auto one_before = AllCells(one);
  DefaultTrip(one);
  const auto one_after = AllCells(one);
  for (std::size_t j = 0; j < one_before.size(); ++j)
    EXPECT_NEAR(one_after[j], one_before[j], 1e-12 * one_before[j]);
}

// Zero shear rate: every rate in the model is proportional to it (percolation S0 * rate,
// diffusion k * rate * d^2, surface speed ratio * rate * depth), so the right-hand side
// is identically zero and the state is unchanged (the only change allowed is the
// rounding of the kg -> scaled -> kg conversion, a few ulp).
TEST(PileSegregationTest, ZeroShearRateChangesNothing) {
  const MaterialConfig material;
  SegregationOptions options;
  options.belt_surface_speed_ratio = 1.0;  // would circulate if the rate were not zero
  PileSegregation pile({}, material, options);
  pile.Lay(0.12, 0.3, PlantPile(material));
  pile.FormHeap(0.5);  // a segregated field, so that any motion would show
  const auto before = AllCells(pile);
  pile.Evolve(120.0, 0.0);
  const auto after = AllCells(pile);
  for (std::size_t j = 0; j < before.size(); ++j)
    EXPECT_NEAR(after[j], before[j], 4e-16 * before[j]);
}

// With percolation and the pour's surface flow, the coarse classes end nearer the front:
// the surface layer, which percolation fills with coarse, flows to the front; the fines,
// sunk to the belt, return to the back. The polydisperse percolation velocity is monotone
// in ln(d / d_geometric_mean), so the classes' mean positions are ordered by size.
TEST(PileSegregationTest, CoarseArriveFirst) {
  const MaterialConfig material;
  PileSegregation pile({}, material);
  pile.Lay(0.12, 0.3, PlantPile(material));
  DefaultTrip(pile);
  const auto mean_x = pile.ClassMeanPosition();
  for (std::size_t c = 1; c < mean_x.size(); ++c)
    EXPECT_LT(mean_x[c], mean_x[c - 1]) << "class " << c << " is not ahead of class " << c - 1;
  // The first 10 % of the pile (what the first vezin increment takes) is richer in the two
  // coarse classes than the feed (0.15 + 0.05), and the last 10 % richer in the finest
  // class than the feed (0.25).
  const auto columns = pile.ColumnMass();
  const int n = pile.columns();
  const int tenth = n / 10;
  PerClass head(5, 0.0), tail(5, 0.0);
  for (int i = 0; i < tenth; ++i)
    for (int c = 0; c < 5; ++c) {
      head[c] += columns[i][c];
      tail[c] += columns[n - 1 - i][c];
    }
  EXPECT_GT((head[3] + head[4]) / Sum(head), 0.20);
  EXPECT_GT(tail[0] / Sum(tail), 0.25);
}

// Calibration check (docs/segregation.md, "Calibration"): the study says the first vezin
// increments are rich in coarse particles and the last ones hold almost only fines. The
// belt surface-flow ratio's default was chosen so that the plant's default trip, with the
// burden laid as the line lays it (pile_shape.h, 3.5 s discharge, belt 1 at 0.03 m/s),
// gives: the pile's last eighth by mass (about the last of the 8 increments) at least
// 80 % finer than 6.3 mm (the feed: 50 %), its first eighth at least 1.5 times the feed's
// 20 % of the two coarsest classes, and the fines' share rising from eighth to eighth.
TEST(PileSegregationTest, PlantTripMatchesThePlantsObservation) {
  const LineConfig line;
  const MaterialConfig& material = line.material;
  PerClass kg;
  for (const SizeClass& c : material.classes) kg.push_back(kIncrementKg * c.mass_fraction);
  const BeltConfig& b1 = line.belts.belt_1;
  const BurdenShape shape = ShapeBurden(
      kIncrementKg / material.bulk_density_kg_per_m3, material.repose_angle_rad, b1.speed_m_per_s,
      line.primary.discharge_duration_s, b1.width_m, line.belts.segregation.grid_cells);
  PileSegregation pile(line.belts.segregation, material);
  pile.Lay(shape.length_m, b1.width_m, DistributeColumns(shape, kg));
  const double shear = pile.parameters().belt_shear_rate_1_per_s;
  pile.FormHeap(line.primary.discharge_duration_s);
  pile.Evolve((b1.length_m - shape.front_offset_m) / b1.speed_m_per_s, shear);
  pile.Transfer(line.belts.belt_2.speed_m_per_s / b1.speed_m_per_s, line.belts.transfer_time_s);
  pile.Evolve(line.belts.belt_2.length_m / line.belts.belt_2.speed_m_per_s, shear);
  // Eighths by mass, front first (a column straddling a boundary is split pro rata).
  const auto columns = pile.ColumnMass();
  double total = 0.0;
  for (const auto& col : columns) total += Sum(col);
  std::vector<PerClass> eighth(8, PerClass(5, 0.0));
  double before = 0.0;
  for (const auto& col : columns) {
    const double m = Sum(col);
    double lo = before;
    const double hi = before + m;
    while (lo < hi && m > 0.0) {
      const int e = std::min(7, static_cast<int>(lo / total * 8.0));
      const double edge = std::min(hi, total * (e + 1) / 8.0);
      const double share = (edge > lo ? edge - lo : hi - lo) / m;
      for (int c = 0; c < 5; ++c) eighth[e][c] += share * col[c];
      lo = edge > lo ? edge : hi;
    }
    before = hi;
  }
  auto fines = [](const PerClass& v) { return (v[0] + v[1]) / Sum(v); };
  auto coarse = [](const PerClass& v) { return (v[3] + v[4]) / Sum(v); };
  EXPECT_GT(fines(eighth[7]), 0.80);
  EXPECT_GT(coarse(eighth[0]), 1.5 * 0.20);
  for (int e = 1; e < 8; ++e) EXPECT_GT(fines(eighth[e]), fines(eighth[e - 1])) << "eighth " << e;
}

// Vertical percolation alone does not reorder x: with the surface flow off, a pile laid
// mirror-symmetric about its middle stays symmetric (every mechanism left is symmetric
// under x -> L - x), so every class's mean position stays at L / 2.
TEST(PileSegregationTest, PercolationAloneKeepsTheXOrder) {
  const MaterialConfig material;
  SegregationOptions options;
  options.surface_flow = false;
  PileSegregation pile({}, material, options);
  pile.Lay(0.12, 0.3, PlantPile(material));  // symmetric ramps
  pile.FormHeap(0.5);
  pile.Evolve(100.0, pile.parameters().belt_shear_rate_1_per_s);
  for (double x : pile.ClassMeanPosition()) EXPECT_NEAR(x, 0.06, 1e-9);
  // ... while it did segregate vertically: the top layer of the middle column holds more
  // of the coarsest class than the laid 5 %.
  const PerClass top = pile.CellMass(pile.columns() / 2, pile.layers() - 1);
  EXPECT_GT(top[4] / Sum(top), 0.05);
}

double FineMinusCoarse(const PileSegregation& pile) {
  const auto x = pile.ClassMeanPosition();
  return x.front() - x.back();
}

// Mean layer index of the coarsest class minus that of the finest (layers hold equal
// volumes of their column, so this is a mass-weighted depth in volume coordinates).
double CoarseAboveFineLayers(const PileSegregation& pile) {
  double fine = 0.0, fine_mass = 0.0, coarse = 0.0, coarse_mass = 0.0;
  for (int i = 0; i < pile.columns(); ++i)
    for (int k = 0; k < pile.layers(); ++k) {
      const PerClass cell = pile.CellMass(i, k);
      fine += k * cell.front();
      fine_mass += cell.front();
      coarse += k * cell.back();
      coarse_mass += cell.back();
    }
  return coarse / coarse_mass - fine / fine_mass;
}

// Separation grows with time, as long as the field is still on its way from mixed to
// segregated. Along x: a pour lasts one slope run (PourRunTime), in which the surface
// travels about one slope length (0.16 m here, more than the 0.12 m pile's half length)
// and carries the coarse top from the middle to the front; the circulation would carry
// them down and back only later (the "circular pattern": the separation then overshoots
// and settles), so pours of 1/8, 1/4, 1/2 and 1 run time grow the separation. Vertically
// on the belt (no surface flow): the segregation time h / (S0 * rate * ln 6) is ~400 s
// for the 0.09 m pile, so 25 s to 200 s is on the way.
TEST(PileSegregationTest, DoublingTheDurationIncreasesSeparation) {
  const MaterialConfig material;
  std::vector<double> pour_separation;
  for (double fraction : {0.125, 0.25, 0.5, 1.0}) {
    PileSegregation pile({}, material);
    pile.Lay(0.12, 0.3, PlantPile(material));
    pile.FormHeap(fraction * pile.PourRunTime());
    pour_separation.push_back(FineMinusCoarse(pile));
  }
  EXPECT_GT(pour_separation.front(), 0.0);
  for (std::size_t j = 1; j < pour_separation.size(); ++j)
    EXPECT_GT(pour_separation[j], pour_separation[j - 1]) << "pour step " << j;

  SegregationOptions vertical_only;
  vertical_only.surface_flow = false;
  std::vector<double> belt_separation;
  for (double t : {25.0, 50.0, 100.0, 200.0}) {
    PileSegregation pile({}, material, vertical_only);
    pile.Lay(0.12, 0.3, PlantPile(material));
    pile.Evolve(t, pile.parameters().belt_shear_rate_1_per_s);
    belt_separation.push_back(CoarseAboveFineLayers(pile));
  }
  EXPECT_GT(belt_separation.front(), 0.0);
  for (std::size_t j = 1; j < belt_separation.size(); ++j)
    EXPECT_GT(belt_separation[j], belt_separation[j - 1]) << "belt step " << j;
}

// Pure diffusion of a step in 1-D against the erf solution: 200 columns, one layer (so
// no vertical flux and no circulation), two classes of one size (no percolation), class A
// in the front half and B in the back. D = k * rate * d^2 is uniform, so
// phi_A(x, t) = erfc((x - L/2) / l) / 2 with l = 2 sqrt(D t). The walls are 5 l away
// (image terms ~erfc(5) = 1.5e-12). Cell averages of the exact solution are compared.
// The semi-discrete scheme is second order in dx / l = 0.05: its error is
// ~0.1 (dx / l)^2 = 2.5e-4 (the constant from the step's fourth derivative scale), so
// 1e-3 bounds it, while a first-order (or wrong-D) result would miss by ~dx / l = 5e-2.
TEST(PileSegregationTest, DiffusionOfAStepMatchesErf) {
  MaterialConfig material;
  material.classes = {{0.005, 0.5}, {0.005, 0.5}};
  SegregationConfig config;
  config.grid_cells = 200;
  config.grid_layers = 1;
  SegregationOptions options;
  options.cross_section = SegregationOptions::CrossSection::kRectangular;
  PileSegregation pile(config, material, options);
  const double length = 1.0;
  std::vector<PerClass> laid(200);
  for (int i = 0; i < 200; ++i) laid[i] = i < 100 ? PerClass{0.1, 0.0} : PerClass{0.0, 0.1};
  pile.Lay(length, 0.3, laid);
  const double ell = 0.1 * length;
  const double t = 100.0;
  const double diffusivity = ell * ell / (4.0 * t);
  const double shear = diffusivity / (pile.parameters().diffusion_scale * 0.005 * 0.005);
  pile.Evolve(t, shear);
  auto integral_erfc = [](double u) {
    return u * std::erfc(u) - std::exp(-u * u) / std::sqrt(std::numbers::pi);
  };
  const double dx = length / 200;
  double max_error = 0.0;
  const auto columns = pile.ColumnMass();
  for (int i = 0; i < 200; ++i) {
    const double ua = (i * dx - length / 2) / ell, ub = ((i + 1) * dx - length / 2) / ell;
    const double exact = 0.5 * ell / dx * (integral_erfc(ub) - integral_erfc(ua));
    const double phi = columns[i][0] / (columns[i][0] + columns[i][1]);
    max_error = std::max(max_error, std::abs(phi - exact));
  }
  EXPECT_LT(max_error, 1e-3);
  EXPECT_GT(max_error, 0.0);  // a real comparison, not of an untouched field
}

// Two-class percolation against Gray & Thornton (2005): one column of 200 layers with a
// belt-wide rectangular section, no diffusion, no circulation, mixed at small-class
// fraction phi0 = 0.4. The model's flux of small downwards is q phi (1 - phi) with
// q = S0 * rate * ln(d_l / d_s); its solution has a pure-large layer growing down from
// the top (shock speed q (1 - phi0)) and a pure-small layer growing up from the belt
// (speed q phi0), until they meet at t = h / q. At t = h / (2 q) the small class's mean
// height is [zb^2 / 2 + phi0 (zt^2 - zb^2) / 2] / (phi0 h), zt = h - q (1 - phi0) t,
// zb = q phi0 t. The first-order monotone flux smears each shock over a few cells but
// conserves mass, so the first moment is within a cell height (h / 200) and the upper
// shock (where phi_small = phi0 / 2) within 3 cells.
TEST(PileSegregationTest, PercolationFrontsMatchGrayThornton) {
  MaterialConfig material;
  const double phi0 = 0.4;
  material.classes = {{0.005, phi0}, {0.010, 1.0 - phi0}};
  SegregationConfig config;
  config.grid_cells = 1;
  config.grid_layers = 200;
  SegregationOptions options;
  options.cross_section = SegregationOptions::CrossSection::kRectangular;
  options.diffusion = false;
  options.surface_flow = false;
  PileSegregation pile(config, material, options);
  const double h = 0.05, length = 0.1, width = 0.3;
  const double mass = material.bulk_density_kg_per_m3 * length * width * h;
  pile.Lay(length, width, {PerClass{phi0 * mass, (1.0 - phi0) * mass}});
  ASSERT_NEAR(pile.ColumnHeight(0), h, 1e-12);
  const double shear = 1.0;
  const double q = pile.parameters().percolation_scale_m * shear * std::log(2.0);
  const double t = 0.5 * h / q;
  pile.Evolve(t, shear);
  const double zt = h - q * (1.0 - phi0) * t, zb = q * phi0 * t;
  const double expected_mean = (zb * zb / 2.0 + phi0 * (zt * zt - zb * zb) / 2.0) / (phi0 * h);
  const double dz = h / 200;
  double moment = 0.0, small = 0.0;
  double upper_shock = 0.0;
  for (int k = 0; k < 200; ++k) {
    const PerClass cell = pile.CellMass(0, k);
    const double z = (k + 0.5) * dz;
    moment += cell[0] * z;
    small += cell[0];
    if (cell[0] / Sum(cell) > phi0 / 2.0) upper_shock = (k + 1) * dz;
  }
  EXPECT_NEAR(moment / small, expected_mean, dz);
  EXPECT_NEAR(upper_shock, zt, 3 * dz);
  // Sanity of the reference itself: the mean has dropped from h / 2.
  EXPECT_LT(expected_mean, 0.5 * h - 5 * dz);
}

// The two integrators solve the same ODE: their results agree to the tolerance
// (rtol 1e-6 per step; a few hundred steps: 1e-4 of the mean cell mass is ample).
TEST(PileSegregationTest, AdamsAndBdfAgree) {
  const MaterialConfig material;
  SegregationConfig config;
  config.grid_cells = 20;
  config.grid_layers = 6;
  SegregationOptions adams, bdf;
  bdf.bdf_banded = true;
  PileSegregation a(config, material, adams), b(config, material, bdf);
  a.Lay(0.12, 0.3, PlantPile(material));
  b.Lay(0.12, 0.3, PlantPile(material));
  DefaultTrip(a);
  DefaultTrip(b);
  const auto ca = AllCells(a), cb = AllCells(b);
  const double mean_cell = kIncrementKg / (20 * 6 * 5);
  for (std::size_t j = 0; j < ca.size(); ++j) EXPECT_NEAR(ca[j], cb[j], 1e-4 * mean_cell);
}

// A pour acts for one slope run: each particle runs down the new pile's slope once and
// then rests in the heap, so a pour longer than the run time integrates exactly the run
// time (bit for bit the same field), and a shorter one less.
TEST(PileSegregationTest, PourLastsOneSlopeRun) {
  const MaterialConfig material;
  PileSegregation a({}, material), b({}, material), c({}, material);
  // 0.24 m long: the full columns' section (6.2e-3 m^2) is a triangle narrower than the
  // belt, so the run time has a closed form.
  for (PileSegregation* p : {&a, &b, &c}) p->Lay(0.24, 0.3, PlantPile(material));
  const double run_s = a.PourRunTime();
  // Run time = (h / tan 29 deg) / (rate * flowing depth); the flowing layer is the top
  // half of the triangle's volume (5 of 10 layers), whose depth is h / sqrt 2 (area above
  // depth y scales as y^2), so run_s = sqrt 2 / (tan 29 deg * 10.54 1/s) = 0.242 s,
  // whatever h.
  EXPECT_NEAR(run_s,
              std::sqrt(2.0) / (std::tan(material.repose_angle_rad) *
                                a.parameters().transfer_shear_rate_1_per_s),
              1e-9 * run_s);
  a.FormHeap(10.0 * run_s);
  b.FormHeap(run_s);
  c.FormHeap(0.5 * run_s);
  EXPECT_EQ(AllCells(a), AllCells(b));
  EXPECT_NE(AllCells(a), AllCells(c));
}

TEST(PileSegregationTest, DisabledModelOnlyStretches) {
  const MaterialConfig material;
  SegregationConfig config;
  config.enabled = false;
  PileSegregation pile(config, material);
  pile.Lay(0.12, 0.3, PlantPile(material));
  const auto before = AllCells(pile);
  DefaultTrip(pile);
  EXPECT_NEAR(pile.length_m(), 0.12 * 0.10 / 0.03, 1e-12);
  EXPECT_EQ(AllCells(pile), before);  // nothing integrated: bit for bit
  EXPECT_EQ(pile.cvode_steps(), 0);
}

}  // namespace
}  // namespace sampleline::plant
