// The segregation field's parameters: the documented defaults and what a configuration
// resolves them to (segregation.h, PileSegregation::ResolveParameters).

#include <cmath>
#include <stdexcept>
#include <string>

#include "plant_models/pile/segregation.h"

namespace sampleline::plant {
namespace {

// Documented defaults (docs/segregation.md, "Parameters").
// Schlick et al. (2015) fit of the bidisperse percolation velocity: S = C * d_s * ln(R).
constexpr double kPercolationCoefficient = 0.26;
// Fan et al. (2014): D = 0.042 * shear_rate * d_mean^2 in dense heap flow.
constexpr double kDiffusionScale = 0.042;
// Vibration of a troughless sample belt over its idlers (calibrated so that the pile
// segregates through its depth over about its two-minute ride, see docs).
constexpr double kBeltShearRate = 0.05;
// Transfer: a dense surface flow at inertial number I ~ 0.3, shear = I * sqrt(g / d).
constexpr double kTransferInertialNumber = 0.3;

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("PileSegregation: " + what);
}

}  // namespace

SegregationParameters PileSegregation::ResolveParameters(const SegregationConfig& config,
                                                         const MaterialConfig& material) {
  Require(!material.classes.empty(), "material.classes is empty");
  double mean_d = 0.0;
  double fraction_sum = 0.0;
  for (std::size_t c = 0; c < material.classes.size(); ++c) {
    const SizeClass& k = material.classes[c];
    Require(std::isfinite(k.diameter_m) && k.diameter_m > 0.0,
            "material.classes[" + std::to_string(c) + "].diameter_m must be > 0, got " +
                std::to_string(k.diameter_m));
    Require(std::isfinite(k.mass_fraction) && k.mass_fraction >= 0.0,
            "material.classes[" + std::to_string(c) + "].mass_fraction must be >= 0");
    mean_d += k.mass_fraction * k.diameter_m;
    fraction_sum += k.mass_fraction;
  }
  // Without feed fractions the defaults fall back to the plain mean of the class sizes.
  if (fraction_sum > 0.0) {
    mean_d /= fraction_sum;
  } else {
    mean_d = 0.0;
    for (const SizeClass& k : material.classes) mean_d += k.diameter_m;
    mean_d /= static_cast<double>(material.classes.size());
  }
  auto non_negative = [](double v, const char* name) {
    Require(std::isfinite(v) && v >= 0.0, std::string("segregation.") + name +
                                              " must be >= 0 (0: default), got " +
                                              std::to_string(v));
  };
  non_negative(config.percolation_scale_m, "percolation_scale_m");
  non_negative(config.belt_shear_rate_1_per_s, "belt_shear_rate_1_per_s");
  non_negative(config.transfer_shear_rate_1_per_s, "transfer_shear_rate_1_per_s");
  non_negative(config.diffusion_scale, "diffusion_scale");
  SegregationParameters p;
  p.mean_diameter_m = mean_d;
  p.percolation_scale_m = config.percolation_scale_m > 0.0 ? config.percolation_scale_m
                                                           : kPercolationCoefficient * mean_d;
  p.diffusion_scale = config.diffusion_scale > 0.0 ? config.diffusion_scale : kDiffusionScale;
  p.belt_shear_rate_1_per_s =
      config.belt_shear_rate_1_per_s > 0.0 ? config.belt_shear_rate_1_per_s : kBeltShearRate;
  p.transfer_shear_rate_1_per_s =
      config.transfer_shear_rate_1_per_s > 0.0
          ? config.transfer_shear_rate_1_per_s
          : kTransferInertialNumber * std::sqrt(kGravityMPerS2 / mean_d);
  return p;
}

}  // namespace sampleline::plant
