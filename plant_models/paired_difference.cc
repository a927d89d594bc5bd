#include "plant_models/paired_difference.h"

#include <algorithm>
#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "plant_models/statistics.h"

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// Two-sided p of the t statistic `t` with `dof` degrees of freedom.
double TwoSidedP(double t, double dof) {
  const boost::math::students_t distribution(dof);
  return 2.0 * boost::math::cdf(boost::math::complement(distribution, std::abs(t)));
}

}  // namespace

std::optional<double> PairedDifference::low() const {
  if (!mean || !half_width) return std::nullopt;
  return *mean - *half_width;
}

std::optional<double> PairedDifference::high() const {
  if (!mean || !half_width) return std::nullopt;
  return *mean + *half_width;
}

std::optional<bool> PairedDifference::significant() const {
  if (!p_value) return std::nullopt;
  return *p_value < 1.0 - confidence;
}

PairedDifference ComparePaired(std::span<const double> base, std::span<const double> whatif,
                               double confidence) {
  Require(base.size() == whatif.size(), "ComparePaired: " + std::to_string(base.size()) +
                                            " baseline values against " +
                                            std::to_string(whatif.size()) + " what-if values");
  Require(confidence > 0.0 && confidence < 1.0, "ComparePaired: confidence must be in (0, 1)");
  PairedDifference d;
  d.confidence = confidence;
  d.n = static_cast<int>(base.size());
  if (d.n == 0) return d;
  std::vector<double> differences;
  for (std::size_t i = 0; i < base.size(); ++i) {
    Require(std::isfinite(base[i]) && std::isfinite(whatif[i]),
            "ComparePaired: a value is not finite (pair " + std::to_string(i + 1) + ")");
    differences.push_back(whatif[i] - base[i]);
  }
  // The one-sample statistics of the differences (statistics.h: mean, s, t half-width).
  const ReplicateStats s = ComputeReplicateStats(differences, confidence);
  d.mean = s.mean;
  if (d.n < 2) return d;
  d.stddev = s.stddev;
  d.half_width = s.half_width;
  if (*s.stddev == 0.0) {
    // Every pair differs by the same amount: exactly no difference, or a certain one.
    d.p_value = s.mean == 0.0 ? 1.0 : 0.0;
    return d;
  }
  d.p_value = TwoSidedP(s.mean / (*s.stddev / std::sqrt(static_cast<double>(d.n))), d.n - 1.0);
  return d;
}

double PairedTestPower(int n, double delta, double sd, double alpha) {
  Require(n >= 2, "PairedTestPower: need n >= 2, got " + std::to_string(n));
  Require(sd > 0.0 && std::isfinite(sd), "PairedTestPower: need sd > 0");
  Require(alpha > 0.0 && alpha < 1.0, "PairedTestPower: alpha must be in (0, 1)");
  const double dof = n - 1.0;
  const double critical = StudentTQuantile(1.0 - alpha / 2.0, dof);
  const double ncp = delta * std::sqrt(static_cast<double>(n)) / sd;
  const boost::math::non_central_t shifted(dof, ncp);
  return boost::math::cdf(boost::math::complement(shifted, critical)) +
         boost::math::cdf(shifted, -critical);
}

std::string ReplicatesNeeded::Text() const {
  switch (kind) {
    case Kind::kNotEstimable:
      return "not estimable";
    case Kind::kAny:
      return "any";
    case Kind::kCount:
      return std::to_string(n);
    case Kind::kMoreThan:
      return "more than " + std::to_string(n);
  }
  return "not estimable";
}

ReplicatesNeeded ReplicatesToResolve(double delta, std::optional<double> sd, double alpha,
                                     double power) {
  Require(delta > 0.0 && std::isfinite(delta), "ReplicatesToResolve: delta must be > 0");
  Require(alpha > 0.0 && alpha < 1.0, "ReplicatesToResolve: alpha must be in (0, 1)");
  Require(power > 0.0 && power < 1.0, "ReplicatesToResolve: power must be in (0, 1)");
  using Kind = ReplicatesNeeded::Kind;
  if (!sd) return {Kind::kNotEstimable, 0};
  Require(*sd >= 0.0 && std::isfinite(*sd), "ReplicatesToResolve: sd must be >= 0");
  if (*sd == 0.0) return {Kind::kAny, 0};
  const auto enough = [&](int n) { return PairedTestPower(n, delta, *sd, alpha) >= power; };
  // The power grows with n: double until it is enough, then bisect (lo fails, hi passes).
  if (enough(2)) return {Kind::kCount, 2};
  int lo = 2;
  int hi = 4;
  while (!enough(hi)) {
    if (hi >= kMaxReplicatesNeeded) return {Kind::kMoreThan, kMaxReplicatesNeeded};
    lo = hi;
    hi = std::min(2 * hi, kMaxReplicatesNeeded);
  }
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    (enough(mid) ? hi : lo) = mid;
  }
  return {Kind::kCount, hi};
}

}  // namespace sampleline::plant
