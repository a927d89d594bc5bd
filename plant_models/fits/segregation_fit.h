#pragma once

// Fits the segregation model's parameters to per-class discharge flow against time
// (particle runs of the belt transfer, or synthetic data), by least squares with
// intervals (segregation_least_squares.h). docs/segregation.md, "Fitting the model".
//
// Residuals: for every experiment (a plant configuration and its runs), run r, time bin b
// and class c, observed mass - model mass (kg in the bin), the model being one trip of the
// continuum model (segregation_trip.h) at the trial parameters through that experiment's
// plant. The runs of an experiment share its model curve, so the residual variance holds
// the runs' seed-to-seed spread as well as the model's misfit. Several experiments (the
// original and the improved plant) are fitted with one parameter set. The parameters are fitted in
// ln (all are positive scales), so their intervals are exp(ln p -+ t s): asymmetric.

#include <string>
#include <vector>

#include "plant_models/fits/segregation_least_squares.h"
#include "plant_models/fits/segregation_trip.h"
#include "plant_models/pile/segregation.h"

namespace sampleline::plant {

/// The parameters a fit may vary, by name: the config's percolation_scale_m,
/// diffusion_scale, belt_shear_rate_1_per_s and the options' belt_surface_speed_ratio,
/// pour_surface_speed_ratio. (Not the transfer shear rate: a pour's strain, hence the
/// discharge, does not depend on it.)
const std::vector<std::string>& FittableSegregationParameters();

/// The value in force (config zeros resolved to their documented defaults).
/// @throws std::invalid_argument naming the allowed names.
double SegregationParameterValue(const SegregationConfig& config, const SegregationOptions& options,
                                 const MaterialConfig& material, const std::string& name);
/// @throws std::invalid_argument on an unknown name or a value that is not > 0.
void SetSegregationParameter(SegregationConfig& config, SegregationOptions& options,
                             const std::string& name, double value);

/// Per-class discharge of particle runs (or synthetic runs): one DischargeCurves per run,
/// all with the same bin width, time zero the pile's front (first mass) at the pulley.
struct DischargeRuns {
  std::vector<long long> seeds;
  std::vector<DischargeCurves> runs;
};

/// One plant configuration's trip and the runs made through it.
struct SegregationExperiment {
  std::string name;
  SegregationTrip trip;
  DischargeRuns data;
};

struct SegregationFitSetup {
  SegregationConfig config;             // the values of the parameters not fitted, and the grid
  SegregationOptions options;           // likewise
  std::vector<std::string> parameters;  // the names to fit
  std::vector<double> start;            // their start values (empty: the values in force)
  LeastSquaresOptions solver;
};

struct FittedParameter {
  std::string name;
  double start = 0.0;
  double estimate = 0.0;
  double log_sd = 0.0;                    // standard error of ln(estimate)
  double lower_95 = 0.0, upper_95 = 0.0;  // exp(ln estimate -+ t(0.975, n - p) log_sd)
};

struct SegregationFitResult {
  std::vector<FittedParameter> parameters;
  std::vector<double> correlation;  // of the ln parameters, p x p row-major
  double residual_sd_kg = 0.0;      // sqrt(S / (n - p)), per bin and class
  int residual_count = 0;
  int iterations = 0;
  int model_runs = 0;
  bool converged = false;
  std::string stop_reason;
  SegregationConfig config;  // with the estimates
  SegregationOptions options;
  /// The model at the estimates, on each experiment's bins (in the experiments' order).
  std::vector<DischargeCurves> fitted;
};

/// @throws std::invalid_argument on no experiments, an experiment without runs, runs with
/// different bins or class counts, an unknown parameter, or a start of the wrong length.
SegregationFitResult FitSegregation(const SegregationFitSetup& setup,
                                    const std::vector<SegregationExperiment>& experiments);

}  // namespace sampleline::plant
