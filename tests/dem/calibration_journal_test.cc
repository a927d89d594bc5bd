// The designed experiment's journal (dem/lab/calibration_journal.h): a row reads back to the
// same run, the key holds what determines a run, and a design stopped part-way (some runs
// journaled, the last row cut) resumes to the report of a design that never stopped.

#include "dem/lab/calibration_journal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dem/lab/calibration_report.h"

namespace sampleline::dem {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sampleline_journal_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A small design: one factor (rolling) at two levels, one centre point, one verification
// seed, heaps of 150 particles (the size LabRunsInWorkerProcessesGiveTheSameResults uses;
// about 0.3 s of CPU each), the impulse law (deterministic for a seed: calibration_jobs.h).
DesignOptions SmallDesign() {
  DesignOptions o;
  o.factors = {{"rolling_scale", 0.1, 0.9}};
  o.heap_particles = 150;
  o.replicates = 1;
  o.centre_points = 1;
  o.verify_seeds = 1;
  o.seed = 5;
  return o;
}

// The report without the times of the runs (CPU and wall differ between two executions of
// the same run; nothing else may).
std::string ReportWithoutTimes(const DemConfig& base, const DesignOptions& o, DesignResult d) {
  d.wall_s = 0.0;
  for (auto& run : d.runs) {
    run.cpu_s = 0.0;
    run.heap.wall_s = 0.0;
    run.draw_down.wall_s = 0.0;
  }
  CalibrationRecord record;
  record.base = base;
  record.options = o;
  record.design = std::move(d);
  record.pairs = MappedPairs(base, o.material);
  return CalibrationMarkdown(record) + CalibrationCsv(record) + ChosenKnobsYaml(record);
}

TEST(LabJournalTest, ARowReadsBackToTheSameRun) {
  const DesignOptions o = SmallDesign();
  const DemConfig base;
  ContactKnobs knobs;
  knobs.rolling_scale = 0.9;
  const LabRun run = RunLabTests(base, o, knobs, {1.0}, 7, "factorial");
  ASSERT_GT(run.heap.surface.ring_r_m.size(), 0u);
  std::string key;
  LabRun back;
  ASSERT_TRUE(ParseLabJournalRow(LabJournalRow(LabRunKey(base, o, knobs, 7), run), key, back));
  EXPECT_EQ(key, LabRunKey(base, o, knobs, 7));
  EXPECT_EQ(back.seed, 7u);
  EXPECT_EQ(back.knobs.rolling_scale, 0.9);
  // Every figure exactly (17 digits read back to the same double).
  EXPECT_EQ(back.cpu_s, run.cpu_s);
  EXPECT_EQ(back.drop.restitution, run.drop.restitution);
  EXPECT_EQ(back.drop.impact_speed_m_per_s, run.drop.impact_speed_m_per_s);
  EXPECT_EQ(back.heap.particles, run.heap.particles);
  EXPECT_EQ(back.heap.angle_rad, run.heap.angle_rad);
  EXPECT_EQ(back.heap.height_m, run.heap.height_m);
  EXPECT_EQ(back.heap.radius_m, run.heap.radius_m);
  EXPECT_EQ(back.heap.particle_steps, run.heap.particle_steps);
  EXPECT_EQ(back.heap.simulated_s, run.heap.simulated_s);
  EXPECT_EQ(back.heap.poured_mass_kg, run.heap.poured_mass_kg);
  EXPECT_EQ(back.heap.surface.ring_z_m, run.heap.surface.ring_z_m);
  EXPECT_EQ(back.heap.surface.cell_z_m, run.heap.surface.cell_z_m);
  EXPECT_EQ(back.heap.surface.fitted_rings, run.heap.surface.fitted_rings);
  EXPECT_EQ(back.heap.surface.sector_angle_rad, run.heap.surface.sector_angle_rad);
  EXPECT_EQ(back.heap.surface.standard_error_rad, run.heap.surface.standard_error_rad);
  EXPECT_EQ(back.heap.surface.ring_max_angle_rad, run.heap.surface.ring_max_angle_rad);
  EXPECT_TRUE(back.heap.grains.empty());  // the grains are the heaps/ dumps', not the journal's
  // A row cut short (an interrupted write) does not parse.
  const std::string row = LabJournalRow(key, run);
  EXPECT_FALSE(ParseLabJournalRow(row.substr(0, row.size() / 2), key, back));
  EXPECT_FALSE(ParseLabJournalRow(row + ",1", key, back));
}

TEST(LabJournalTest, TheKeyHoldsWhatDeterminesARun) {
  const DesignOptions o = SmallDesign();
  const DemConfig base;
  const ContactKnobs k;
  const std::string key = LabRunKey(base, o, k, 5);
  EXPECT_EQ(LabRunKey(base, o, k, 5), key);
  EXPECT_NE(LabRunKey(base, o, k, 6), key);  // seed
  ContactKnobs other = k;
  other.soft_friction_scale = 0.9;  // any knob, even one this law does not read
  EXPECT_NE(LabRunKey(base, o, other, 5), key);
  DemConfig soft = base;
  soft.contact_law = ContactLawKind::kHertzMindlin;
  EXPECT_NE(LabRunKey(soft, o, k, 5), key);  // law
  DesignOptions bigger = o;
  bigger.heap_particles = 2000;
  EXPECT_NE(LabRunKey(base, bigger, k, 5), key);  // particle count
  DesignOptions with_draw_down = o;
  with_draw_down.draw_down_particles = 100;
  EXPECT_NE(LabRunKey(base, with_draw_down, k, 5), key);  // test kind
  DesignOptions coarser = o;
  coarser.material.classes.back().diameter_m = 0.016;
  EXPECT_NE(LabRunKey(base, coarser, k, 5), key);  // material
  DemConfig stiffer = base;
  stiffer.material.young_particle_pa *= 2.0;
  EXPECT_NE(LabRunKey(stiffer, o, k, 5), key);  // DEM material
  DesignOptions more_verify = o;
  more_verify.verify_seeds = 6;  // the design's size, not the run's
  EXPECT_EQ(LabRunKey(base, more_verify, k, 5), key);
}

TEST(LabJournalTest, AJournalOfAnotherFormatIsRefused) {
  const fs::path dir = FreshDir("format");
  std::ofstream(dir / LabJournal::kFileName) << "run,role,seed\n1,factorial,5\n";
  EXPECT_THROW(LabJournal(dir / LabJournal::kFileName, DemConfig{}, SmallDesign()),
               std::runtime_error);
  fs::remove_all(dir);
}

// A design stopped after two of its four runs, the third cut mid-row by the stop, resumes:
// the two journaled runs are reused, the cut row is skipped, the two missing runs are made,
// and the report is the report of the design that never stopped, bit for bit but for the
// runs' times.
TEST(LabJournalTest, AResumedDesignGivesTheReportOfOneThatNeverStopped) {
  const DesignOptions o = SmallDesign();
  const DemConfig base;
  const fs::path whole = FreshDir("whole");
  DesignResult uninterrupted;
  {
    LabJournal journal(whole / LabJournal::kFileName, base, o);
    uninterrupted = RunDesign(base, o, {}, &journal);
  }
  ASSERT_EQ(uninterrupted.runs.size(), 4u);  // 2 corners, 1 centre, 1 verification
  const std::string text = ReadFile(whole / LabJournal::kFileName);
  // Header and 4 rows, each written as its run ended.
  ASSERT_EQ(std::count(text.begin(), text.end(), '\n'), 5);

  const fs::path stopped = FreshDir("stopped");
  std::size_t end = 0;
  for (int line = 0; line < 3; ++line) end = text.find('\n', end) + 1;  // header + 2 rows
  const std::size_t third = text.find('\n', end);
  std::ofstream(stopped / LabJournal::kFileName, std::ios::binary)
      << text.substr(0, end) << text.substr(end, (third - end) / 2);  // the 3rd row cut
  int made = 0;
  int reused = 0;
  DesignResult resumed;
  {
    LabJournal journal(stopped / LabJournal::kFileName, base, o);
    EXPECT_EQ(journal.reusable(), 2);
    EXPECT_EQ(journal.unreadable(), 1);
    resumed = RunDesign(
        base, o, [&](const LabRun& run, int, int) { ++(run.resumed ? reused : made); }, &journal);
  }
  EXPECT_EQ(reused, 2);
  EXPECT_EQ(made, 2);
  EXPECT_EQ(ReportWithoutTimes(base, o, resumed), ReportWithoutTimes(base, o, uninterrupted));
  // The resumed journal holds the 4 runs now (the cut row left on a line of its own), so a
  // third start makes nothing.
  LabJournal again(stopped / LabJournal::kFileName, base, o);
  EXPECT_EQ(again.reusable(), 4);
  EXPECT_EQ(again.unreadable(), 1);
  int made_again = 0;
  const DesignResult third_start = RunDesign(
      base, o, [&](const LabRun& run, int, int) { made_again += run.resumed ? 0 : 1; }, &again);
  EXPECT_EQ(made_again, 0);
  EXPECT_EQ(ReportWithoutTimes(base, o, third_start), ReportWithoutTimes(base, o, uninterrupted));
  // The times are the runs' own, kept from the session that made them.
  EXPECT_EQ(third_start.runs[0].cpu_s, uninterrupted.runs[0].cpu_s);
  // Another material reuses nothing of it, nor do heaps of another size.
  DesignOptions coarser = o;
  coarser.material.classes.back().diameter_m = 0.016;
  const LabJournal other(stopped / LabJournal::kFileName, base, coarser);
  EXPECT_EQ(other.reusable(), 0);
  EXPECT_EQ(other.other_setup(), 4);
  DesignOptions bigger = o;
  bigger.heap_particles = 200;
  const LabJournal larger(stopped / LabJournal::kFileName, base, bigger);
  for (const auto& run : uninterrupted.runs) {
    EXPECT_EQ(larger.Find({run.knobs, run.coded, run.seed, run.role}), nullptr);
    EXPECT_NE(again.Find({run.knobs, run.coded, run.seed, run.role}), nullptr);
  }
  fs::remove_all(whole);
  fs::remove_all(stopped);
}

// A design stopped after its factorial part (a long design spread over sessions) can be
// analysed from its journal with no verification seeds: the same runs reused, nothing made,
// the same chosen knobs as the design that goes on to verify them, and the report says they
// are not verified (every verified figure NaN, shown as "-").
TEST(LabJournalTest, ADesignWithoutVerificationChoosesFromItsJournalAndSaysSo) {
  const DesignOptions o = SmallDesign();
  const DemConfig base;
  const fs::path dir = FreshDir("unverified");
  DesignResult verified;
  {
    LabJournal journal(dir / LabJournal::kFileName, base, o);
    verified = RunDesign(base, o, {}, &journal);
  }
  DesignOptions analyse_only = o;
  analyse_only.verify_seeds = 0;
  int made = 0;
  DesignResult chosen;
  {
    LabJournal journal(dir / LabJournal::kFileName, base, analyse_only);
    chosen = RunDesign(
        base, analyse_only, [&](const LabRun& run, int, int) { made += run.resumed ? 0 : 1; },
        &journal);
  }
  EXPECT_EQ(made, 0);
  EXPECT_EQ(chosen.runs.size(), 3u);  // 2 corners and the centre, all from the journal
  EXPECT_EQ(chosen.chosen_coded, verified.chosen_coded);
  ASSERT_EQ(chosen.verified.size(), verified.verified.size());
  for (const auto& v : chosen.verified) {
    EXPECT_TRUE(std::isnan(v.mean));
    EXPECT_FALSE(std::isnan(v.predicted));
  }
  CalibrationRecord record;
  record.base = base;
  record.options = analyse_only;
  record.design = chosen;
  record.pairs = MappedPairs(base, o.material);
  EXPECT_NE(CalibrationMarkdown(record).find("Not verified yet"), std::string::npos);
  EXPECT_NE(ChosenKnobsYaml(record).find("NOT VERIFIED"), std::string::npos);
  fs::remove_all(dir);
}

// A design's factor must be a knob its law reads: the soft law's heap knobs are its own.
TEST(LabJournalTest, ADesignRefusesAFactorItsLawDoesNotRead) {
  DesignOptions o = SmallDesign();
  DemConfig soft;
  soft.contact_law = ContactLawKind::kHertzMindlin;
  EXPECT_THROW(RunDesign(soft, o), std::invalid_argument);  // rolling_scale: the impulse law's
  o.factors = {{"soft_rolling_scale", 0.1, 0.9}};
  EXPECT_THROW(RunDesign(DemConfig{}, o), std::invalid_argument);
  EXPECT_TRUE(KnobBelongsToLaw("soft_friction_scale", ContactLawKind::kHertzMindlin));
  EXPECT_TRUE(KnobBelongsToLaw("friction_scale", ContactLawKind::kImpulse));
  EXPECT_FALSE(KnobBelongsToLaw("friction_scale", ContactLawKind::kHertzMindlin));
}

}  // namespace
}  // namespace sampleline::dem
