#pragma once

// `sampleline calibrate segregation-experiment`: the virtual segregation experiment in the
// particle stage (dem/lab/belt_transfer_experiment.h; docs/segregation.md, "The particle runs"),
// seed by seed, for one plant configuration, writing the data that
// `sampleline calibrate segregation` fits.
//   sampleline calibrate segregation-experiment [--scenario FILE] [--particles N | --fraction F]
//       [--seed S]
//       [--seeds N] [--bin S] [--drop-height M] [--dynamic-ride S] [--active-zone on|off]
//       [--out DIR]
// --active-zone off: every particle simulated throughout the transfer and the discharge
// (the full simulation the active zone, dem/lab/belt_transfer_active_zone.h, is checked against).
// --fraction F: the particles of F times the configuration's nominal primary increment
// (Q A_p / V, the study), n = F M sum_j f_j / m_j (mass fractions f_j, particle masses m_j),
// so that the original and the improved plant are reduced alike.
// Output in DIR: discharge.csv (seed,bin_start_s,bin_end_s,class,diameter_m,mass_kg),
// profiles.csv (the pile on belt 1 after the pour and on belt 2 after the transfer, per
// column and class) and runs.csv (per seed: particles, masses, spill, phases, cost).
// Exit status: 0 every particle poured was discharged, 1 some spilled off the belts (the
// discharge then lacks their mass: see runs.csv), 2 bad input.

#include <cstdint>
#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace sampleline::twin {

class CalibrateSegregationExperimentCommand {
 public:
  /// Adds the `segregation-experiment` subcommand to `calibrate`.
  explicit CalibrateSegregationExperimentCommand(CLI::App& calibrate);
  bool parsed() const;
  /// @throws std::invalid_argument on bad input (exit 2 in main).
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::string scenario_;
  int particles_ = 1000;
  double fraction_ = 0.0;
  std::uint64_t seed_ = 1;
  int seeds_ = 3;
  double bin_s_ = 0.25;
  double drop_height_m_ = 0.0;
  double dynamic_ride_s_ = 0.0;
  std::string active_zone_ = "off";  // see BeltTransferSetup::active_zone
  double zone_rest_speed_ = 0.0;     // 0: ActiveZoneOptions' default
  double zone_settle_s_ = 0.0;
  std::string out_dir_ = "results/segregation_experiment";
};

}  // namespace sampleline::twin
