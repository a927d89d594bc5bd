#include "plant_models/pile/segregation_landing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("landing spread: " + what);
}

}  // namespace

LandingKernel LandingKernel::FromConfig(const SegregationConfig& config) {
  return {config.landing_laplace ? LandingFamily::kLaplace : LandingFamily::kNormal,
          config.landing_spread_m,
          config.landing_spread_exponent,
          config.landing_shift_m,
          config.landing_shift_per_ln_d_m,
          config.landing_asymmetry};
}

bool LandingKernel::Active() const {
  return spread_m > 0.0 || shift_m != 0.0 || shift_per_ln_d_m != 0.0;
}

double LandingKernel::Spread(double diameter_m, double reference_m) const {
  return spread_m * std::pow(diameter_m / reference_m, spread_exponent);
}

double LandingKernel::Shift(double diameter_m, double reference_m) const {
  return shift_m + shift_per_ln_d_m * std::log(diameter_m / reference_m);
}

namespace {

// The asymmetric Laplace kernel's tail scales for an sd sigma.
double HeadScale(double sigma, double asymmetry) {
  return sigma / std::sqrt(1.0 + asymmetry * asymmetry);
}

}  // namespace

double LandingKernel::ReachAhead(double sigma) const {
  if (family == LandingFamily::kNormal) return 4.0 * sigma;
  const double bp = HeadScale(sigma, asymmetry);
  return -bp + asymmetry * bp + 7.0 * bp;  // from the mean: mode offset plus 7 b+
}

double LandingKernel::ReachBehind(double sigma) const {
  if (family == LandingFamily::kNormal) return 4.0 * sigma;
  const double bp = HeadScale(sigma, asymmetry);
  return bp - asymmetry * bp + 7.0 * asymmetry * bp;
}

double LandingKernel::IntegratedCdf(double u, double mu, double sigma) const {
  if (sigma <= 0.0) return std::max(u - mu, 0.0);
  if (family == LandingFamily::kNormal) {
    const double v = u - mu;
    const double z = v / sigma;
    const double cdf = 0.5 * std::erfc(-z / std::numbers::sqrt2);
    const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    return v * cdf + sigma * pdf;
  }
  const double bp = HeadScale(sigma, asymmetry);
  const double bm = asymmetry * bp;
  const double v = u - (mu - bp + bm);  // from the mode
  const double sum = bp + bm;
  if (v < 0.0) return bm * bm / sum * std::exp(v / bm);
  return bm * bm / sum + v - bp * bp / sum * (1.0 - std::exp(-v / bp));
}

LineConfig WithMeasuredLanding(LineConfig config) {
  SegregationConfig& s = config.belts.segregation;
  // 0.05 of the increment, seeds 1-3 of the original and the improved plant, 7929 grains.
  s.landing_laplace = true;
  s.landing_asymmetry = 1.34;
  s.landing_spread_m = 0.1252;
  s.landing_spread_exponent = -0.248;
  s.landing_shift_m = -0.0394;
  s.landing_shift_per_ln_d_m = 0.00536;
  return config;
}

LandedPile LandColumns(const std::vector<PerClass>& columns, double length_m,
                       const std::vector<double>& diameters_m, double reference_m,
                       const LandingKernel& kernel) {
  Require(std::isfinite(kernel.spread_m) && kernel.spread_m >= 0.0,
          "spread must be >= 0, got " + std::to_string(kernel.spread_m));
  Require(std::isfinite(kernel.spread_exponent) && std::isfinite(kernel.shift_m) &&
              std::isfinite(kernel.shift_per_ln_d_m),
          "the shift and the spread's exponent must be finite");
  Require(std::isfinite(kernel.asymmetry) && kernel.asymmetry > 0.0,
          "the asymmetry must be > 0, got " + std::to_string(kernel.asymmetry));
  Require(!columns.empty(), "no columns");
  Require(std::isfinite(length_m) && length_m > 0.0, "the pile's length must be > 0");
  Require(reference_m > 0.0, "the reference diameter must be > 0");
  const std::size_t nc = diameters_m.size();
  const std::size_t n = columns.size();
  for (const PerClass& c : columns) Require(c.size() == nc, "a column has another class count");
  std::vector<double> mu(nc), sigma(nc);
  double ahead = 0.0, behind = 0.0;  // reach beyond the front and the back (m)
  for (std::size_t c = 0; c < nc; ++c) {
    Require(diameters_m[c] > 0.0, "class diameters must be > 0");
    mu[c] = kernel.Shift(diameters_m[c], reference_m);
    sigma[c] = kernel.Spread(diameters_m[c], reference_m);
    ahead = std::max(ahead, mu[c] + kernel.ReachAhead(sigma[c]));
    behind = std::max(behind, -mu[c] + kernel.ReachBehind(sigma[c]));
  }
  LandedPile out;
  out.front_advance_m = ahead;
  out.length_m = length_m + ahead + behind;
  out.columns.assign(n, PerClass(nc, 0.0));
  const double dx = length_m / static_cast<double>(n);
  const double dx_new = out.length_m / static_cast<double>(n);
  std::vector<double> share(n);
  for (std::size_t c = 0; c < nc; ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      const double m = columns[i][c];
      if (m == 0.0) continue;
      // The source column in the landed pile's coordinate (its front at -ahead).
      const double a = ahead + dx * static_cast<double>(i);
      const double b = a + dx;
      double sum = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        const double lo = dx_new * static_cast<double>(j);
        const double hi = lo + dx_new;
        auto h = [&](double u) { return kernel.IntegratedCdf(u, mu[c], sigma[c]); };
        const double s = (h(b - lo) - h(a - lo) - h(b - hi) + h(a - hi)) / dx;
        share[j] = std::max(s, 0.0);
      }
      // Shares below 1e-12 of the largest are dropped (their mass folded into the rest):
      // specks of 1e-12 of a column's mass in far cells are round-off of the overlaps, and
      // they would only make the pile's later evolution stiff.
      const double top = *std::max_element(share.begin(), share.end());
      for (double& x : share) {
        if (x < 1e-12 * top) x = 0.0;
        sum += x;
      }
      Require(sum > 0.0, "a column's mass lands nowhere");
      // The largest share takes the remainder: the mass is kept to round-off and the
      // remainder stays positive.
      const std::size_t largest =
          static_cast<std::size_t>(std::max_element(share.begin(), share.end()) - share.begin());
      double given = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == largest || share[j] == 0.0) continue;
        const double put = m * share[j] / sum;
        out.columns[j][c] += put;
        given += put;
      }
      out.columns[largest][c] += m - given;
    }
  }
  return out;
}

}  // namespace sampleline::plant
