#include "twin/cli/calibrate_segregation_experiment.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "dem/lab/belt_transfer_experiment.h"
#include "dem/lab/lab_tools.h"
#include "plant_models/fits/segregation_trip.h"
#include "scenarios/scenario.h"
#include "twin/dem_factory.h"

namespace sampleline::twin {

CalibrateSegregationExperimentCommand::CalibrateSegregationExperimentCommand(CLI::App& calibrate) {
  command_ = calibrate.add_subcommand(
      "segregation-experiment",
      "Run the virtual segregation experiment (the primary increment poured onto belt 1, "
      "transferred onto belt 2 and discharged at its head, in the particle stage) seed by seed "
      "and write the discharge data `calibrate segregation` fits");
  command_->add_option("--scenario", scenario_, "Plant configuration (none: the built-in plant)")
      ->check(CLI::ExistingFile);
  command_->add_option("--particles", particles_, "Particles of the (reduced) increment")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  command_
      ->add_option("--fraction", fraction_,
                   "Particles of this fraction of the nominal primary increment (instead of "
                   "--particles)")
      ->check(CLI::Range(1e-4, 1.0));
  command_->add_option("--seed", seed_, "First seed")->capture_default_str();
  command_->add_option("--seeds", seeds_, "Seeds, from --seed on")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  command_->add_option("--bin", bin_s_, "Discharge bin (s)")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 100.0));
  command_
      ->add_option("--drop-height", drop_height_m_,
                   "Fall from belt 1 to belt 2 (m; 0: the free fall of belts.transfer_time_s)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  command_
      ->add_option("--dynamic-ride", dynamic_ride_s_,
                   "Seconds of belt 1's ride simulated in full before the rigid translation "
                   "(the kinematic ride's check)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 600.0));
  command_
      ->add_option("--active-zone", active_zone_,
                   "Carry the particles at rest on a belt away from the head edges and the "
                   "landing zone kinematically (on), or simulate every particle (off)")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  command_
      ->add_option("--zone-rest-speed", zone_rest_speed_,
                   "Active zone: a grain slower than this relative to its belt (m/s) is at rest "
                   "(0: the default)")
      ->check(CLI::Range(0.0, 1.0));
  command_
      ->add_option("--zone-settle", zone_settle_s_,
                   "Active zone: seconds at rest before a grain is carried (0: the default)")
      ->check(CLI::Range(0.0, 60.0));
  command_->add_option("--out", out_dir_, "Output folder")->capture_default_str();
}

bool CalibrateSegregationExperimentCommand::parsed() const { return command_->parsed(); }

namespace {

// --fraction F: the particles of F times the configuration's nominal primary increment
// (see the header), printed; else `particles`.
int ExperimentParticles(const plant::LineConfig& line, int particles, double fraction) {
  if (fraction <= 0.0) return particles;
  const plant::SegregationTrip nominal = plant::SegregationTrip::Nominal(line);
  double kg = 0.0, per_kg = 0.0;
  for (double m : nominal.increment_kg) kg += m;
  const plant::PerClass particle_kg = plant::ClassParticleMasses(line.material);
  for (std::size_t c = 0; c < particle_kg.size(); ++c) {
    per_kg += line.material.classes[c].mass_fraction / particle_kg[c];
  }
  const int n = static_cast<int>(std::lround(fraction * kg * per_kg));
  std::cout << "nominal increment " << kg << " kg = " << std::lround(kg * per_kg)
            << " particles; fraction " << fraction << ": " << n << " particles\n";
  return n;
}

constexpr const char* kRunsHeader =
    "seed,particles,poured_count,poured_kg,discharged_kg,splashed_count,splashed_kg,"
    "spilled_count,spilled_kg,"
    "drop_height_m,pour_s,transfer_s,discharge_s,ride_1_translation_m,"
    "ride_2_translation_m,ride_check_s,ride_rms_displacement_m,ride_max_displacement_m,"
    "steps,particle_steps,carried_particle_steps,active_zone,zone_head_1_m,landing_x_m,"
    "zone_landing_m,zone_head_2_m,zone_carries,zone_releases,max_wall_penetration,cpu_s\n";

// A seed's masses over the classes, and its per-class counts as runs.csv lists them.
struct SeedTotals {
  double poured = 0.0, discharged = 0.0, spill = 0.0;
  int spill_count = 0;
  std::string counts, splash_counts, splash_kg;
};

SeedTotals Totals(const dem::BeltTransferRun& run) {
  SeedTotals t;
  const std::vector<double> total = run.discharge.Total();
  for (std::size_t c = 0; c < run.poured_kg.size(); ++c) {
    t.poured += run.poured_kg[c];
    t.discharged += total[c];
    t.spill += run.spilled_kg[c];
    t.spill_count += run.spilled_count[c];
    t.counts += (c ? " " : "") + std::to_string(run.poured_count[c]);
    t.splash_counts += (c ? " " : "") + std::to_string(run.splashed_count[c]);
    std::ostringstream kg;
    kg << std::setprecision(6) << run.splashed_kg[c];
    t.splash_kg += (c ? " " : "") + kg.str();
  }
  return t;
}

void WriteRunRow(std::ostream& runs, std::uint64_t seed, int particles,
                 const std::string& active_zone, const dem::BeltTransferRun& run,
                 const SeedTotals& t) {
  runs << seed << "," << particles << "," << t.counts << "," << t.poured << "," << t.discharged
       << "," << t.splash_counts << "," << t.splash_kg << "," << t.spill_count << "," << t.spill
       << "," << run.drop_height_m << "," << run.pour_s << "," << run.transfer_s << ","
       << run.discharge_s << "," << run.ride_1_translation_m << "," << run.ride_2_translation_m
       << "," << run.ride.simulated_s << "," << run.ride.rms_displacement_m << ","
       << run.ride.max_displacement_m << "," << run.steps << "," << run.particle_steps << ","
       << run.carried_particle_steps << "," << active_zone << "," << run.zone_head_1_m << ","
       << run.landing_x_m << "," << run.zone_landing_m << "," << run.zone_head_2_m << ","
       << run.zone_carries << "," << run.zone_releases << "," << run.max_wall_penetration_fraction
       << "," << run.cpu_s << std::endl;
}

}  // namespace

int CalibrateSegregationExperimentCommand::Run() const {
  const scenarios::Scenario scenario =
      scenario_.empty()
          ? scenarios::LoadScenarioText("name: segregation-experiment\n", "<calibrate>", {})
          : scenarios::LoadScenario(scenario_, {});
  dem::BeltTransferSetup setup;
  setup.line = scenario.line;
  setup.dem = scenario.dem;
  const int particles = ExperimentParticles(setup.line, particles_, fraction_);
  setup.particles = particles;
  setup.bin_s = bin_s_;
  setup.drop_height_m = drop_height_m_;
  setup.dynamic_ride_s = dynamic_ride_s_;
  setup.active_zone = active_zone_ == "on";
  if (zone_rest_speed_ > 0.0) setup.zone.rest_speed_m_per_s = zone_rest_speed_;
  if (zone_settle_s_ > 0.0) setup.zone.settle_s = zone_settle_s_;
  const std::vector<double> diameters = dem::ClassDiameters(setup.line.material);
  std::filesystem::create_directories(out_dir_);
  const std::filesystem::path dir(out_dir_);
  std::ofstream discharge(dir / "discharge.csv");
  std::ofstream profiles(dir / "profiles.csv");
  std::ofstream runs(dir / "runs.csv");
  std::ofstream landings(dir / "landings.csv");
  dem::WriteDischargeHeader(discharge);
  dem::WriteLandingHeader(landings);
  dem::WriteProfileHeader(profiles);
  runs << kRunsHeader;
  runs << std::setprecision(9);
  bool spilled = false;
  for (int i = 0; i < seeds_; ++i) {
    const std::uint64_t seed = seed_ + static_cast<std::uint64_t>(i);
    const dem::BeltTransferRun run = dem::RunBeltTransfer(setup, seed, [&](const std::string& p) {
      std::cout << "seed " << seed << ": " << p << std::endl;
    });
    const SeedTotals t = Totals(run);
    spilled = spilled || t.spill_count > 0;
    for (const auto& x : run.spills) {
      std::cerr << "seed " << seed << ": a particle spilled at x " << x[0] << " m, y " << x[1]
                << " m, t " << x[2] << " s\n";
    }
    run.discharge.WriteRows(discharge, static_cast<std::int64_t>(seed), diameters);
    dem::WriteProfileRows(profiles, run);
    dem::WriteLandingRows(landings, seed, run.landings, diameters);
    WriteRunRow(runs, seed, particles, active_zone_, run, t);
    std::cout << "seed " << seed << ": " << particles << " particles, " << t.poured
              << " kg poured, " << t.discharged << " kg discharged, " << t.spill_count
              << " spilled, " << run.particle_steps << " particle-steps ("
              << run.carried_particle_steps << " carried), " << run.cpu_s << " s CPU" << std::endl;
  }
  std::cout << "wrote " << (dir / "discharge.csv").string()
            << ", profiles.csv, runs.csv, landings.csv\n";
  return spilled ? 1 : 0;
}

}  // namespace sampleline::twin
