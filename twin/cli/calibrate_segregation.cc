#include "twin/cli/calibrate_segregation.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "scenarios/scenario.h"
#include "twin/analysis/csv_fields.h"
#include "twin/analysis/landing_csv.h"
#include "twin/analysis/landing_kernel_report.h"
#include "twin/analysis/segregation_fit_plot.h"
#include "twin/labels.h"

namespace sampleline::twin {
namespace {

constexpr const char* kHeader = "seed,bin_start_s,bin_end_s,class,diameter_m,mass_kg";

}  // namespace

plant::DischargeRuns ReadDischargeCsv(const std::filesystem::path& path,
                                      const plant::MaterialConfig& material) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path.string() + ": cannot open the discharge data");
  std::string text;
  int line = 0;
  if (!std::getline(in, text) || (++line, text != kHeader)) {
    BadCsvField(path, 1, "header", text, std::string("expected '") + kHeader + "'");
  }
  const std::size_t classes = material.classes.size();
  double bin_s = 0.0;
  std::map<long long, std::vector<plant::PerClass>> runs;
  std::map<long long, std::vector<std::vector<bool>>> seen;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty()) continue;
    const std::vector<std::string> f = SplitCsvRow(text);
    if (f.size() != 6) BadCsvField(path, line, "row", text, "expected 6 comma-separated columns");
    const long long seed = CsvInteger(path, line, "seed", f[0]);
    const double t0 = CsvNumber(path, line, "bin_start_s", f[1]);
    const double t1 = CsvNumber(path, line, "bin_end_s", f[2]);
    if (!(t1 > t0 && t0 >= 0.0)) {
      BadCsvField(path, line, "bin_end_s", f[2], "expected bin_end_s > bin_start_s >= 0");
    }
    if (bin_s == 0.0) bin_s = t1 - t0;
    if (std::fabs((t1 - t0) - bin_s) > 1e-9 * bin_s) {
      BadCsvField(path, line, "bin_end_s", f[2],
                  "every bin must be " + Significant(bin_s, 9) + " s wide");
    }
    const double index = t0 / bin_s;
    const long bin = std::lround(index);
    if (std::fabs(index - static_cast<double>(bin)) > 1e-6) {
      BadCsvField(path, line, "bin_start_s", f[1],
                  "bins must start at multiples of " + Significant(bin_s, 9) + " s");
    }
    const std::size_t c = CsvSizeClass(path, line, f[3], f[4], material);
    const double kg = CsvNumber(path, line, "mass_kg", f[5]);
    if (kg < 0.0) BadCsvField(path, line, "mass_kg", f[5], "expected a mass >= 0");
    auto& curve = runs[seed];
    auto& marks = seen[seed];
    if (curve.size() <= static_cast<std::size_t>(bin)) {
      curve.resize(static_cast<std::size_t>(bin) + 1, plant::PerClass(classes, 0.0));
      marks.resize(static_cast<std::size_t>(bin) + 1, std::vector<bool>(classes, false));
    }
    if (marks[static_cast<std::size_t>(bin)][c]) {
      BadCsvField(path, line, "class", f[3],
                  "a second row for seed " + f[0] + ", bin " + f[1] + " s");
    }
    marks[static_cast<std::size_t>(bin)][c] = true;
    curve[static_cast<std::size_t>(bin)][c] = kg;
  }
  if (runs.empty()) throw std::invalid_argument(path.string() + ": no data rows after the header");
  plant::DischargeRuns data;
  for (auto& [seed, curve] : runs) {
    data.seeds.push_back(seed);
    plant::DischargeCurves d;
    d.bin_s = bin_s;
    d.mass_kg = std::move(curve);
    data.runs.push_back(std::move(d));
  }
  return data;
}

CalibrateSegregationCommand::CalibrateSegregationCommand(CLI::App& calibrate) {
  command_ = calibrate.add_subcommand(
      "segregation",
      "Fit the belt segregation model's parameters to per-class discharge flow at belt 2's "
      "head pulley (particle runs), with 95 % intervals, and write the report");
  command_
      ->add_option("DATA", data_, "Discharge CSV, one per configuration: " + std::string(kHeader))
      ->required()
      ->check(CLI::ExistingFile);
  command_
      ->add_option("--scenario", scenarios_,
                   "Scenario giving the plant of each DATA file in turn (none: the built-in plant)")
      ->check(CLI::ExistingFile);
  command_->add_option("--fit", fit_, "Parameters to fit (repeatable)")
      ->capture_default_str()
      ->check(CLI::IsMember(plant::FittableSegregationParameters()));
  command_
      ->add_option("--landings", landings_,
                   "The runs' landings.csv (repeatable): measure the transfer's landing kernel "
                   "on them and fit with it")
      ->check(CLI::ExistingFile);
  command_->add_flag("--evaluate", evaluate_,
                     "Do not fit: compare the model at the scenario's values (and the measured "
                     "landing kernel) with the runs; exit 0 when it lies within their "
                     "seed-to-seed spread in every data file, 1 when not");
  command_->add_option("--out", out_dir_, "Report folder")->capture_default_str();
}

bool CalibrateSegregationCommand::parsed() const { return command_->parsed(); }

namespace {

// The data files with their plants: one experiment each, its increment the runs' mean mass
// per class; `plants` hears each file's plant for the report.
std::vector<plant::SegregationExperiment> LoadExperiments(
    const std::vector<std::string>& data_files, const std::vector<std::string>& scenario_files,
    plant::SegregationFitSetup* setup, std::vector<std::string>* plants) {
  std::vector<plant::SegregationExperiment> experiments;
  for (std::size_t i = 0; i < data_files.size(); ++i) {
    const scenarios::Scenario scenario =
        scenario_files.empty()
            ? scenarios::LoadScenarioText("name: calibration\n", "<calibrate>", {})
            : scenarios::LoadScenario(scenario_files[i], {});
    const plant::LineConfig& line = scenario.line;
    plant::SegregationExperiment e;
    e.name = std::filesystem::path(data_files[i]).filename().string();
    e.data = ReadDischargeCsv(data_files[i], line.material);
    plant::PerClass increment(line.material.classes.size(), 0.0);
    for (const plant::DischargeCurves& run : e.data.runs) {
      const plant::PerClass total = run.Total();
      for (std::size_t c = 0; c < total.size(); ++c) increment[c] += total[c] / e.data.runs.size();
    }
    e.trip = plant::SegregationTrip::FromLine(line, increment);
    // The parameters not fitted, and the grid, come from the first file's plant.
    if (i == 0) setup->config = line.belts.segregation;
    plants->push_back(scenario_files.empty()
                          ? "the built-in plant"
                          : std::filesystem::path(scenario_files[i]).filename().string());
    experiments.push_back(std::move(e));
  }
  return experiments;
}

using LandingKernels = std::vector<std::pair<std::string, plant::LandingKernelFit>>;

// The landing kernel, measured on the runs' grains (all files pooled first, then each alone
// for the report); the pooled one replaces the setup's landing_* values.
LandingKernels MeasureLandingKernels(const std::vector<std::string>& landing_files,
                                     const std::vector<plant::SegregationExperiment>& experiments,
                                     plant::SegregationFitSetup* setup) {
  LandingKernels kernels;
  if (landing_files.empty()) return kernels;
  const plant::SegregationExperiment& first = experiments.front();
  const plant::MaterialConfig& material = first.trip.material;
  const double t = first.trip.belts.transfer_time_s;
  const double drop_m =
      0.5 * plant::kGravityMPerS2 * t * t;  // the experiment's default drop (g t^2 / 2)
  std::vector<double> diameters;
  for (const plant::SizeClass& c : material.classes) diameters.push_back(c.diameter_m);
  const double reference =
      plant::PileSegregation::ResolveParameters(setup->config, material).mean_diameter_m;
  std::vector<plant::LandingSample> pooled;
  for (std::size_t i = 0; i < landing_files.size(); ++i) {
    const std::vector<plant::LandingSample> one = ReadLandingCsv(
        landing_files[i], material, drop_m, static_cast<long long>(i) * 1000000000LL);
    pooled.insert(pooled.end(), one.begin(), one.end());
    kernels.emplace_back(std::filesystem::path(landing_files[i]).filename().string(),
                         plant::FitLandingKernel(one, diameters, reference));
  }
  kernels.insert(kernels.begin(),
                 {"all files", plant::FitLandingKernel(pooled, diameters, reference)});
  const plant::LandingKernel& k = kernels.front().second.kernel;
  setup->config.landing_spread_m = k.spread_m;
  setup->config.landing_spread_exponent = k.spread_exponent;
  setup->config.landing_shift_m = k.shift_m;
  setup->config.landing_shift_per_ln_d_m = k.shift_per_ln_d_m;
  setup->config.landing_laplace = k.family == plant::LandingFamily::kLaplace;
  setup->config.landing_asymmetry = k.asymmetry;
  return kernels;
}

// segregation_fit_curves.csv: per file, bin and class, the runs' mean and the fitted mass.
void WriteFitCurves(const std::filesystem::path& path,
                    const std::vector<plant::SegregationExperiment>& experiments,
                    const plant::SegregationFitResult& fit) {
  std::ofstream out(path);
  out << "data,bin_start_s,bin_end_s,class,diameter_m,observed_mean_kg,fitted_kg\n";
  out << std::setprecision(9);
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    const plant::DischargeCurves& model = fit.fitted[e];
    const plant::DischargeRuns& data = experiments[e].data;
    const plant::MaterialConfig& material = experiments[e].trip.material;
    for (std::size_t b = 0; b < model.mass_kg.size(); ++b) {
      for (std::size_t c = 0; c < model.mass_kg[b].size(); ++c) {
        double mean = 0.0;
        for (const plant::DischargeCurves& run : data.runs) {
          if (b < run.mass_kg.size()) mean += run.mass_kg[b][c] / data.runs.size();
        }
        out << experiments[e].name << "," << b * model.bin_s << "," << (b + 1) * model.bin_s << ","
            << c << "," << material.classes[c].diameter_m << "," << mean << ","
            << model.mass_kg[b][c] << "\n";
      }
    }
  }
}

// The report's head: the data files, their plants, runs and bins.
void WriteDataTable(std::ostream& md, const std::vector<plant::SegregationExperiment>& experiments,
                    const std::vector<std::string>& plants) {
  md << "# Segregation fit\n\n| data | plant | runs (seeds) | bin (s) |\n|---|---|---|---|\n";
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    const plant::DischargeRuns& data = experiments[e].data;
    md << "| " << experiments[e].name << " | " << plants[e] << " | " << data.runs.size() << " (";
    for (std::size_t r = 0; r < data.seeds.size(); ++r) md << (r ? " " : "") << data.seeds[r];
    md << ") | " << data.runs.front().bin_s << " |\n";
  }
}

void WriteParameterTable(std::ostream& md, const plant::SegregationFitResult& fit, bool evaluated) {
  if (evaluated) {
    md << "\n**Evaluated, not fitted:** the model at the start values below (the intervals are "
          "the local ones there).\n";
  }
  md << "\n| parameter | start | estimate | 95 % interval | sd of ln |\n|---|---|---|---|---|\n";
  for (const plant::FittedParameter& f : fit.parameters) {
    md << "| `" << f.name << "` | " << Significant(f.start, 6) << " | "
       << Significant(f.estimate, 6) << " | " << Significant(f.lower_95, 6) << " .. "
       << Significant(f.upper_95, 6) << " | " << Significant(f.log_sd, 3) << " |\n";
  }
}

// The misfit against each file's seed-to-seed spread, with one plot per file written into
// `out_dir`. Returns whether the model lies within the spread in every file.
bool WriteSpreadTable(std::ostream& md,
                      const std::vector<plant::SegregationExperiment>& experiments,
                      const plant::SegregationFitResult& fit,
                      const std::filesystem::path& out_dir) {
  md << "\nMisfit against the runs' seed-to-seed spread (per bin and class; sd over runs, "
        "se = sd / sqrt(runs); the variance ratio mean((mean - model)^2) / mean(sd^2 / runs) is 1 "
        "for a model that is the runs' true mean, and its p-value against 2000 null data sets of "
        "Poisson particle counts around the model (twin/analysis/segregation_fit_plot.h); per "
        "class 2.5 "
        "... 15 mm, with p; within the spread: pooled p >= 0.05 and every class's p >= 0.01):\n\n| "
        "data | runs | cells | rms(mean - model) (g) | rms sd "
        "(g) | cells within 1 sd | within 2 se | variance ratio | p | per class |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  std::string plots;
  bool within = true;
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    const SpreadComparison s =
        CompareWithSpread(experiments[e].data, fit.fitted[e],
                          plant::ClassParticleMasses(experiments[e].trip.material));
    md << "| " << experiments[e].name << " | " << s.runs << " | " << s.cells << " | "
       << Significant(s.rms_misfit_kg * 1e3, 4) << " | " << Significant(s.rms_sd_kg * 1e3, 4)
       << " | " << Significant(100.0 * s.share_within_sd, 3) << " % | "
       << Significant(100.0 * s.share_within_2se, 3) << " % | " << Significant(s.variance_ratio, 3)
       << " | " << Significant(s.p_value, 2) << " |";
    for (std::size_t c = 0; c < s.class_variance_ratio.size(); ++c) {
      md << (c ? "; " : " ") << Significant(s.class_variance_ratio[c], 3) << " (p "
         << Significant(s.class_p_value[c], 2) << ")";
    }
    md << " |\n";
    within = within && s.WithinSpread();
    const std::filesystem::path svg =
        out_dir /
        ("segregation_fit_" + std::filesystem::path(experiments[e].name).stem().string() + ".svg");
    std::ofstream(svg) << SegregationFitSvg(experiments[e], fit.fitted[e]);
    plots += (plots.empty() ? "\nPlots: " : ", ") + svg.filename().string();
  }
  md << plots << "\n";
  return within;
}

// The report's tail: the parameters' correlation and how the fit went.
void WriteFitDiagnostics(std::ostream& md, const plant::SegregationFitResult& fit, double wall_s,
                         const std::filesystem::path& curves) {
  md << "\nCorrelation of the ln parameters:\n\n";
  const std::size_t p = fit.parameters.size();
  for (std::size_t a = 0; a < p; ++a) {
    md << "    ";
    for (std::size_t b = 0; b < p; ++b)
      md << std::setw(7) << Significant(fit.correlation[a * p + b], 3);
    md << "\n";
  }
  md << "\nResidual sd " << Significant(fit.residual_sd_kg * 1000.0, 4)
     << " g per bin and class over " << fit.residual_count << " residuals; " << fit.iterations
     << " iterations, " << fit.model_runs << " model runs, "
     << (fit.converged ? "converged" : "NOT converged") << " (" << fit.stop_reason
     << "); wall time " << Significant(wall_s, 3) << " s.\n\nCurves: " << curves.filename().string()
     << ".\n";
}

void PrintFitSummary(const plant::SegregationFitResult& fit, double wall_s, bool within,
                     const std::filesystem::path& report, const std::filesystem::path& curves) {
  for (const plant::FittedParameter& f : fit.parameters) {
    std::cout << f.name << ": " << f.estimate << " (95 % " << f.lower_95 << " .. " << f.upper_95
              << ", start " << f.start << ")\n";
  }
  std::cout << "residual sd " << fit.residual_sd_kg << " kg, " << fit.model_runs << " model runs, "
            << wall_s << " s\nwrote " << report.string() << "\nwrote " << curves.string() << "\n";
  std::cout << (within ? "the model lies within the runs' seed-to-seed spread in every file\n"
                       : "the model does NOT lie within the runs' seed-to-seed spread in every "
                         "file (variance ratio p < 0.05, or a file with one run)\n");
}

}  // namespace

int CalibrateSegregationCommand::Run() const {
  if (!scenarios_.empty() && scenarios_.size() != data_.size()) {
    throw std::invalid_argument("calibrate segregation: " + std::to_string(scenarios_.size()) +
                                " --scenario files for " + std::to_string(data_.size()) +
                                " data files (give none, or one per data file in order)");
  }
  plant::SegregationFitSetup setup;
  std::vector<std::string> plants;
  const std::vector<plant::SegregationExperiment> experiments =
      LoadExperiments(data_, scenarios_, &setup, &plants);
  const LandingKernels kernels = MeasureLandingKernels(landings_, experiments, &setup);
  setup.parameters = fit_;
  if (evaluate_) setup.solver.max_iterations = 0;
  const auto started = std::chrono::steady_clock::now();
  const plant::SegregationFitResult fit = plant::FitSegregation(setup, experiments);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const std::filesystem::path out_dir = out_dir_;
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path curves = out_dir / "segregation_fit_curves.csv";
  WriteFitCurves(curves, experiments, fit);
  const std::filesystem::path report = out_dir / "segregation_fit.md";
  std::ofstream md(report);
  WriteDataTable(md, experiments, plants);
  md << LandingKernelReport(kernels, setup.config);
  WriteParameterTable(md, fit, evaluate_);
  const bool within = WriteSpreadTable(md, experiments, fit, out_dir);
  WriteFitDiagnostics(md, fit, wall_s, curves);
  PrintFitSummary(fit, wall_s, within, report, curves);
  if (evaluate_) return within ? 0 : 1;
  return fit.converged ? 0 : 1;
}

}  // namespace sampleline::twin
