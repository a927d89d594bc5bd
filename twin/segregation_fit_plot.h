#pragma once

// What `sampleline calibrate segregation` shows beside its estimates: the fitted model's
// per-class discharge flow against the runs' (each run, their mean) as SVG panels, and the
// misfit measured against the runs' own seed-to-seed spread (issue 14: "reproduces the
// particle runs' per-class discharge flow within the runs' own seed-to-seed spread").

#include <string>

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
};

SpreadComparison CompareWithSpread(const plant::DischargeRuns& data,
                                   const plant::DischargeCurves& model);

/// One panel per class: flow (g/s) against time from the first mass at the pulley, each
/// run (grey), the runs' mean (points), the model (red line).
std::string SegregationFitSvg(const plant::SegregationExperiment& experiment,
                              const plant::DischargeCurves& model);

}  // namespace sampleline::twin
