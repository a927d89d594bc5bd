#pragma once

// The transfer's landing spread (issue 14; docs/segregation.md, "The transfer's landing
// spread"): where the grains of a pile that falls from belt 1's head onto belt 2 come to
// rest, against where a rigid stream would lay them.
//
// The particle runs of the belt transfer (dem/lab/belt_transfer_landing.h) measure, grain by
// grain, the displacement along belt 2 between a grain's resting place and the rigid
// stream's (the pile stretched by v2 / v1): the drop, the bounces on belt 2 and the failure
// of the pile's front at belt 1's head edge. It is a distribution per class, nearly
// independent of where in the pile the grain was (measured correlation with its place on
// belt 1 -0.10, with its height 0.00; original plant, 0.015 of the increment, seed 1). The
// continuum model takes it as a kernel per class, an asymmetric Laplace (two exponential
// tails about a mode) or a normal one, of mean mu_c and sd sigma_c (positive towards belt
// 2's head):
//     mu_c    = shift + shift_per_ln_d * ln(d_c / d_ref)
//     sigma_c = spread * (d_c / d_ref)^spread_exponent
//
// with d_ref the feed's mass-mean diameter. The asymmetric Laplace kernel's tails have the
// scales b+ (towards the head) and b- = asymmetry b+ (towards the tail), so its sd is
// b+ sqrt(1 + asymmetry^2) and its mode lies at mu - b+ + b-. The particle runs' grains are
// peaked with long tails (median absolute deviation 0.44 sd for the fines, kurtosis 4.2-7.3;
// a normal distribution's are 0.67 and 3, a Laplace one's 0.49 and 6) and skewed towards
// the tail (fines: mean -46 mm, median -25 mm), and their log-likelihood is 3112 under
// normal kernels, 3534 under symmetric Laplace ones and 3794 under asymmetric ones at the
// asymmetry 1.34 (0.05 of the increment, seeds 1-3 of both plants, 7929 grains;
// landing_kernel_fit.h measures it), so the kernel is an asymmetric Laplace one.
//
// A column's mass lies uniformly over the column, so the share of source column [a, b]
// that lands in column [lo, hi] (pile coordinate x from the front, a grain at y landing at
// y - displacement) is the box-box-kernel overlap
//
//     share = [H(b - lo) - H(a - lo) - H(b - hi) + H(a - hi)] / (b - a),
//
// H the integral of the displacement's CDF F: H(u) = integral of F up to u. Normal:
// H(u) = v Phi(v / sigma) + sigma phi(v / sigma), v = u - mu. Asymmetric Laplace about its
// mode m, v = u - m: H = b-^2 / (b+ + b-) e^(v / b-) for v < 0, and
// b-^2 / (b+ + b-) + v - b+^2 / (b+ + b-) (1 - e^(-v / b+)) for v >= 0. sigma = 0:
// H(u) = max(u - mu, 0).
//
// The landed pile is longer: it reaches beyond the extreme classes' modes by 4 sigma (normal)
// or 7 tail scales (Laplace) at both ends (one tail's mass beyond, 3e-5 or 4e-4 of a class,
// is folded back in as each source column's shares are normalised over the pile), the
// largest share taking the remainder so that every class's mass is kept to round-off.

#include <vector>

#include "plant_models/config.h"

namespace sampleline::plant {

enum class LandingFamily { kNormal, kLaplace };  // kLaplace: the asymmetric Laplace

struct LandingKernel {
  LandingFamily family = LandingFamily::kLaplace;
  double spread_m = 0.0;          // sigma at d_ref (m, >= 0)
  double spread_exponent = 0.0;   // sigma ~ (d / d_ref)^this
  double shift_m = 0.0;           // mean displacement at d_ref (m; + towards the head)
  double shift_per_ln_d_m = 0.0;  // its change per unit ln(d / d_ref) (m)
  double asymmetry = 1.0;         // Laplace: b- / b+ (1: symmetric)

  /// From a configuration's landing_* fields.
  static LandingKernel FromConfig(const SegregationConfig& config);
  /// Whether the kernel moves anything (a zero kernel is the rigid stream).
  bool Active() const;
  double Spread(double diameter_m, double reference_m) const;
  double Shift(double diameter_m, double reference_m) const;
  /// How far ahead of (towards the head) and behind its mean class c's kernel reaches
  /// (above); sigma the class's sd.
  double ReachAhead(double sigma) const;
  double ReachBehind(double sigma) const;
  /// H(u) above for a class of mean mu and sd sigma.
  double IntegratedCdf(double u, double mu, double sigma) const;
};

struct LandedPile {
  double front_advance_m = 0.0;  // the landed pile's front ahead of the rigid stream's
  double length_m = 0.0;
  std::vector<PerClass> columns;  // as many as given, of length_m / their count, front first
};

/// `config` with the transfer's landing kernel as the particle runs measured it
/// (docs/segregation.md, "The transfer's landing spread": calibrate segregation --landings,
/// both plants pooled). An option, not the default (scenarios/scenario_config.h says why): the
/// scenarios and LineConfig's own defaults are the rigid stream.
LineConfig WithMeasuredLanding(LineConfig config);

/// Lands `columns` (front first, equal columns over `length_m`, already stretched onto
/// belt 2) with `kernel`, class c of diameter diameters_m[c].
/// @throws std::invalid_argument on a bad kernel (negative or non-finite spread, non-finite
/// shift or exponent), no columns, a non-positive length or reference, or a column with
/// another class count.
LandedPile LandColumns(const std::vector<PerClass>& columns, double length_m,
                       const std::vector<double>& diameters_m, double reference_m,
                       const LandingKernel& kernel);

}  // namespace sampleline::plant
