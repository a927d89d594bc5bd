#include "plant_models/fits/segregation_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("segregation fit: " + what);
}

std::string AllowedNames() {
  std::string s;
  for (const std::string& n : FittableSegregationParameters()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::size_t Bins(const DischargeRuns& data) {
  std::size_t bins = 0;
  for (const DischargeCurves& run : data.runs) bins = std::max(bins, run.mass_kg.size());
  return bins;
}

}  // namespace

const std::vector<std::string>& FittableSegregationParameters() {
  // Not transfer_shear_rate_1_per_s: a pour lasts one slope run, t_run ~ 1 / gamma_t, so
  // its strain, and the discharge, do not depend on it (docs/segregation.md).
  static const std::vector<std::string> names = {
      "percolation_scale_m", "diffusion_scale", "belt_surface_speed_ratio",
      "belt_shear_rate_1_per_s", "pour_surface_speed_ratio"};
  return names;
}

double SegregationParameterValue(const SegregationConfig& config, const SegregationOptions& options,
                                 const MaterialConfig& material, const std::string& name) {
  if (name == "belt_surface_speed_ratio") return options.belt_surface_speed_ratio;
  if (name == "pour_surface_speed_ratio") return options.pour_surface_speed_ratio;
  const SegregationParameters p = PileSegregation::ResolveParameters(config, material);
  if (name == "percolation_scale_m") return p.percolation_scale_m;
  if (name == "diffusion_scale") return p.diffusion_scale;
  if (name == "belt_shear_rate_1_per_s") return p.belt_shear_rate_1_per_s;
  throw std::invalid_argument("segregation fit: unknown parameter '" + name +
                              "' (allowed: " + AllowedNames() + ")");
}

void SetSegregationParameter(SegregationConfig& config, SegregationOptions& options,
                             const std::string& name, double value) {
  Require(std::isfinite(value) && value > 0.0, name + " must be > 0, got " + std::to_string(value));
  if (name == "belt_surface_speed_ratio") {
    options.belt_surface_speed_ratio = value;
  } else if (name == "pour_surface_speed_ratio") {
    options.pour_surface_speed_ratio = value;
  } else if (name == "percolation_scale_m") {
    config.percolation_scale_m = value;
  } else if (name == "diffusion_scale") {
    config.diffusion_scale = value;
  } else if (name == "belt_shear_rate_1_per_s") {
    config.belt_shear_rate_1_per_s = value;
  } else {
    throw std::invalid_argument("segregation fit: unknown parameter '" + name +
                                "' (allowed: " + AllowedNames() + ")");
  }
}

namespace {

// Checks one experiment's runs against its material; returns their common bin width.
double CheckRuns(const SegregationExperiment& e) {
  Require(!e.data.runs.empty(), "experiment '" + e.name + "' has no runs");
  const double bin_s = e.data.runs.front().bin_s;
  const std::size_t classes = e.trip.material.classes.size();
  for (std::size_t r = 0; r < e.data.runs.size(); ++r) {
    const DischargeCurves& run = e.data.runs[r];
    const std::string which = "experiment '" + e.name + "' run " + std::to_string(r);
    Require(run.bin_s == bin_s, which + " has bins of " + std::to_string(run.bin_s) +
                                    " s, its first run " + std::to_string(bin_s) + " s");
    for (const PerClass& bin : run.mass_kg) {
      Require(bin.size() == classes, which + " has " + std::to_string(bin.size()) +
                                         " classes, the material " + std::to_string(classes));
    }
  }
  return bin_s;
}

// The fit's model over log parameters: the configuration they make, each experiment's
// discharge on its fixed bins, and the residuals against every run.
struct SegregationProblem {
  const SegregationFitSetup& setup;
  const std::vector<SegregationExperiment>& experiments;
  std::vector<double> bin_s;
  std::vector<std::size_t> bins;

  void Configure(const std::vector<double>& log_values, SegregationConfig& config,
                 SegregationOptions& options) const {
    config = setup.config;
    options = setup.options;
    for (std::size_t k = 0; k < setup.parameters.size(); ++k) {
      SetSegregationParameter(config, options, setup.parameters[k], std::exp(log_values[k]));
    }
  }

  // The residual count must not change with the parameters, but the model's discharge time
  // does (its time zero is the expected front of its body, segregation_trip.h, and the
  // landing spread lengthens the pile). So each experiment's bins are fixed at the start:
  // the data's or the model's at the start values, whichever is more, and two more (so few
  // that the residual variance, which counts them, is not deflated by empty bins); a tail
  // beyond them is folded into the last bin, so that mass is still kept. Bins past the
  // data's last count against the model as observed zeros.
  void FixBins(const std::vector<double>& log_start) {
    SegregationConfig config;
    SegregationOptions options;
    Configure(log_start, config, options);
    for (std::size_t e = 0; e < experiments.size(); ++e) {
      const std::size_t at_start =
          SimulateDischarge(experiments[e].trip, config, options, bin_s[e]).mass_kg.size();
      bins[e] = std::max(bins[e], at_start) + 2;
    }
  }

  DischargeCurves Model(const SegregationConfig& config, const SegregationOptions& options,
                        std::size_t e) const {
    DischargeCurves curve = SimulateDischarge(experiments[e].trip, config, options, bin_s[e],
                                              static_cast<int>(bins[e]));
    while (curve.mass_kg.size() > bins[e]) {
      const PerClass tail = curve.mass_kg.back();
      curve.mass_kg.pop_back();
      for (std::size_t c = 0; c < tail.size(); ++c) curve.mass_kg.back()[c] += tail[c];
    }
    return curve;
  }

  std::vector<double> Residuals(const std::vector<double>& log_values) const {
    SegregationConfig config;
    SegregationOptions options;
    Configure(log_values, config, options);
    std::vector<double> r;
    for (std::size_t e = 0; e < experiments.size(); ++e) {
      const DischargeCurves curve = Model(config, options, e);
      for (const DischargeCurves& run : experiments[e].data.runs) {
        for (std::size_t b = 0; b < curve.mass_kg.size(); ++b) {
          for (std::size_t c = 0; c < curve.mass_kg[b].size(); ++c) {
            const double observed = b < run.mass_kg.size() ? run.mass_kg[b][c] : 0.0;
            r.push_back(observed - curve.mass_kg[b][c]);
          }
        }
      }
    }
    return r;
  }
};

// The start values (the setup's, else the configuration's), each checked by setting it.
std::vector<double> StartValues(const SegregationFitSetup& setup, const MaterialConfig& material) {
  const std::size_t p = setup.parameters.size();
  std::vector<double> start = setup.start;
  if (start.empty()) {
    for (const std::string& name : setup.parameters) {
      start.push_back(SegregationParameterValue(setup.config, setup.options, material, name));
    }
  }
  Require(start.size() == p, "start has " + std::to_string(start.size()) + " values for " +
                                 std::to_string(p) + " parameters");
  for (std::size_t k = 0; k < p; ++k) {
    SegregationConfig probe_config = setup.config;
    SegregationOptions probe_options = setup.options;
    SetSegregationParameter(probe_config, probe_options, setup.parameters[k], start[k]);
  }
  return start;
}

// The estimates with their 95 % intervals and correlations, and the solver's account.
SegregationFitResult Summarise(const SegregationFitSetup& setup, const std::vector<double>& start,
                               const LeastSquaresResult& ls, std::size_t experiments) {
  const std::size_t p = setup.parameters.size();
  SegregationFitResult out;
  for (std::size_t k = 0; k < p; ++k) {
    FittedParameter f;
    f.name = setup.parameters[k];
    f.start = start[k];
    f.estimate = std::exp(ls.u[k]);
    f.log_sd = std::sqrt(ls.covariance[k * p + k]);
    f.lower_95 = std::exp(ls.u[k] - ls.half_width_95[k]);
    f.upper_95 = std::exp(ls.u[k] + ls.half_width_95[k]);
    out.parameters.push_back(f);
  }
  out.correlation.assign(p * p, 0.0);
  for (std::size_t a = 0; a < p; ++a) {
    for (std::size_t b = 0; b < p; ++b) {
      out.correlation[a * p + b] =
          ls.covariance[a * p + b] / std::sqrt(ls.covariance[a * p + a] * ls.covariance[b * p + b]);
    }
  }
  out.residual_sd_kg = std::sqrt(ls.residual_variance);
  out.residual_count = static_cast<int>(ls.residuals.size());
  out.iterations = ls.iterations;
  out.model_runs = ls.evaluations * static_cast<int>(experiments);
  out.converged = ls.converged;
  out.stop_reason = ls.stop_reason;
  return out;
}

}  // namespace

SegregationFitResult FitSegregation(const SegregationFitSetup& setup,
                                    const std::vector<SegregationExperiment>& experiments) {
  Require(!experiments.empty(), "no experiments to fit");
  Require(!setup.parameters.empty(), "no parameters to fit (allowed: " + AllowedNames() + ")");
  SegregationProblem problem{setup, experiments, {}, {}};
  for (const SegregationExperiment& e : experiments) {
    problem.bin_s.push_back(CheckRuns(e));
    problem.bins.push_back(Bins(e.data));
  }
  const std::vector<double> start = StartValues(setup, experiments.front().trip.material);
  std::vector<double> log_start;
  for (double s : start) log_start.push_back(std::log(s));
  problem.FixBins(log_start);
  const LeastSquaresResult ls = LevenbergMarquardt(
      [&](const std::vector<double>& log_values) { return problem.Residuals(log_values); },
      log_start, setup.solver);
  SegregationFitResult out = Summarise(setup, start, ls, experiments.size());
  problem.Configure(ls.u, out.config, out.options);
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    out.fitted.push_back(problem.Model(out.config, out.options, e));
  }
  return out;
}

}  // namespace sampleline::plant
