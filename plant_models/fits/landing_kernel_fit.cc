#include "plant_models/fits/landing_kernel_fit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "plant_models/statistics.h"

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("landing kernel fit: " + what);
}

struct Point {
  double x = 0.0, y = 0.0, se = 0.0;
};

// Weighted least squares of y = a + b x (b = 0 with one point), 95 % intervals.
LandingLaw FitLine(const std::vector<Point>& points) {
  LandingLaw law;
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (const Point& p : points) {
    const double w = 1.0 / (p.se * p.se);
    sw += w;
    sx += w * p.x;
    sy += w * p.y;
    sxx += w * p.x * p.x;
    sxy += w * p.x * p.y;
  }
  const double det = sw * sxx - sx * sx;
  law.slope_fitted = points.size() >= 2 && det > 1e-12 * sw * sxx;
  double var_a = 0.0, var_b = 0.0;
  if (law.slope_fitted) {
    law.b = (sw * sxy - sx * sy) / det;
    law.a = (sy - law.b * sx) / sw;
    var_a = sxx / det;
    var_b = sw / det;
  } else {
    law.a = sy / sw;
    var_a = 1.0 / sw;
  }
  for (const Point& p : points) {
    const double r = (p.y - law.a - law.b * p.x) / p.se;
    law.chi2 += r * r;
  }
  law.dof = static_cast<int>(points.size()) - (law.slope_fitted ? 2 : 1);
  const double scale = law.dof > 0 ? std::max(1.0, law.chi2 / law.dof) : 1.0;
  const double t = StudentTQuantile(0.975, std::max(law.dof, 1));
  const double ha = t * std::sqrt(var_a * scale), hb = t * std::sqrt(var_b * scale);
  law.a_lo = law.a - ha;
  law.a_hi = law.a + ha;
  law.b_lo = law.b - hb;
  law.b_hi = law.b + hb;
  return law;
}

using RunSums = std::map<long long, std::pair<int, double>>;  // per run: n, sum

// One class's moments from its displacements `d` (runs: their per-run sums): mean, sd,
// kurtosis and their standard errors (the mean's: the larger of the grains' and the runs'
// cluster error), and its normal log-likelihood added to `normal_log_likelihood`. False
// when the class has no spread (no grains, one, or all in one place).
bool DescribeClass(const std::vector<double>& d, const RunSums& runs_of, LandingClassStats& st,
                   double& normal_log_likelihood) {
  st.grains = static_cast<int>(d.size());
  st.runs = static_cast<int>(runs_of.size());
  if (d.empty()) return false;
  const double n = static_cast<double>(d.size());
  double mean = 0.0;
  for (double v : d) mean += v / n;
  double m2 = 0.0, m4 = 0.0;
  for (double v : d) {
    m2 += (v - mean) * (v - mean) / n;
    m4 += std::pow(v - mean, 4) / n;
  }
  st.mean_m = mean;
  if (d.size() < 2 || m2 <= 0.0) return false;
  st.sd_m = std::sqrt(m2 * n / (n - 1.0));
  st.kurtosis = m4 / (m2 * m2);
  double cluster = 0.0;
  for (const auto& [run, r] : runs_of) {
    const double e = r.second - r.first * mean;  // n_s (mean_s - mean)
    cluster += e * e;
  }
  const double runs = static_cast<double>(st.runs);
  const double cluster_se = st.runs > 1 ? std::sqrt(runs / (runs - 1.0) * cluster) / n : 0.0;
  st.mean_se_m = std::max(st.sd_m / std::sqrt(n), cluster_se);
  st.sd_se_m = st.sd_m * std::sqrt(std::max(st.kurtosis - 1.0, 0.0) / (4.0 * n));
  for (double v : d) {
    const double z = (v - mean) / st.sd_m;
    normal_log_likelihood += -0.5 * z * z - std::log(st.sd_m * std::sqrt(2.0 * std::numbers::pi));
  }
  return true;
}

// The asymmetric Laplace log-likelihood at `asymmetry`, every class at its moments.
double LaplaceLogLikelihood(const std::vector<LandingClassStats>& classes,
                            const std::vector<std::vector<double>>& by_class, double asymmetry) {
  double ll = 0.0;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const LandingClassStats& st = classes[c];
    if (st.sd_m <= 0.0) continue;
    const double bp = st.sd_m / std::sqrt(1.0 + asymmetry * asymmetry);
    const double bm = asymmetry * bp;
    const double mode = st.mean_m - bp + bm;
    for (double v : by_class[c]) {
      const double u = v - mode;
      ll += -std::log(bp + bm) + (u >= 0.0 ? -u / bp : u / bm);
    }
  }
  return ll;
}

// The Laplace likelihood scanned over ln asymmetry: its best, and the interval where the
// log-likelihood is within 1.92 of it (95 %).
void ScanAsymmetry(LandingKernelFit& fit, const std::vector<std::vector<double>>& by_class) {
  fit.symmetric_laplace_log_likelihood = LaplaceLogLikelihood(fit.classes, by_class, 1.0);
  std::vector<double> scan;
  constexpr int kSteps = 1000;  // ln asymmetry from -2.5 to 2.5
  double best = -HUGE_VAL;
  int at = 0;
  for (int i = 0; i <= kSteps; ++i) {
    scan.push_back(LaplaceLogLikelihood(fit.classes, by_class, std::exp(-2.5 + 5.0 * i / kSteps)));
    if (scan.back() > best) {
      best = scan.back();
      at = i;
    }
  }
  auto asymmetry_at = [&](int i) { return std::exp(-2.5 + 5.0 * i / kSteps); };
  fit.kernel.asymmetry = asymmetry_at(at);
  fit.laplace_log_likelihood = best;
  int lo = at, hi = at;
  while (lo > 0 && scan[static_cast<std::size_t>(lo)] > best - 1.92) --lo;
  while (hi < kSteps && scan[static_cast<std::size_t>(hi)] > best - 1.92) ++hi;
  fit.asymmetry_lo = asymmetry_at(lo);
  fit.asymmetry_hi = asymmetry_at(hi);
}

}  // namespace

LandingKernelFit FitLandingKernel(const std::vector<LandingSample>& samples,
                                  const std::vector<double>& diameters_m, double reference_m) {
  Require(reference_m > 0.0, "the reference diameter must be > 0");
  const std::size_t nc = diameters_m.size();
  std::vector<std::vector<double>> by_class(nc);
  std::vector<RunSums> by_run(nc);
  for (const LandingSample& s : samples) {
    Require(s.class_index >= 0 && static_cast<std::size_t>(s.class_index) < nc,
            "class " + std::to_string(s.class_index) + " out of range");
    Require(std::isfinite(s.displacement_m), "a displacement is not finite");
    const auto c = static_cast<std::size_t>(s.class_index);
    by_class[c].push_back(s.displacement_m);
    auto& r = by_run[c][s.run];
    ++r.first;
    r.second += s.displacement_m;
  }
  LandingKernelFit fit;
  fit.classes.resize(nc);
  std::vector<Point> shift, spread;
  for (std::size_t c = 0; c < nc; ++c) {
    LandingClassStats& st = fit.classes[c];
    if (!DescribeClass(by_class[c], by_run[c], st, fit.normal_log_likelihood)) continue;
    const double x = std::log(diameters_m[c] / reference_m);
    shift.push_back({x, st.mean_m, st.mean_se_m});
    if (st.sd_se_m > 0.0) spread.push_back({x, std::log(st.sd_m), st.sd_se_m / st.sd_m});
  }
  Require(!shift.empty() && !spread.empty(), "no class has two grains with distinct places");
  fit.shift = FitLine(shift);
  fit.spread = FitLine(spread);
  ScanAsymmetry(fit, by_class);
  fit.kernel.family = fit.laplace_log_likelihood > fit.normal_log_likelihood
                          ? LandingFamily::kLaplace
                          : LandingFamily::kNormal;
  fit.kernel.shift_m = fit.shift.a;
  fit.kernel.shift_per_ln_d_m = fit.shift.b;
  fit.kernel.spread_m = std::exp(fit.spread.a);
  fit.kernel.spread_exponent = fit.spread.b;
  return fit;
}

}  // namespace sampleline::plant
