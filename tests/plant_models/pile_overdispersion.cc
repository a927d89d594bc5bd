#include "tests/plant_models/pile_overdispersion.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("EstimateOverdispersion: " + what);
}

}  // namespace

OverdispersionEstimate EstimateOverdispersion(const std::vector<std::vector<PerClass>>& mass_kg,
                                              const std::vector<double>& particle_mass_kg,
                                              double confidence) {
  Require(confidence > 0.0 && confidence < 1.0,
          "confidence must be in (0, 1), got " + std::to_string(confidence));
  const std::size_t seeds = mass_kg.size();
  Require(seeds >= 2, "needs at least 2 seeds, got " + std::to_string(seeds));
  const std::size_t bins = mass_kg.front().size();
  const std::size_t classes = particle_mass_kg.size();
  for (double m : particle_mass_kg) Require(m > 0.0, "particle masses must be > 0");
  for (std::size_t s = 0; s < seeds; ++s) {
    Require(mass_kg[s].size() == bins, "seed " + std::to_string(s) + " has " +
                                           std::to_string(mass_kg[s].size()) + " bins, seed 0 " +
                                           std::to_string(bins));
    for (const PerClass& bin : mass_kg[s]) {
      Require(bin.size() == classes, "seed " + std::to_string(s) + ": a bin has " +
                                         std::to_string(bin.size()) + " classes, expected " +
                                         std::to_string(classes));
      for (double m : bin) Require(m >= 0.0 && std::isfinite(m), "masses must be >= 0");
    }
  }
  OverdispersionEstimate e;
  e.confidence = confidence;
  e.seeds = static_cast<int>(seeds);
  e.bins = static_cast<int>(bins);
  for (std::size_t j = 0; j < classes; ++j) {
    const double m = particle_mass_kg[j];
    std::vector<double> seed_total(seeds, 0.0);
    std::vector<double> bin_total(bins, 0.0);
    double all = 0.0;
    for (std::size_t s = 0; s < seeds; ++s) {
      for (std::size_t b = 0; b < bins; ++b) {
        const double n = mass_kg[s][b][j] / m;
        seed_total[s] += n;
        bin_total[b] += n;
        all += n;
      }
    }
    long occupied = 0;
    for (double t : bin_total) occupied += t > 0.0 ? 1 : 0;
    if (occupied < 2) continue;
    double x2 = 0.0;
    for (std::size_t s = 0; s < seeds; ++s) {
      for (std::size_t b = 0; b < bins; ++b) {
        if (bin_total[b] <= 0.0) continue;
        const double expected = seed_total[s] * bin_total[b] / all;
        if (expected < 5.0) ++e.sparse_cells;
        if (expected <= 0.0) continue;
        const double d = mass_kg[s][b][j] / m - expected;
        x2 += d * d / expected;
      }
    }
    e.chi_square += x2;
    e.degrees_of_freedom += static_cast<long>(seeds - 1) * (occupied - 1);
    ++e.classes_used;
  }
  Require(e.classes_used > 0, "no class has particles in two bins");
  const auto df = static_cast<double>(e.degrees_of_freedom);
  e.factor = e.chi_square / df;
  const boost::math::chi_squared chi2(df);
  const double tail = 0.5 * (1.0 - confidence);
  e.lower = e.chi_square / boost::math::quantile(chi2, 1.0 - tail);
  e.upper = e.chi_square / boost::math::quantile(chi2, tail);
  return e;
}

}  // namespace sampleline::plant
