#include "plant_models/statistics.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sampleline::plant {

std::optional<double> ReplicateStats::low() const {
  if (!half_width) return std::nullopt;
  return std::max(floor, mean - *half_width);
}

bool ReplicateStats::low_truncated() const { return half_width && mean - *half_width < floor; }

std::optional<double> ReplicateStats::high() const {
  if (!half_width) return std::nullopt;
  return mean + *half_width;
}

double StudentTQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) {
    throw std::invalid_argument("StudentTQuantile: need 0 < p < 1 and dof > 0, got p = " +
                                std::to_string(p) + ", dof = " + std::to_string(dof));
  }
  const boost::math::students_t distribution(dof);
  return boost::math::quantile(distribution, p);
}

ReplicateStats ComputeReplicateStats(std::span<const double> values, double confidence,
                                     double floor) {
  if (values.empty()) throw std::invalid_argument("ComputeReplicateStats: no values");
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("ComputeReplicateStats: confidence must be in (0, 1), got " +
                                std::to_string(confidence));
  }
  ReplicateStats s;
  s.n = static_cast<int>(values.size());
  s.confidence = confidence;
  s.floor = floor;
  double sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("ComputeReplicateStats: non-finite value");
    if (v < floor) {
      throw std::invalid_argument("ComputeReplicateStats: value " + std::to_string(v) +
                                  " below the floor " + std::to_string(floor));
    }
    sum += v;
  }
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  // Two-pass variance: exact enough for percentages near 100 (no cancellation).
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.variance = squares / (s.n - 1);
  s.stddev = std::sqrt(*s.variance);
  const double t = StudentTQuantile(0.5 + confidence / 2.0, s.n - 1.0);
  s.half_width = t * *s.stddev / std::sqrt(static_cast<double>(s.n));
  return s;
}

std::vector<std::optional<ReplicateStats>> ExtractionStats(
    const std::vector<Extraction>& replicates, double confidence) {
  if (replicates.empty()) return {};
  const std::size_t classes = replicates.front().size();
  for (const auto& r : replicates) {
    if (r.size() != classes) {
      throw std::invalid_argument("ExtractionStats: replicates differ in class count");
    }
  }
  std::vector<std::optional<ReplicateStats>> out(classes);
  for (std::size_t j = 0; j < classes; ++j) {
    std::vector<double> values;
    for (const auto& r : replicates) {
      if (r[j]) values.push_back(*r[j]);
    }
    if (!values.empty()) out[j] = ComputeReplicateStats(values, confidence, /*floor=*/0.0);
  }
  return out;
}

}  // namespace sampleline::plant
