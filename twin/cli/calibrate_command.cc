#include "twin/cli/calibrate_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "dem/lab/calibration_journal.h"
#include "dem/lab/calibration_report.h"
#include "dem/lab/draw_down.h"
#include "scenarios/scenario.h"
#include "twin/dem_factory.h"
#include "twin/version.h"

namespace sampleline::twin {
namespace {

// "NAME=LOW:HIGH" -> a factor. @throws std::invalid_argument saying what is allowed.
dem::DesignFactor ParseFactor(const std::string& text) {
  const auto eq = text.find('=');
  const auto colon = text.find(':', eq == std::string::npos ? 0 : eq);
  const std::string allowed = "--factor " + text +
                              ": expected NAME=LOW:HIGH with 0 < LOW < HIGH, NAME one of " +
                              std::string(dem::kKnobNames);
  if (eq == std::string::npos || colon == std::string::npos) throw std::invalid_argument(allowed);
  dem::DesignFactor f;
  f.name = text.substr(0, eq);
  char* end = nullptr;
  const std::string lo = text.substr(eq + 1, colon - eq - 1);
  const std::string hi = text.substr(colon + 1);
  f.low = std::strtod(lo.c_str(), &end);
  if (lo.empty() || *end != '\0') throw std::invalid_argument(allowed);
  f.high = std::strtod(hi.c_str(), &end);
  if (hi.empty() || *end != '\0' || !(f.low > 0.0 && f.high > f.low && f.high < 100.0)) {
    throw std::invalid_argument(allowed);
  }
  dem::ContactKnobs probe;
  try {
    dem::KnobByName(probe, f.name);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(allowed);
  }
  return f;
}

// The knobs `config`'s law reads, "name value, ...".
std::string LawKnobs(const dem::DemConfig& config) {
  const dem::ContactKnobs& k = config.knobs;
  std::ostringstream s;
  if (config.contact_law == dem::ContactLawKind::kImpulse) {
    s << "rolling_scale " << k.rolling_scale << ", friction_scale " << k.friction_scale
      << ", restitution_scale " << k.restitution_scale;
  } else {
    s << "soft_rolling_scale " << k.soft_rolling_scale << ", soft_friction_scale "
      << k.soft_friction_scale << ", soft_restitution_scale " << k.soft_restitution_scale;
  }
  s << ", adhesion_scale " << k.adhesion_scale;
  return s.str();
}

}  // namespace

CalibrateCommand::CalibrateCommand(CLI::App& app) {
  command_ = app.add_subcommand(
      "calibrate",
      "Calibrate the particle stage's contact knobs by a designed experiment (virtual lab: "
      "drop test, incline test, poured heap, draw-down test, box-flow test) and write the "
      "report");
  command_->add_option("FILE", file_, "Scenario whose material and dem: settings to start from")
      ->check(CLI::ExistingFile);
  command_->add_option("--law", law_, "Contact law whose knobs the design varies")
      ->capture_default_str()
      ->check(CLI::IsMember({"impulse", "hertz_mindlin"}));
  command_->add_option("--out", out_dir_, "Report folder")->capture_default_str();
  AddLabOptions();
  command_->add_option("--replicates", replicates_, "Seeds per factorial corner")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  command_->add_option("--centre-points", centre_points_, "Seeds at the design's centre")
      ->capture_default_str()
      ->check(CLI::Range(0, 50));
  command_
      ->add_option("--verify-seeds", verify_seeds_,
                   "Seeds at the chosen knobs (0: analyse and choose, verify later; exit 1)")
      ->capture_default_str()
      ->check(CLI::Range(0, 50));
  command_->add_option("--seed", seed_, "First seed")->capture_default_str();
  command_
      ->add_option("--factor", factors_,
                   "A knob and its two levels, NAME=LOW:HIGH (repeatable; default, impulse: "
                   "rolling_scale=0.4:1.0 friction_scale=0.75:1.25 adhesion_scale=0.5:2.0; "
                   "hertz_mindlin: soft_rolling_scale=0.4:1.0 soft_friction_scale=0.75:1.25 "
                   "adhesion_scale=0.5:2.0)")
      ->type_name("NAME=LOW:HIGH");
  command_
      ->add_option("--soft-heap-particles", soft_heap_particles_,
                   "Also pour one heap this size with the soft law at the chosen knobs "
                   "(0: none; its step is ~30 x shorter)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  command_->add_flag("--resume", resume_,
                     "Reuse the completed lab runs of --out's journal (lab_runs.csv, written as "
                     "each run ends) and run only the missing ones");
  AddSingleTestFlags();
  command_
      ->add_option("--jobs", jobs_,
                   "Lab runs at a time, each in its own process (the design's runs are "
                   "independent)")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  command_->add_option("--threads", threads_, "Worker threads of the particle stage")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  segregation_.emplace(*command_);
  experiment_.emplace(*command_);
  edge_rebound_.emplace(*command_);
}

// The lab tests' sizes and numerics (what every lab run of a design or a single test uses).
void CalibrateCommand::AddLabOptions() {
  command_->add_option("--heap-particles", heap_particles_, "Particles in each poured heap")
      ->capture_default_str()
      ->check(CLI::Range(50, 100000));
  command_
      ->add_option("--draw-down-particles", draw_down_particles_,
                   "Particles in each draw-down test (0: no draw-down test)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  command_
      ->add_option("--box-flow-particles", box_flow_particles_,
                   "Particles in each box-flow (slump) test (0: no box-flow test)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  command_
      ->add_option("--lab-time-step", lab_time_step_s_,
                   "The lab tests' time step (s; 0: the law's, 4e-4 for the impulse law; never "
                   "longer than a soft law resolves)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e-3));
  command_
      ->add_option("--drain-max", drain_max_s_,
                   "Longest drain of the box tests (s; 0: 1 s), which end earlier when every "
                   "particle is at rest")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 20.0));
}

// One lab test at FILE's knobs, no design.
void CalibrateCommand::AddSingleTestFlags() {
  command_->add_flag("--heap-only", heap_only_,
                     "Pour one heap at FILE's knobs and write its particles and profile (no "
                     "design)");
  command_->add_flag("--draw-down-only", draw_down_only_,
                     "Run one draw-down test (--draw-down-particles, default 8000) at FILE's "
                     "knobs and print its flanks (no design)");
  command_->add_flag("--box-flow-only", box_flow_only_,
                     "Run one box-flow test (--box-flow-particles, default 2700) at FILE's "
                     "knobs and print its slope (no design)");
  command_->add_flag("--incline-only", incline_only_,
                     "Run the single-particle incline test at FILE's knobs and print the rest "
                     "angle beside its closed forms (no design)");
}

int CalibrateCommand::RunHeapOnly(const dem::DemConfig& base,
                                  const dem::DesignOptions& options) const {
  const dem::DemConfig config = dem::LabConfigFor(base, options, base.knobs);
  const plant::MaterialConfig& material = options.material;
  const dem::HeapTestResult heap = dem::RunHeapTest(config, material, heap_particles_, seed_);
  const double deg = 180.0 / std::numbers::pi;
  std::cout << "heap (" << law_ << ", " << LawKnobs(config) << ", " << heap.particles
            << " particles, seed " << seed_ << ", step " << config.time_step_s << " s): angle "
            << heap.angle_rad * deg << " +- " << heap.surface.standard_error_rad * deg
            << " deg (ring max " << heap.surface.ring_max_angle_rad * deg << "), height "
            << heap.height_m * 1e3 << " mm, foot radius " << heap.radius_m * 1e3 << " mm, "
            << heap.surface.fitted_rings.size() << " rings fitted, " << heap.overlapping_pours
            << " particles poured overlapping an earlier one (deepest "
            << heap.deepest_pour_overlap_m * 1e3 << " mm), poured " << heap.poured_mass_kg * 1e3
            << " g in " << heap.pour_s << " s (" << heap.pour_wait_steps
            << " steps waiting at the inlet), " << heap.wall_s << " s\n";
  const std::string stem = "heap_" + law_ + "_seed" + std::to_string(seed_);
  for (const auto& path : dem::WriteHeapDump(out_dir_, stem, heap)) {
    std::cout << "wrote " << path.string() << "\n";
  }
  return 0;
}

int CalibrateCommand::RunDrawDownOnly(const dem::DemConfig& base,
                                      const dem::DesignOptions& options) const {
  const dem::DemConfig config = dem::LabConfigFor(base, options, base.knobs);
  const plant::MaterialConfig& material = options.material;
  const int count = draw_down_particles_ > 0 ? draw_down_particles_ : 8000;
  const dem::DrawDownOptions& box = options.draw_down;
  const dem::DrawDownResult r = dem::RunDrawDownTest(config, material, count, seed_, box);
  const double deg = 180.0 / std::numbers::pi;
  std::cout << "draw-down (" << law_ << ", " << LawKnobs(config) << ", box "
            << box.box_length_m * 1e3 << " x " << box.box_depth_m * 1e3 << " mm, slot "
            << box.slot_width_m * 1e3 << " mm, " << r.particles << " particles ("
            << r.filled_mass_kg * 1e3 << " g), seed " << seed_ << ", step " << config.time_step_s
            << " s): fill height " << r.fill_height_m * 1e3 << " mm, drained " << r.drained
            << ", flanks " << r.left_angle_rad * deg << " deg (" << r.left_bins << " bins"
            << (r.left_bounded ? ", ends at the wall" : "") << ") and " << r.right_angle_rad * deg
            << " deg (" << r.right_bins << " bins" << (r.right_bounded ? ", ends at the wall" : "")
            << "), angle " << r.angle_rad * deg << " deg, " << r.overlapping_fills
            << " particles entered overlapping another, " << r.simulated_s << " s simulated, "
            << r.wall_s << " s\n";
  if (!r.HasCrater()) {
    std::cout << "no crater: " << r.over_slot << " particles still stand over the slot\n";
  }
  if (r.Bounded()) std::cout << "a flank is too long for the box: its angle is no reading\n";
  if (!r.at_rest) std::cout << "the bed was NOT at rest when the drain ended\n";
  return r.HasCrater() ? 0 : 1;
}

int CalibrateCommand::RunBoxFlowOnly(const dem::DemConfig& base,
                                     const dem::DesignOptions& options) const {
  const dem::DemConfig config = dem::LabConfigFor(base, options, base.knobs);
  const plant::MaterialConfig& material = options.material;
  const int count = box_flow_particles_ > 0 ? box_flow_particles_ : 2700;
  const dem::BoxFlowOptions& box = options.box_flow;
  const double deg = 180.0 / std::numbers::pi;
  const dem::BoxFlowResult r = dem::RunBoxFlowTest(
      config, material, count, seed_, box,
      [&](double drain_s, int flowed_out, const std::vector<double>& surface,
          const dem::Flank& slope) {
        std::cout << "  " << drain_s << " s after the gate opened: " << flowed_out << " out, slope "
                  << slope.angle_rad * deg << " deg (" << slope.bins << " bins, level "
                  << slope.level_m * 1e3 << " mm); surface (mm from the gate):";
        for (double z : surface) std::cout << " " << std::lround(z * 1e3);
        std::cout << std::endl;
      });
  std::cout << "box flow (" << law_ << ", " << LawKnobs(config) << ", box "
            << box.box_length_m * 1e3 << " x " << box.box_depth_m * 1e3 << " mm, " << r.particles
            << " particles (" << r.filled_mass_kg * 1e3 << " g), seed " << seed_ << ", step "
            << config.time_step_s << " s): fill height " << r.fill_height_m * 1e3
            << " mm, flowed out " << r.flowed_out << ", slope " << r.slope.angle_rad * deg
            << " deg (" << r.slope.bins << " bins"
            << (r.slope.bounded_by_wall ? ", ends at the back wall" : "")
            << ") beside the internal friction angle " << material.internal_friction_angle_rad * deg
            << " deg, " << r.overlapping_fills << " particles entered overlapping another, "
            << r.simulated_s << " s simulated, " << r.wall_s << " s\n";
  if (r.slope.bounded_by_wall)
    std::cout << "the slope is too long for the box: its angle is no reading\n";
  if (!r.at_rest) std::cout << "the bed was NOT at rest when the drain ended\n";
  return 0;
}

int CalibrateCommand::RunInclineOnly(const dem::DemConfig& base,
                                     const dem::DesignOptions& options) const {
  const dem::DemConfig config = dem::LabConfigFor(base, options, base.knobs);
  const plant::MaterialConfig& material = options.material;
  const double deg = 180.0 / std::numbers::pi;
  for (const auto surface : {dem::SurfaceKind::kSampler, dem::SurfaceKind::kBelt}) {
    dem::InclineOptions o;
    o.surface = surface;
    o.density_kg_per_m3 = material.particle_density_kg_per_m3;
    const dem::InclineTestResult r = dem::RunInclineTest(config, o);
    std::cout << "incline (" << law_ << ", " << LawKnobs(config) << ", " << o.diameter_m * 1e3
              << " mm sphere on "
              << (surface == dem::SurfaceKind::kSampler ? "the sampler's steel" : "the belt")
              << "): rests at " << r.rest_angle_rad * deg << " deg, moves at "
              << r.moves_at_rad * deg << " deg; closed form as mapped " << r.mapped_rad * deg
              << " deg, with the study's parameters " << r.study_rad * deg << " deg\n";
  }
  return 0;
}

bool CalibrateCommand::parsed() const { return command_->parsed(); }

namespace {

// The soft law's config: the record's base with the Hertz-Mindlin law.
dem::DemConfig SoftLawConfig(const dem::DemConfig& base) {
  dem::DemConfig soft = base;
  soft.contact_law = dem::ContactLawKind::kHertzMindlin;
  return soft;
}

// The soft law's dashpot first: a handful of single-sphere drop tests.
void CalibrateSoftDashpot(dem::CalibrationRecord* record) {
  const dem::DesignOptions& o = record->options;
  const dem::DemConfig soft = SoftLawConfig(record->base);
  record->soft_damping =
      dem::CalibrateSoftDamping(soft, o.material, o.drop_diameter_m, o.drop_height_m);
  record->soft_time_step_s = dem::LabTimeStep(soft, o.material);
  std::cout << "soft law: soft_restitution_scale " << record->soft_damping->scale
            << " gives the drop test's restitution " << record->base.material.restitution
            << std::endl;
  if (record->base.contact_law == dem::ContactLawKind::kHertzMindlin) {
    record->base.knobs.soft_restitution_scale = record->soft_damping->scale;
  }
}

// The design's lab runs, each printed as it ends and journaled; every heap's particles and
// profile go to `heaps` as it settles, so that a long design leaves its data behind even
// when it is stopped, and the estimator can be checked on them.
void RunLabDesign(dem::CalibrationRecord* record, const std::filesystem::path& heaps,
                  dem::LabJournal* journal) {
  const dem::DesignOptions& o = record->options;
  const double deg = 180.0 / std::numbers::pi;
  record->design = dem::RunDesign(
      record->base, o,
      [&](const dem::LabRun& run, int done, int total) {
        std::cout << "run " << done << "/" << total << " (" << run.role << ", seed " << run.seed
                  << (run.resumed ? ", from the journal" : "") << "): restitution "
                  << run.drop.restitution << ", rest angle on steel "
                  << run.incline.rest_angle_rad * deg << " deg, repose " << run.heap.angle_rad * deg
                  << " +- " << run.heap.surface.standard_error_rad * deg << " deg (ring max "
                  << run.heap.surface.ring_max_angle_rad * deg << "), height "
                  << run.heap.height_m * 1e3 << " mm, foot radius " << run.heap.radius_m * 1e3
                  << " mm, draw-down " << run.draw_down.angle_rad * deg << " deg"
                  << (run.draw_down.Bounded() ? " (a flank too long for the box)" : "")
                  << ", slump " << run.box_flow.slope.angle_rad * deg << " deg, "
                  << run.heap.wall_s + run.draw_down.wall_s + run.box_flow.wall_s << " s wall, "
                  << run.cpu_s << " s CPU" << std::endl;
        // A run from the journal has no grains: its dumps are the session's that made it.
        if (o.heap_particles > 0 && !run.resumed) {
          dem::WriteHeapDump(heaps, "run" + std::to_string(done) + "_" + run.role, run.heap);
        }
      },
      journal);
  dem::DemConfig chosen = record->base;
  chosen.knobs = record->design.chosen;
  record->pairs = dem::MappedPairs(chosen, o.material);
}

// One heap poured with the soft law at the chosen knobs (its own keys for the impulse
// design's rolling and friction).
void PourSoftHeap(dem::CalibrationRecord* record, int particles, std::uint64_t seed,
                  const std::filesystem::path& heaps) {
  record->soft_knobs = record->design.chosen;
  record->soft_knobs.soft_restitution_scale = record->soft_damping->scale;
  if (record->base.contact_law == dem::ContactLawKind::kImpulse) {
    record->soft_knobs.soft_rolling_scale = record->design.chosen.rolling_scale;
    record->soft_knobs.soft_friction_scale = record->design.chosen.friction_scale;
  }
  dem::DemConfig c = SoftLawConfig(record->base);
  c.knobs = record->soft_knobs;
  c.time_step_s = record->soft_time_step_s;
  const dem::DesignOptions& o = record->options;
  record->soft_heap = dem::RunHeapTest(c, o.material, particles, seed, o.heap);
  dem::WriteHeapDump(heaps, "soft", *record->soft_heap);
}

// Prints each verified response against its target; true when every one is met.
bool ReportVerified(const dem::CalibrationRecord& record) {
  bool ok = true;
  for (const auto& v : record.design.verified) {
    double tolerance = 0.0;
    for (const auto& a : record.design.analyses) {
      if (a.response == v.response) tolerance = a.tolerance;
    }
    if (std::isnan(v.mean)) {
      std::cout << dem::ResponseName(v.response) << ": the surface predicts " << v.predicted
                << " against " << v.target << ", not verified (--verify-seeds 0)\n";
      ok = false;
      continue;
    }
    if (!(tolerance > 0.0)) {  // a plausibility figure (the slump angle), not a target
      std::cout << dem::ResponseName(v.response) << ": " << v.mean << " +- " << v.sd
                << " (seed-to-seed sd) beside " << v.target << " (no lab figure)\n";
      continue;
    }
    const bool met = std::fabs(v.residual) <= tolerance;
    std::cout << dem::ResponseName(v.response) << ": " << v.mean << " +- " << v.sd
              << " (seed-to-seed sd) against " << v.target << " +- " << tolerance << ": "
              << (met ? "met" : "MISSED") << "\n";
    ok = ok && met;
  }
  return ok;
}

}  // namespace

dem::CalibrationRecord CalibrateCommand::MakeRecord() const {
  const scenarios::Scenario scenario =
      file_.empty() ? scenarios::LoadScenarioText("name: calibration\n", "<calibrate>", {})
                    : scenarios::LoadScenario(file_, {});
  dem::CalibrationRecord record;
  record.base = scenario.dem;
  record.base.threads = threads_;
  record.base.contact_law =
      law_ == "impulse" ? dem::ContactLawKind::kImpulse : dem::ContactLawKind::kHertzMindlin;
  dem::DesignOptions& o = record.options;
  o.material = scenario.line.material;
  o.heap_particles = heap_particles_;
  o.draw_down_particles = draw_down_particles_;
  o.draw_down = dem::DrawDownBoxFor(o.material);  // the arching rule for its top size
  o.box_flow_particles = box_flow_particles_;
  o.box_flow = dem::BoxFlowBoxFor(o.material);
  o.lab_time_step_s = lab_time_step_s_;
  if (drain_max_s_ > 0.0) {
    o.draw_down.fill.drain_max_s = drain_max_s_;
    o.box_flow.fill.drain_max_s = drain_max_s_;
  }
  o.replicates = replicates_;
  o.centre_points = centre_points_;
  o.verify_seeds = verify_seeds_;
  o.seed = seed_;
  o.jobs = jobs_;
  o.program_version = ProgramVersion();
  if (!factors_.empty()) {
    o.factors.clear();
    for (const auto& f : factors_) o.factors.push_back(ParseFactor(f));
  } else if (law_ == "hertz_mindlin") {
    // The soft law's restitution knob is its dashpot's, the drop test's; the heap's knobs
    // over the impulse design's ranges (docs/calibration.md).
    o.factors = {{"soft_rolling_scale", 0.4, 1.0},
                 {"soft_friction_scale", 0.75, 1.25},
                 {"adhesion_scale", 0.5, 2.0}};
  }
  for (const auto& f : o.factors) {
    if (!dem::KnobBelongsToLaw(f.name, record.base.contact_law)) {
      throw std::invalid_argument("--factor " + f.name + ": not read by --law " + law_ +
                                  " (the soft_* knobs are hertz_mindlin's, rolling_scale, "
                                  "restitution_scale and friction_scale the impulse law's, "
                                  "adhesion_scale both's)");
    }
  }
  return record;
}

int CalibrateCommand::Run() const {
  if (segregation_->parsed()) return segregation_->Run();
  if (experiment_->parsed()) return experiment_->Run();
  if (edge_rebound_->parsed()) return edge_rebound_->Run();
  dem::CalibrationRecord record = MakeRecord();
  std::filesystem::create_directories(out_dir_);
  if (heap_only_) return RunHeapOnly(record.base, record.options);
  if (draw_down_only_) return RunDrawDownOnly(record.base, record.options);
  if (box_flow_only_) return RunBoxFlowOnly(record.base, record.options);
  if (incline_only_) return RunInclineOnly(record.base, record.options);
  const std::filesystem::path journal_path =
      std::filesystem::path(out_dir_) / dem::LabJournal::kFileName;
  if (!resume_ && std::filesystem::exists(journal_path) &&
      std::filesystem::file_size(journal_path) > 0) {
    throw std::invalid_argument(journal_path.string() +
                                " holds an earlier design's lab runs: pass --resume to reuse "
                                "them (only the missing runs are made), or choose another --out");
  }
  CalibrateSoftDashpot(&record);
  const std::filesystem::path heaps = std::filesystem::path(out_dir_) / "heaps";
  // Every run is journaled as it ends (lab_runs.csv), so a stopped design resumes.
  dem::LabJournal journal(journal_path, record.base, record.options);
  if (resume_) {
    std::cout << "resume: " << journal.path().string() << " holds " << journal.reusable()
              << " run(s) of this set-up (" << journal.other_setup() << " of another set-up, "
              << journal.unreadable() << " unreadable row(s) skipped)" << std::endl;
  }
  RunLabDesign(&record, heaps, &journal);
  if (soft_heap_particles_ > 0) PourSoftHeap(&record, soft_heap_particles_, seed_, heaps);
  for (const auto& path : dem::WriteCalibrationReport(out_dir_, record)) {
    std::cout << "wrote " << path.string() << "\n";
  }
  return ReportVerified(record) ? 0 : 1;
}

Command AddCalibrateCommand(CLI::App& app) {
  auto command = std::make_shared<const CalibrateCommand>(app);
  return {command->app(), [command] { return command->Run(); }};
}

}  // namespace sampleline::twin
