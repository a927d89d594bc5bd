#pragma once

// Measures the transfer's landing kernel (segregation_landing.h) from the particle runs'
// landings (dem/lab/belt_transfer_landing.h: every grain's displacement along belt 2 from the
// rigid stream's place; docs/segregation.md, "The transfer's landing spread").
//
// Per class: the mean and the sd of the displacement over every grain of every run that
// stayed in the pile (the splash is outside the data the model is compared with). The
// mean's standard error is the larger of the independent grains' (sd / sqrt(n)) and the
// runs' (cluster-robust: sqrt(S / (S - 1) sum_s n_s^2 (mean_s - mean)^2) / n over the S runs
// that hold the class), since the grains of one pile are not independent; the sd's is
// sd sqrt((kurtosis - 1) / (4 n)) (the large-sample variance of a sample variance, whatever
// the distribution). Then the kernel's laws by weighted least squares over the classes with
// at least two grains, x = ln(d_c / d_ref):
//
//     mean_c  = shift + shift_per_ln_d x        (weights 1 / se^2)
//     ln sd_c = ln spread + spread_exponent x    (weights (sd / se(sd))^2)
//
// Each law's 95 % intervals are the weighted fit's, t(0.975, dof) with the covariance scaled
// by chi^2 / dof when that exceeds 1 (the classes scatter more than their errors); with a
// single class the slope is 0 and not fitted.
// The family: the log-likelihood of the grains under each class's normal and asymmetric
// Laplace distribution of that class's mean and sd, the asymmetry (one for all classes) at
// its maximum-likelihood value (a scan of ln asymmetry over -2.5 .. 2.5 in steps of 0.005),
// with its profile 95 % interval (where the log-likelihood is 1.92 below the maximum;
// grains treated as independent, so it is too narrow by the runs' correlation); the kernel
// takes the family of the larger log-likelihood.

#include <vector>

#include "plant_models/pile/segregation_landing.h"

namespace sampleline::plant {

struct LandingSample {
  long long run = 0;  // seed (runs of several files: any key unique per run)
  int class_index = 0;
  double displacement_m = 0.0;
};

struct LandingClassStats {
  int grains = 0;
  int runs = 0;  // runs holding the class
  double mean_m = 0.0, mean_se_m = 0.0;
  double sd_m = 0.0, sd_se_m = 0.0;
  double kurtosis = 0.0;  // m4 / m2^2 (3 for a normal distribution)
};

/// A fitted straight line y = a + b x with its 95 % intervals.
struct LandingLaw {
  double a = 0.0, b = 0.0;
  double a_lo = 0.0, a_hi = 0.0, b_lo = 0.0, b_hi = 0.0;
  double chi2 = 0.0;
  int dof = 0;
  bool slope_fitted = false;
};

struct LandingKernelFit {
  std::vector<LandingClassStats> classes;
  LandingLaw shift;   // mean displacement (m) against ln(d / d_ref)
  LandingLaw spread;  // ln sd against ln(d / d_ref)
  double normal_log_likelihood = 0.0;
  double symmetric_laplace_log_likelihood = 0.0;  // asymmetry 1
  double laplace_log_likelihood = 0.0;            // at the estimated asymmetry
  double asymmetry_lo = 0.0, asymmetry_hi = 0.0;  // its 95 % profile interval
  LandingKernel kernel;
};

/// @throws std::invalid_argument when no class has two grains, or a sample's class is out
/// of range or its displacement not finite.
LandingKernelFit FitLandingKernel(const std::vector<LandingSample>& samples,
                                  const std::vector<double>& diameters_m, double reference_m);

}  // namespace sampleline::plant
