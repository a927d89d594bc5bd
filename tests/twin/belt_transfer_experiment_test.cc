// The virtual segregation experiment's driver (dem/lab/belt_transfer_experiment.h) on a tiny
// case: every particle counted once (per-class mass poured = discharged, exactly), the
// same seed gives the same run bit for bit, and its discharge CSV is what
// `sampleline calibrate segregation` reads (twin/cli/calibrate_segregation.h).

#include "dem/lab/belt_transfer_experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "dem/lab/lab_tools.h"
#include "twin/cli/calibrate_segregation.h"

namespace sampleline::twin {
namespace {

// Tiny: 60 particles of the plant's distribution (about 55 fines, a few 6.3-10 mm and
// maybe one coarser: PouredClassSequence), a 0.3 s pour onto belt 1 at 5 cm/s, a 0.1 m
// drop onto belt 2 at 15 cm/s. About 4 s simulated, ~1e4 steps (seconds of CPU).
// The rigid stream's place (dem/lab/belt_transfer_landing.h): a grain 0.1 m behind belt 1's
// head edge (3 cm/s) reaches it after 3.33 s, falls sqrt(2 x 1.226 / 9.81) = 0.49995 s,
// landing 0.03 x 0.49995 = 15.0 mm beyond the edge, and rides belt 2 (10 cm/s) for the rest
// of the 5 s: 15.0 mm + 0.1 x (5 - 3.333 - 0.49995) m = 131.7 mm.
TEST(BeltTransferLandingTest, TheRigidStreamStretchesThePileFromItsLanding) {
  const dem::TransferLandingRecorder r(0.03, 0.10, 1.226);
  const double fall = std::sqrt(2.0 * 1.226 / 9.81);
  EXPECT_NEAR(r.RigidLanding(-0.1, 5.0), 0.03 * fall + 0.1 * (5.0 - 0.1 / 0.03 - fall), 1e-12);
  EXPECT_NEAR(r.RigidLanding(-0.1, 5.0), 0.13167, 1e-4);
  EXPECT_THROW(dem::TransferLandingRecorder(0.0, 0.1, 1.0), std::invalid_argument);
}

dem::BeltTransferSetup Tiny() {
  dem::BeltTransferSetup s;
  s.particles = 60;
  s.line.primary.discharge_duration_s = 0.3;
  s.line.belts.belt_1.speed_m_per_s = 0.05;
  s.line.belts.belt_2.speed_m_per_s = 0.15;
  s.drop_height_m = 0.1;
  s.settle_max_s = 0.5;
  s.bin_s = 0.1;
  s.profile_bins = 5;
  s.active_zone = true;  // off by default; on here so the tests cover it
  return s;
}

TEST(BeltTransferExperimentTest, CountsEveryParticleOnceDeterministicallyAndWritesTheCsv) {
  const dem::BeltTransferSetup setup = Tiny();
  const dem::BeltTransferRun a = dem::RunBeltTransfer(setup, 7);
  const std::vector<double> total = a.discharge.Total();
  int poured = 0;
  for (std::size_t c = 0; c < a.poured_count.size(); ++c) {
    poured += a.poured_count[c];
    // Every poured particle left over belt 2's head or was taken off as splash (skirts
    // keep bouncing grains on the belts: nothing spilled), and the counted mass is the
    // poured mass less the splash exactly (equal masses within a class, so the sums agree
    // to the bit whatever their order).
    EXPECT_EQ(a.spilled_count[c], 0) << "class " << c;
    EXPECT_EQ(a.discharged_count[c] + a.splashed_count[c], a.poured_count[c]) << "class " << c;
    const double m = a.particle_kg[c];
    double poured_kg = 0.0, counted = 0.0, splashed = 0.0;
    for (int i = 0; i < a.poured_count[c]; ++i) poured_kg += m;
    EXPECT_EQ(a.poured_kg[c], poured_kg) << "class " << c;
    for (int i = 0; i < a.discharged_count[c]; ++i) counted += m;
    for (int i = 0; i < a.splashed_count[c]; ++i) splashed += m;
    EXPECT_EQ(total[c], counted) << "class " << c;
    EXPECT_EQ(a.splashed_kg[c], splashed) << "class " << c;
  }
  EXPECT_EQ(poured, setup.particles);
  ASSERT_EQ(a.stages.size(), 2u);
  // The belt-1 profile holds the whole increment, belt 2's the heap without its splash
  // (to round-off of the column sums).
  for (const dem::StageProfile& stage : a.stages) {
    double kg = 0.0, want = 0.0;
    for (const dem::PileColumn& col : stage.columns)
      for (double m : col.mass_kg) kg += m;
    for (std::size_t c = 0; c < a.poured_kg.size(); ++c) {
      want += a.poured_kg[c] - (stage.stage == "belt_2" ? a.splashed_kg[c] : 0.0);
    }
    EXPECT_NEAR(kg, want, 1e-12) << stage.stage;
  }

  // Every particle on the belts when the transfer started has its landing, with the fate
  // the run counted: in the pile (discharged later) or splashed (nothing spilled here).
  ASSERT_EQ(a.landings.size(), static_cast<std::size_t>(setup.particles));
  std::vector<int> on_belt_2(a.poured_count.size(), 0), splash(a.poured_count.size(), 0);
  for (const dem::TransferLanding& l : a.landings) {
    const auto c = static_cast<std::size_t>(l.class_index);
    if (l.fate == dem::TransferLanding::Fate::kOnBelt2) ++on_belt_2[c];
    if (l.fate == dem::TransferLanding::Fate::kSplashed) ++splash[c];
    EXPECT_NE(l.fate, dem::TransferLanding::Fate::kSpilled);
    EXPECT_TRUE(std::isfinite(l.displacement_m));
  }
  for (std::size_t c = 0; c < a.poured_count.size(); ++c) {
    EXPECT_EQ(on_belt_2[c], a.discharged_count[c]) << "class " << c;
    EXPECT_EQ(splash[c], a.splashed_count[c]) << "class " << c;
  }

  // Determinism: the same seed, the same bins and profiles bit for bit.
  const dem::BeltTransferRun b = dem::RunBeltTransfer(setup, 7);
  EXPECT_EQ(a.discharge.BinnedMass(), b.discharge.BinnedMass());
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.landings.size(), b.landings.size());
  for (std::size_t i = 0; i < a.landings.size(); ++i) {
    EXPECT_EQ(a.landings[i].displacement_m, b.landings[i].displacement_m);
  }
  // The active zone (Tiny turns it on) acted in this run, so this checks its determinism too.
  EXPECT_GT(a.carried_particle_steps, 0);
  EXPECT_EQ(a.carried_particle_steps, b.carried_particle_steps);
  EXPECT_EQ(a.zone_releases, b.zone_releases);
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t s = 0; s < a.stages.size(); ++s) {
    for (std::size_t i = 0; i < a.stages[s].columns.size(); ++i) {
      EXPECT_EQ(a.stages[s].columns[i].mass_kg, b.stages[s].columns[i].mass_kg);
      EXPECT_EQ(a.stages[s].columns[i].top_m, b.stages[s].columns[i].top_m);
    }
  }

  // The CSV read back: one run, the same per-class totals (12 significant digits written).
  const auto path = std::filesystem::temp_directory_path() / "belt_transfer_experiment_test.csv";
  {
    std::ofstream out(path);
    dem::WriteDischargeHeader(out);
    a.discharge.WriteRows(out, 7, dem::ClassDiameters(setup.line.material));
  }
  const plant::DischargeRuns runs = ReadDischargeCsv(path, setup.line.material);
  std::filesystem::remove(path);
  ASSERT_EQ(runs.runs.size(), 1u);
  EXPECT_EQ(runs.seeds.front(), 7);
  const plant::PerClass read = runs.runs.front().Total();
  for (std::size_t c = 0; c < read.size(); ++c) EXPECT_NEAR(read[c], total[c], 1e-12) << c;
}

// The time (s from the first crossing) by which `share` of the discharged mass has left.
double MassTime(const dem::BeltTransferRun& run, double share, double bin_s) {
  const auto bins = run.discharge.BinnedMass();
  double total = 0.0;
  for (const auto& b : bins)
    for (double m : b) total += m;
  double sum = 0.0;
  for (std::size_t i = 0; i < bins.size(); ++i) {
    for (double m : bins[i]) sum += m;
    if (sum >= share * total) return static_cast<double>(i + 1) * bin_s;
  }
  return static_cast<double>(bins.size()) * bin_s;
}

// The active zone against the full simulation on a small case where it acts: 120
// particles poured for 0.6 s onto belt 1 at 3 cm/s, a 0.3 m drop onto belt 2 at 10 cm/s
// (a layer ~0.2 m long, longer than the head zone). Both runs account for every particle
// exactly (discharged, splashed or spilled, once), the zone carried a share of the
// particle-steps (measured 13 %, seed 1), and the discharge's 50 and 95 % mass times agree
// within 0.5 s. Why 0.5 s: a run with the shortcut is another realisation of a chaotic
// flow, so it cannot be held closer to the same seed's full run than two seeds of the full
// simulation are to each other; over seeds 1-3 of this case the full runs' 95 % time
// ranged over 0.5 s (2.3-2.8 s; 50 %: 1.3-1.4 s), and the zone's runs differed from the
// full ones by at most 0.1 s at 50 and 95 % (measured, all three seeds). The 5 % time is not
// asserted: it is the first 6 g, one or two leading grains (seed 2: 0.8 s full, 0.1 s zone).
TEST(BeltTransferExperimentTest, ActiveZoneKeepsTheAccountingAndTheTiming) {
  dem::BeltTransferSetup setup = Tiny();
  setup.particles = 120;
  setup.line.primary.discharge_duration_s = 0.6;
  setup.line.belts.belt_1.speed_m_per_s = 0.03;
  setup.line.belts.belt_2.speed_m_per_s = 0.10;
  setup.drop_height_m = 0.3;
  dem::BeltTransferRun runs[2];
  for (int zone = 0; zone < 2; ++zone) {
    setup.active_zone = zone == 1;
    runs[zone] = dem::RunBeltTransfer(setup, 1);
    const dem::BeltTransferRun& r = runs[zone];
    int poured = 0;
    const std::vector<double> total = r.discharge.Total();
    for (std::size_t c = 0; c < r.poured_count.size(); ++c) {
      EXPECT_EQ(r.discharged_count[c] + r.splashed_count[c] + r.spilled_count[c], r.poured_count[c])
          << "zone " << zone << " class " << c;
      double counted = 0.0;
      for (int i = 0; i < r.discharged_count[c]; ++i) counted += r.particle_kg[c];
      EXPECT_EQ(total[c], counted) << "zone " << zone << " class " << c;
      poured += r.poured_count[c];
    }
    EXPECT_EQ(poured, setup.particles);
  }
  EXPECT_EQ(runs[0].poured_count, runs[1].poured_count);
  EXPECT_EQ(runs[0].carried_particle_steps, 0);
  EXPECT_GT(runs[1].carried_particle_steps,
            (runs[1].carried_particle_steps + runs[1].particle_steps) / 20);
  EXPECT_GT(runs[1].zone_carries, 0);
  for (double share : {0.5, 0.95}) {
    EXPECT_NEAR(MassTime(runs[1], share, setup.bin_s), MassTime(runs[0], share, setup.bin_s), 0.5)
        << share;
  }
}

TEST(BeltTransferExperimentTest, RejectsBadSetup) {
  dem::BeltTransferSetup s = Tiny();
  s.particles = 0;
  EXPECT_THROW(dem::RunBeltTransfer(s, 1), std::invalid_argument);
  s = Tiny();
  s.line.belts.belt_1.speed_m_per_s = 0.0;
  EXPECT_THROW(dem::RunBeltTransfer(s, 1), std::invalid_argument);
  s = Tiny();
  s.drop_height_m = -1.0;
  EXPECT_THROW(dem::RunBeltTransfer(s, 1), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::twin
