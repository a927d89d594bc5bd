#include "plant_models/fits/edge_rebound_fit.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "plant_models/extraction.h"

namespace sampleline::plant {
namespace {

// chi2 <= min + 3.84: the 95 % quantile of chi-square with one degree of freedom.
constexpr double kDeltaChi2For95Pct = 3.841458820694124;

PerClass SumDraws(const std::vector<PerClass>& draws, std::size_t classes, std::size_t skip) {
  PerClass sum(classes, 0.0);
  for (std::size_t i = 0; i < draws.size(); ++i) {
    if (i == skip) continue;
    for (std::size_t c = 0; c < classes; ++c) sum[c] += draws[i][c];
  }
  return sum;
}

// chi2 at f over the used cells; `at_fit` (may be null) gets the model's value of every cell.
double ChiSquare(const std::vector<EdgeReboundCell>& cells, const GeometricExtraction& geometric,
                 std::size_t apertures, double f, std::vector<double>* at_fit) {
  double chi2 = 0.0;
  std::vector<std::vector<std::optional<double>>> model(apertures);
  for (std::size_t a = 0; a < apertures; ++a) model[a] = geometric(a, f);
  // The cells are laid aperture by aperture, class by class (FitEdgeRebound).
  std::size_t k = 0;
  for (std::size_t a = 0; a < apertures; ++a) {
    for (std::size_t c = 0; c < model[a].size(); ++c, ++k) {
      const EdgeReboundCell& cell = cells[k];
      const double m = model[a][c].value_or(0.0);
      if (at_fit) (*at_fit)[k] = m;
      if (!cell.used) continue;
      const double r = (cell.particles_pct - m) / cell.se_pct;
      chi2 += r * r;
    }
  }
  return chi2;
}

}  // namespace

std::vector<std::optional<PooledEstimate>> PooledExtraction(
    const std::vector<PerClass>& fed_kg, const std::vector<PerClass>& sample_kg) {
  if (fed_kg.size() != sample_kg.size()) {
    throw std::invalid_argument("PooledExtraction: " + std::to_string(fed_kg.size()) +
                                " fed draws against " + std::to_string(sample_kg.size()) +
                                " sample draws");
  }
  const std::size_t n = fed_kg.size();
  const std::size_t classes = n == 0 ? 0 : fed_kg.front().size();
  for (std::size_t i = 0; i < n; ++i) {
    if (fed_kg[i].size() != classes || sample_kg[i].size() != classes) {
      throw std::invalid_argument("PooledExtraction: draw " + std::to_string(i) +
                                  " has another number of classes");
    }
  }
  std::vector<std::optional<PooledEstimate>> out(classes);
  if (n < 2) return out;
  const Extraction all =
      ComputeExtraction(SumDraws(sample_kg, classes, n), SumDraws(fed_kg, classes, n));
  // Leave-one-out extractions; the jackknife variance (n - 1) / n sum (theta_i - mean)^2.
  std::vector<Extraction> left_out(n);
  for (std::size_t i = 0; i < n; ++i) {
    left_out[i] = ComputeExtraction(SumDraws(sample_kg, classes, i), SumDraws(fed_kg, classes, i));
  }
  for (std::size_t c = 0; c < classes; ++c) {
    if (!all[c]) continue;
    int fed_draws = 0;
    for (std::size_t i = 0; i < n; ++i) fed_draws += fed_kg[i][c] > 0.0 ? 1 : 0;
    double mean = 0.0;
    bool defined = true;
    for (std::size_t i = 0; i < n; ++i) {
      if (!left_out[i][c]) defined = false;
      mean += left_out[i][c].value_or(0.0);
    }
    if (!defined) continue;  // a draw carried the class alone: no delete-one estimate
    mean /= static_cast<double>(n);
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) ss += std::pow(*left_out[i][c] - mean, 2);
    const double var = static_cast<double>(n - 1) / static_cast<double>(n) * ss;
    out[c] = PooledEstimate{*all[c], std::sqrt(var), fed_draws};
  }
  return out;
}

namespace {

// One cell per aperture and class: the particle runs' pooled extraction against the
// geometric model's; a cell is used when both exist and the runs' standard error is > 0.
// Returns the used cells.
int BuildCells(const std::vector<ApertureRuns>& runs, const GeometricExtraction& geometric,
               std::vector<EdgeReboundCell>& cells) {
  int used = 0;
  for (std::size_t a = 0; a < runs.size(); ++a) {
    const auto pooled = PooledExtraction(runs[a].fed_kg, runs[a].sample_kg);
    const auto at_zero = geometric(a, 0.0);
    if (at_zero.size() != pooled.size()) {
      throw std::invalid_argument("FitEdgeRebound: the geometric model gives " +
                                  std::to_string(at_zero.size()) + " classes, the runs " +
                                  std::to_string(pooled.size()));
    }
    for (std::size_t c = 0; c < pooled.size(); ++c) {
      EdgeReboundCell cell;
      cell.aperture_m = runs[a].aperture_m;
      cell.cls = c;
      cell.geometric_at_zero_pct = at_zero[c].value_or(0.0);
      if (!pooled[c]) {
        cell.excluded = "no extraction in the particle runs";
      } else {
        cell.measured = true;
        cell.particles_pct = pooled[c]->value_pct;
        cell.se_pct = pooled[c]->se_pct;
        if (cell.se_pct <= 0.0) {
          cell.excluded = "no spread between draws (a standard error of 0)";
        } else if (!at_zero[c]) {
          cell.excluded = "no extraction in the geometric model";
        } else {
          cell.used = true;
          ++used;
        }
      }
      cells.push_back(cell);
    }
  }
  return used;
}

using Chi2At = std::function<double(double)>;

// The profile on the grid, then golden section in the best point's neighbourhood: fit.f
// and fit.chi2 at the minimum.
void Minimise(EdgeReboundFit& fit, const Chi2At& chi2_at, int grid) {
  std::size_t best = 0;
  for (int i = 0; i <= grid; ++i) {
    const double f = static_cast<double>(i) / grid;
    fit.profile_f.push_back(f);
    fit.profile_chi2.push_back(chi2_at(f));
    if (fit.profile_chi2.back() < fit.profile_chi2[best]) best = fit.profile_f.size() - 1;
  }
  double lo = fit.profile_f[best == 0 ? 0 : best - 1];
  double hi = fit.profile_f[std::min<std::size_t>(best + 1, fit.profile_f.size() - 1)];
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 60 && hi - lo > 1e-9; ++it) {
    const double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    if (chi2_at(x1) <= chi2_at(x2)) {
      hi = x2;
    } else {
      lo = x1;
    }
  }
  fit.f = 0.5 * (lo + hi);
  fit.chi2 = chi2_at(fit.f);
  if (fit.profile_chi2[best] < fit.chi2) {  // a bound's grid point can beat the refinement
    fit.f = fit.profile_f[best];
    fit.chi2 = fit.profile_chi2[best];
  }
}

// The interval's ends: where the profile crosses min + 3.84 (bisection from the minimum).
void Interval(EdgeReboundFit& fit, const Chi2At& chi2_at) {
  const double level = fit.chi2 + kDeltaChi2For95Pct;
  const auto crossing = [&](double inside, double outside) {
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (inside + outside);
      (chi2_at(mid) <= level ? inside : outside) = mid;
    }
    return 0.5 * (inside + outside);
  };
  fit.low_at_bound = chi2_at(0.0) <= level;
  fit.high_at_bound = chi2_at(1.0) <= level;
  fit.low = fit.low_at_bound ? 0.0 : crossing(fit.f, 0.0);
  fit.high = fit.high_at_bound ? 1.0 : crossing(fit.f, 1.0);
}

}  // namespace

EdgeReboundFit FitEdgeRebound(const std::vector<ApertureRuns>& runs,
                              const GeometricExtraction& geometric, int grid) {
  if (grid < 10) throw std::invalid_argument("FitEdgeRebound: grid must be at least 10 steps");
  EdgeReboundFit fit;
  const int used = BuildCells(runs, geometric, fit.cells);
  if (used < 2) {
    throw std::invalid_argument("FitEdgeRebound: " + std::to_string(used) +
                                " usable cells (aperture x class); at least 2 are needed");
  }
  const Chi2At chi2_at = [&](double f) {
    return ChiSquare(fit.cells, geometric, runs.size(), f, nullptr);
  };
  Minimise(fit, chi2_at, grid);
  Interval(fit, chi2_at);
  fit.dof = used - 1;
  fit.p_value =
      fit.dof > 0
          ? boost::math::cdf(boost::math::complement(boost::math::chi_squared(fit.dof), fit.chi2))
          : 1.0;
  std::vector<double> at_fit(fit.cells.size(), 0.0);
  ChiSquare(fit.cells, geometric, runs.size(), fit.f, &at_fit);
  for (std::size_t k = 0; k < fit.cells.size(); ++k) fit.cells[k].geometric_at_fit_pct = at_fit[k];
  return fit;
}

EdgeReboundBlocks FitEdgeReboundBlocks(const std::vector<ApertureRuns>& runs,
                                       const GeometricExtraction& geometric, int blocks) {
  const std::size_t draws = runs.empty() ? 0 : runs.front().fed_kg.size();
  if (blocks < 2 || draws < 2 * static_cast<std::size_t>(blocks)) {
    throw std::invalid_argument("FitEdgeReboundBlocks: " + std::to_string(blocks) + " blocks of " +
                                std::to_string(draws) +
                                " draws (at least 2 blocks of at least 2 draws each)");
  }
  EdgeReboundBlocks out;
  const auto b_count = static_cast<std::size_t>(blocks);
  for (std::size_t b = 0; b < b_count; ++b) {
    const std::size_t from = b * draws / b_count, to = (b + 1) * draws / b_count;
    const auto slice = [&](const std::vector<PerClass>& v) {
      return std::vector<PerClass>(v.begin() + static_cast<std::ptrdiff_t>(from),
                                   v.begin() + static_cast<std::ptrdiff_t>(to));
    };
    std::vector<ApertureRuns> block;
    for (const ApertureRuns& a : runs) {
      block.push_back({a.aperture_m, slice(a.fed_kg), slice(a.sample_kg)});
    }
    out.f.push_back(FitEdgeRebound(block, geometric).f);
    out.mean += out.f.back() / static_cast<double>(b_count);
  }
  double ss = 0.0;
  for (double f : out.f) ss += (f - out.mean) * (f - out.mean);
  out.se = std::sqrt(ss / static_cast<double>(b_count - 1) / static_cast<double>(b_count));
  const double t =
      boost::math::quantile(boost::math::students_t(static_cast<double>(b_count - 1)), 0.975);
  out.low = std::max(0.0, out.mean - t * out.se);
  out.high = std::min(1.0, out.mean + t * out.se);
  return out;
}

}  // namespace sampleline::plant
