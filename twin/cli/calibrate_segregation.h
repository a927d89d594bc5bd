#pragma once

// `sampleline calibrate segregation`: fits the belt segregation model's parameters to
// per-class discharge flow leaving belt 2's head pulley (particle runs of the belt transfer,
// dem/belt_transfer_*), and writes the report (docs/segregation.md, "Fitting the model").
//   sampleline calibrate segregation DATA.csv... [--scenario FILE]... [--fit NAME]...
//       [--landings FILE]... [--evaluate] [--out DIR]
// DATA.csv: one row per run, bin and class (header required, any row order):
//   seed,bin_start_s,bin_end_s,class,diameter_m,mass_kg
// bins of one width from 0 (the pile's first mass at the pulley); `class` indexes the
// scenario's size classes and `diameter_m` must match that class's diameter.
// Each data file is one plant configuration's runs; the i-th --scenario FILE gives the
// i-th file's plant (belt speeds, lengths, material; none: the built-in plant for every
// file), and its increment is the runs' mean mass per class. One parameter set is fitted
// to all files at once (the original and the improved plant: one configuration alone
// leaves the parameters strongly correlated, docs/segregation.md). Exit status: 0 the fit
// converged, 1 it did not, 2 bad input.
// --landings FILE (the runs' landings.csv, twin/analysis/landing_csv.h; any number, of any of the
// configurations): the transfer's landing kernel is measured on their grains, pooled
// (plant_models/fits/landing_kernel_fit.h), and the fit runs with it in place of the first
// scenario's landing_* values; the report gives it per class and per file.
// --evaluate: no fitting; the model at the start values against the runs, exit 0 when it
// lies within their seed-to-seed spread in every file (twin/analysis/segregation_fit_plot.h,
// SpreadComparison::WithinSpread), 1 when not, 2 bad input.

#include <filesystem>
#include <string>
#include <vector>

#include "plant_models/config.h"
#include "plant_models/fits/segregation_fit.h"

namespace CLI {
class App;
}  // namespace CLI

namespace sampleline::twin {

/// Reads DATA.csv (format above) for a material's classes.
/// @throws std::invalid_argument naming the file, line, column, value and what is allowed.
plant::DischargeRuns ReadDischargeCsv(const std::filesystem::path& path,
                                      const plant::MaterialConfig& material);

class CalibrateSegregationCommand {
 public:
  /// Adds the `segregation` subcommand to `calibrate`.
  explicit CalibrateSegregationCommand(CLI::App& calibrate);
  bool parsed() const;
  /// @throws std::invalid_argument on bad input (exit 2 in main).
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::vector<std::string> data_;
  std::vector<std::string> scenarios_;
  std::vector<std::string> landings_;
  bool evaluate_ = false;
  std::vector<std::string> fit_ = {"percolation_scale_m", "diffusion_scale",
                                   "belt_surface_speed_ratio"};
  std::string out_dir_ = "results/calibration_segregation";
};

}  // namespace sampleline::twin
