#pragma once

// What `sampleline calibrate segregation` shows beside its estimates: the fitted model's
// per-class discharge flow against the runs' (each run, their mean) as SVG panels, and the
// misfit measured against the runs' own seed-to-seed spread (issue 14: "reproduces the
// particle runs' per-class discharge flow within the runs' own seed-to-seed spread").

#include <cstdint>
#include <string>
#include <vector>

#include "plant_models/fits/segregation_fit.h"

namespace sampleline::twin {

/// Misfit of the model to the runs' mean, over every bin and class, beside the runs'
/// spread. sd: the sample sd over runs in a cell (n - 1); the standard error of the mean
/// is sd / sqrt(n).
struct SpreadComparison {
  int runs = 0;
  int cells = 0;                  // bins x classes with mass in the runs' mean or the model
  double rms_misfit_kg = 0.0;     // rms of (mean - model)
  double rms_sd_kg = 0.0;         // rms of the seed-to-seed sd
  double share_within_sd = 0.0;   // cells with |mean - model| <= sd
  double share_within_2se = 0.0;  // cells with |mean - model| <= 2 sd / sqrt(n)
  /// The test of "within the runs' seed-to-seed spread": if the model were the runs' true
  /// mean, the mean of (mean - model)^2 over the cells would be that of sd^2 / n. The ratio
  /// of the two, pooled and per class, and its p-value: the share of `draws` null data sets
  /// (n runs, every cell a Poisson count of whole particles around the model, the least
  /// spread a run of particles can have) whose ratio is as large, (1 + k) / (1 + draws).
  /// The ratio is scale-free, so the null's shape, not its variance, is what matters; it
  /// holds the discreteness of the coarse classes' few grains, which an F distribution does
  /// not (for 23 grains of 10 mm per run an F p-value of 4e-4 is 0.02 under this null).
  /// Overdispersed runs (clustered grains) have heavier-tailed sample variances than
  /// Poisson ones, so the test errs towards "not within".
  double variance_ratio = 0.0;
  double p_value = 0.0;
  std::vector<double> class_variance_ratio;  // NaN for a class with no spread
  std::vector<double> class_p_value;         // NaN likewise, or with fewer than 2 runs
  /// The model lies within the runs' spread: n >= 2, the pooled p >= 0.05 and every class's
  /// p >= 0.01 (0.05 shared over the five classes, Bonferroni: the per-class flows are what
  /// the issue compares).
  bool WithinSpread() const;
};

/// `particle_kg`: one particle's mass per class (the null's counts); `draws` null data sets
/// from `seed` (deterministic).
SpreadComparison CompareWithSpread(const plant::DischargeRuns& data,
                                   const plant::DischargeCurves& model,
                                   const plant::PerClass& particle_kg, int draws = 2000,
                                   std::uint64_t seed = 1);

/// One panel per class: flow (g/s) against time from the first mass at the pulley, each
/// run (grey), the runs' mean (points), the model (red line).
std::string SegregationFitSvg(const plant::SegregationExperiment& experiment,
                              const plant::DischargeCurves& model);

}  // namespace sampleline::twin
