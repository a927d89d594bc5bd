#include "dem/lab/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "dem/lab/calibration_design.h"
#include "dem/lab/calibration_jobs.h"
#include "dem/lab/calibration_report.h"
#include "dem/lab/lab_tools.h"
#include "dem/rest_angle.h"

namespace sampleline::dem {
namespace {

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CalibrationTest, DropTestGivesTheStudysRestitution) {
  // The study: coefficient of restitution 0.30. A single impact is deterministic; 0.01
  // covers the gravity and adhesion impulses during the contact step.
  for (double d : {0.0025, 0.010, 0.015}) {
    const DropTestResult r = RunDropTest(DemConfig{}, d, 2830.0, 0.05);
    // Free fall from 50 mm: sqrt(2 g h) = 0.990 m/s (to one step of gravity, 1.6 mm/s).
    EXPECT_NEAR(r.impact_speed_m_per_s, std::sqrt(2 * 9.81 * 0.05), 0.01) << d;
    EXPECT_NEAR(r.restitution, 0.30, 0.01) << d;
  }
}

TEST(CalibrationTest, SoftDampingIsCalibratedToTheStudysRestitution) {
  // The soft law's dashpot sized for e = 0.30 rebounds at 0.39 when the contact cannot pull
  // (docs/dem.md); the bisection finds the nominal e that rebounds at 0.30, so the scale
  // is below 1, and the 10 mm drop test at it gives 0.30 to the bisection's resolution
  // (the rebound moves by < 1e-3 per 1e-4 of scale). The other classes see other contact
  // times per step: 0.03 allows their measured spread (docs/calibration.md).
  DemConfig config;
  config.contact_law = ContactLawKind::kHertzMindlin;
  const plant::MaterialConfig material;
  const DampingCalibration c = CalibrateSoftDamping(config, material, 0.010, 0.05);
  EXPECT_LT(c.scale, 1.0);
  EXPECT_GT(c.scale, 0.3);
  ASSERT_EQ(c.check.size(), material.classes.size());
  for (const auto& [d, r] : c.check) {
    EXPECT_NEAR(r.restitution, 0.30, d == 0.010 ? 0.002 : 0.03) << d;
  }
}

// The pour's inlet (dem/lab/pour_inlet.h): with the inlet before it, 177 of this heap's 300
// particles (seed 7) entered inside one poured before them, by up to 6.2 mm
// (docs/calibration.md). Now none may, counted over every particle at each entry, and every
// requested particle enters with its own mass: the sum of the classes' counts times their
// sphere masses (the plant's 2830 kg/m3).
TEST(CalibrationTest, PouredHeapEntersEveryParticleAndNoneInsideAnother) {
  DemConfig config;
  const plant::MaterialConfig material;
  config.time_step_s = LabTimeStep(config, material);
  const int count = 300;
  const HeapTestResult heap = RunHeapTest(config, material, count, 7);
  EXPECT_EQ(heap.overlapping_pours, 0);
  EXPECT_EQ(heap.deepest_pour_overlap_m, 0.0);
  EXPECT_EQ(heap.particles, count);  // none lost off the floor either
  double mass = 0.0;
  for (int c : PouredClassSequence(material, count, 7)) {
    const double r = 0.5 * material.classes[static_cast<std::size_t>(c)].diameter_m;
    mass += material.particle_density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  EXPECT_NEAR(heap.poured_mass_kg, mass, 1e-12 * mass);  // summation order only
  std::printf("300-particle heap, seed 7: %.2f deg, poured in %.3f s, %lld steps waiting\n",
              heap.angle_rad * 180.0 / std::numbers::pi, heap.pour_s,
              static_cast<long long>(heap.pour_wait_steps));
}

// The draw-down box of the arching rule (dem/lab/draw_down.h: slot 6 d_max, shoulders
// 6 d_max): the plant's ore gets the 270 x 30 mm box with a 90 mm slot, and a bed of 100
// spheres of 5 mm in the box the rule gives them (90 x 10 mm, slot 30 mm, about 2.4 diameters
// deep at the bulk density) drains without an arch and leaves a flank on both sides. With
// no arch the whole column over the slot leaves, a third of the bed (the slot is a third of
// the floor), plus the wedges under the flanks; 0.3 of the bed allows its uneven top.
TEST(CalibrationTest, DrawDownBoxOfTheArchingRuleDrainsAndLeavesTwoFlanks) {
  const DrawDownOptions plant_box = DrawDownBoxFor(plant::MaterialConfig{});
  EXPECT_DOUBLE_EQ(plant_box.slot_width_m, 0.09);  // 6 x 15 mm
  EXPECT_DOUBLE_EQ(plant_box.box_length_m, DrawDownOptions{}.box_length_m);
  EXPECT_DOUBLE_EQ(plant_box.box_depth_m, DrawDownOptions{}.box_depth_m);
  EXPECT_DOUBLE_EQ(plant_box.slot_width_m, DrawDownOptions{}.slot_width_m);
  plant::MaterialConfig spheres;
  spheres.classes = {{0.005, 1.0}};
  DemConfig config;
  config.time_step_s = LabTimeStep(config, spheres);
  const DrawDownOptions box = DrawDownBoxFor(spheres);
  EXPECT_DOUBLE_EQ(box.box_length_m, 0.09);  // 30 mm slot + 2 x 30 mm shoulders
  const int count = 100;
  const DrawDownResult r = RunDrawDownTest(config, spheres, count, 3, box);
  std::printf("5 mm draw-down: drained %d of %d, flanks %.1f (%d bins) and %.1f deg (%d bins)\n",
              r.drained, r.particles, r.left_angle_rad * 180.0 / std::numbers::pi, r.left_bins,
              r.right_angle_rad * 180.0 / std::numbers::pi, r.right_bins);
  EXPECT_EQ(r.particles, count);
  EXPECT_EQ(r.overlapping_fills, 0);
  const double m = spheres.particle_density_kg_per_m3 * std::numbers::pi / 6.0 * 1.25e-7;
  EXPECT_NEAR(r.filled_mass_kg, count * m, 1e-12);
  EXPECT_GE(r.drained, static_cast<int>(0.3 * count));
  EXPECT_TRUE(r.HasCrater());
}

TEST(CalibrationTest, FTailMatchesTables) {
  // F tables: F(1, 2) = 18.51 and F(1, 4) = 7.709 at alpha 0.05; F(1, 1) = 161.4.
  EXPECT_NEAR(FTailProbability(18.51, 1, 2), 0.05, 1e-3);
  EXPECT_NEAR(FTailProbability(7.709, 1, 4), 0.05, 1e-3);
  EXPECT_NEAR(FTailProbability(161.4, 1, 1), 0.05, 1e-3);
  EXPECT_EQ(FTailProbability(0.0, 1, 3), 1.0);
}

// What `sampleline calibrate` runs, reduced: one factor (rolling) at two far-apart levels,
// small heaps and a small draw-down box, two seeds per corner (about 25 s of CPU). Structure of the
// report, and physics: rolling resistance steepens a heap (a sphere on a slope rolls when sin g >
// mu_r s (cos g + f), so the critical slope grows with s), and the drop test, a straight head-on
// impact, does not see rolling at all.
TEST(CalibrationTest, ReducedDesignRunsEndToEndAndRollingSteepensTheHeap) {
  DesignOptions o;
  o.factors = {{"rolling_scale", 0.05, 1.0}};
  o.heap_particles = 300;
  o.draw_down_particles = 150;  // the test's structure only (docs/calibration.md)
  o.draw_down.box_length_m = 0.03;
  o.draw_down.box_depth_m = 0.02;
  o.draw_down.slot_width_m = 0.012;
  o.replicates = 2;
  o.centre_points = 1;
  o.verify_seeds = 1;
  CalibrationRecord record;
  record.options = o;
  // The other knobs pinned where the figures below were measured (friction_scale 0.91), not
  // at the shipped defaults: at 0.75 a 300-particle heap has no flank of 2 rings (0 deg at
  // both levels), and the test is about rolling's sign, not the defaults.
  record.base.knobs.friction_scale = 0.91;
  record.base.knobs.restitution_scale = 1.0;
  record.design = RunDesign(record.base, o);
  record.pairs = MappedPairs(record.base, o.material);
  const DesignResult& d = record.design;
  ASSERT_EQ(d.runs.size(), 2u * 2u + 1u + 1u);
  ASSERT_EQ(d.analyses.size(), 4u);  // repose, draw-down, restitution, rest angle (no box flow)
  double low = 0.0;
  double high = 0.0;
  for (const auto& run : d.runs) {
    if (run.role != "factorial") continue;
    EXPECT_EQ(run.heap.particles, 300);
    (run.coded[0] < 0 ? low : high) += 0.5 * run.heap.angle_rad * 180.0 / std::numbers::pi;
  }
  std::printf("heap angle: rolling 0.05 %.2f deg, rolling 1.0 %.2f deg\n", low, high);
  // Measured (seeds 29-32, the ring-median cone estimator of heap_surface.h, the overlap-free
  // inlet of pour_inlet.h): 6.4 and 17.5 deg (with the inlet before it, which put most
  // particles inside others: -0.15 and 34.1 deg); 5 deg is inside that gap by 6 deg.
  EXPECT_GT(high, low + 5.0) << "low " << low << " high " << high;
  for (const auto& a : d.analyses) {
    ASSERT_EQ(a.effects.size(), 1u);
    if (a.response == Response::kRestitution) {
      EXPECT_NEAR(a.effects[0].effect, 0.0, 1e-9);
    }
    if (a.response == Response::kReposeAngle) {
      EXPECT_GT(a.effects[0].effect, 5.0);
    }
    if (a.response == Response::kRestAngle) {
      // The lone sphere on steel (dem/lab/incline.h), deterministic: the closed forms of
      // dem/rest_angle.h. Rolling 0.05: it rolls, arm 0.69 x 0.05 = 0.0345 R, 3.1 deg;
      // rolling 1.0: it slides, mu 0.5 x 0.91, 38.4 deg (adhesion 0.58 both). Within the
      // bisection's 0.25 deg and the hold's 0.16 deg at each level.
      const DemMaterial m;
      const double deg = 180.0 / std::numbers::pi;
      const double rolls = RestAngleRad(m.rolling_friction * 0.05, m.adhesion_fraction) * deg;
      const double slides =
          RestAngleRad(m.friction_particle_sampler * 0.91, m.adhesion_fraction) * deg;
      EXPECT_NEAR(a.effects[0].effect, slides - rolls, 1.0);
    }
  }
  ASSERT_EQ(d.verified.size(), 4u);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "sampleline_calibration_test";
  std::filesystem::remove_all(dir);
  const auto files = WriteCalibrationReport(dir, record);
  ASSERT_EQ(files.size(), 5u);
  const std::string md = ReadFile(dir / "calibration.md");
  for (const char* heading : {"## Design", "## Runs", "## Analysis of variance",
                              "### angle of repose", "## Chosen knobs", "## Plots"}) {
    EXPECT_NE(md.find(heading), std::string::npos) << heading;
  }
  const std::string csv = ReadFile(dir / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(d.runs.size() + 1));
  EXPECT_EQ(ReadFile(dir / "main_effects.svg").rfind("<svg", 0), 0u);
  EXPECT_EQ(ReadFile(dir / "responses.svg").rfind("<svg", 0), 0u);
  std::filesystem::remove_all(dir);
}

// `calibrate --jobs N` forks each lab run into its own process (Bullet's globals allow one
// stage per process); a run depends only on its knobs and seed, so two runs in two workers
// give exactly what they give in this process, heap surface included (measured again from the
// grains the worker sends back).
TEST(CalibrationTest, LabRunsInWorkerProcessesGiveTheSameResults) {
  DesignOptions o;
  o.heap_particles = 150;
  ContactKnobs rough;
  rough.rolling_scale = 1.0;
  const std::vector<LabPlan> plans = {{ContactKnobs{}, {0.0}, 5, "centre"},
                                      {rough, {1.0}, 6, "factorial"}};
  int seen = 0;
  const auto here = RunLabs(DemConfig{}, o, plans, 1, {});
  const auto forked = RunLabs(DemConfig{}, o, plans, 2, [&](const LabRun&) { ++seen; });
  EXPECT_EQ(seen, 2);
  ASSERT_EQ(here.size(), 2u);
  ASSERT_EQ(forked.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(forked[i].seed, plans[i].seed);
    EXPECT_EQ(forked[i].role, plans[i].role);
    EXPECT_EQ(forked[i].drop.restitution, here[i].drop.restitution);
    EXPECT_EQ(forked[i].heap.particles, 150);
    EXPECT_EQ(forked[i].heap.particle_steps, here[i].heap.particle_steps);
    EXPECT_EQ(forked[i].heap.grains.size(), here[i].heap.grains.size());
    EXPECT_EQ(forked[i].heap.angle_rad, here[i].heap.angle_rad);
    EXPECT_EQ(forked[i].heap.height_m, here[i].heap.height_m);
    EXPECT_EQ(forked[i].heap.surface.sector_angle_rad, here[i].heap.surface.sector_angle_rad);
  }
}

}  // namespace
}  // namespace sampleline::dem
