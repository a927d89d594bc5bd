#include "plant_models/pile/pile_realisation.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("RealisePile: " + what);
}

/// n ~ Multinomial(count, w / sum w) by conditional binomials, in cell order.
std::vector<std::int64_t> Multinomial(std::int64_t count, const std::vector<double>& w,
                                      kernel::RandomEngine& rng) {
  std::vector<std::int64_t> n(w.size(), 0);
  double left = 0.0;
  for (double x : w) left += x;
  std::size_t last = w.size();
  for (std::size_t c = 0; c < w.size(); ++c) {
    if (w[c] > 0.0) last = c;
  }
  for (std::size_t c = 0; c < w.size() && count > 0 && left > 0.0; ++c) {
    if (w[c] <= 0.0) continue;
    if (c == last) {  // the rest, whatever round-off left in `left`
      n[c] = count;
      break;
    }
    const double p = std::min(1.0, w[c] / left);
    std::binomial_distribution<std::int64_t> binomial(count, p);
    n[c] = binomial(rng);
    count -= n[c];
    left -= w[c];
  }
  return n;
}

/// Whole particles of one class over the cells (flattened): counts with the factor phi.
std::vector<std::int64_t> DrawCounts(std::int64_t particles, const std::vector<double>& p,
                                     double phi, kernel::RandomEngine& rng) {
  if (phi == 1.0 || particles < 2) return Multinomial(particles, p, rng);
  if (phi < 1.0) {
    const auto drawn =
        static_cast<std::int64_t>(std::llround(phi * static_cast<double>(particles)));
    return Multinomial(drawn, p, rng);
  }
  const double n = static_cast<double>(particles);
  if (phi >= n) {  // all in one cell: the Dirichlet's limit alpha -> 0
    std::vector<std::int64_t> counts = Multinomial(1, p, rng);
    for (auto& k : counts) k *= particles;
    return counts;
  }
  const double alpha = (n - phi) / (phi - 1.0);
  std::vector<double> w(p.size(), 0.0);
  double sum = 0.0;
  for (std::size_t c = 0; c < p.size(); ++c) {
    if (p[c] <= 0.0) continue;
    std::gamma_distribution<double> gamma(alpha * p[c], 1.0);
    w[c] = gamma(rng);
    sum += w[c];
  }
  // Shapes far below 1 can all underflow; the Dirichlet's limit is then one cell.
  if (!(sum > 0.0)) return DrawCounts(particles, p, n, rng);
  return Multinomial(particles, w, rng);
}

}  // namespace

PileCells RealisePile(const PileCells& mean, const std::vector<double>& particle_mass_kg,
                      double phi, kernel::RandomEngine& rng) {
  Require(phi >= 0.0 && std::isfinite(phi),
          "overdispersion must be a finite number >= 0, got " + std::to_string(phi));
  const std::size_t classes = particle_mass_kg.size();
  for (double m : particle_mass_kg) Require(m > 0.0, "particle masses must be > 0");
  const std::size_t layers = mean.empty() ? 0 : mean.front().size();
  for (const auto& column : mean) {
    Require(column.size() == layers, "every column needs the same number of layers");
    for (const PerClass& cell : column) {
      Require(cell.size() == classes, "every cell needs one mass per class");
      for (double m : cell) Require(m >= 0.0 && std::isfinite(m), "cell masses must be >= 0");
    }
  }
  if (phi == 0.0) return mean;
  PileCells out = mean;
  const std::size_t cells = mean.size() * layers;
  auto cell = [&](PileCells& f, std::size_t c) -> PerClass& { return f[c / layers][c % layers]; };
  auto mean_cell = [&](std::size_t c) -> const PerClass& { return mean[c / layers][c % layers]; };
  for (std::size_t j = 0; j < classes; ++j) {
    double total = 0.0;
    for (std::size_t c = 0; c < cells; ++c) total += mean_cell(c)[j];
    if (!(total > 0.0)) continue;
    const double m = particle_mass_kg[j];
    auto particles = static_cast<std::int64_t>(std::floor(total / m));
    while (particles > 0 && total - static_cast<double>(particles) * m < 0.0) --particles;
    std::vector<double> p(cells);
    for (std::size_t c = 0; c < cells; ++c) p[c] = mean_cell(c)[j] / total;
    const std::vector<std::int64_t> n = DrawCounts(particles, p, phi, rng);
    std::int64_t drawn = 0;
    for (std::int64_t k : n) drawn += k;
    // What is not drawn (the sub-particle remainder, and below phi = 1 the even share) is
    // laid as the mean field.
    const double laid = total - static_cast<double>(drawn) * m;
    double sum = 0.0;
    std::size_t largest = 0;
    for (std::size_t c = 0; c < cells; ++c) {
      double& x = cell(out, c)[j];
      x = static_cast<double>(n[c]) * m + p[c] * laid;
      sum += x;
      if (x > cell(out, largest)[j]) largest = c;
    }
    // The class's total exactly as the model's (to the last rounding of this sum), in its
    // fullest cell, which a round-off correction cannot empty.
    cell(out, largest)[j] += total - sum;
  }
  return out;
}

}  // namespace sampleline::plant
