#pragma once

// What `sampleline calibrate segregation` shows beside its estimates: the fitted model's
// per-class discharge flow against the runs' (each run, their mean) as SVG panels, and the
// misfit measured against the runs' own seed-to-seed spread (issue 14: "reproduces the
// particle runs' per-class discharge flow within the runs' own seed-to-seed spread").

#include <string>
#include <vector>

#include "plant_models/segregation_fit.h"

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
  /// mean, the mean of (mean - model)^2 over the cells would be that of sd^2 / n. The
  /// ratio of the two, and its upper-tail p-value from F(cells, cells (n - 1)) (cells
  /// treated as independent; a bin's neighbours are correlated through the pile, so the
  /// p-value is approximate). Per class too (the coarse classes are a few grains).
  double variance_ratio = 0.0;
  double p_value = 0.0;
  std::vector<double> class_variance_ratio;  // NaN for a class with no spread
  std::vector<double> class_p_value;         // F(cells_c, cells_c (n - 1)); NaN likewise
  /// The model lies within the runs' spread: n >= 2, the pooled p >= 0.05 and every class's
  /// p >= 0.01 (0.05 shared over the five classes, Bonferroni: the per-class flows are what
  /// the issue compares).
  bool WithinSpread() const;
};

SpreadComparison CompareWithSpread(const plant::DischargeRuns& data,
                                   const plant::DischargeCurves& model);

/// One panel per class: flow (g/s) against time from the first mass at the pulley, each
/// run (grey), the runs' mean (points), the model (red line).
std::string SegregationFitSvg(const plant::SegregationExperiment& experiment,
                              const plant::DischargeCurves& model);

}  // namespace sampleline::twin
