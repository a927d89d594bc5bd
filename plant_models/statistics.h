#pragma once

// Statistics over replicates (the study): mean, standard deviation with n - 1, variance,
// and the 95 % confidence half-width t(0.975, n - 1) * s / sqrt(n) with the Student t
// quantile from Boost.Math (not a hand-typed table).
//
// Bounded intervals. An extraction is a mass ratio and cannot be negative, but the
// symmetric t-interval mean -+ t s / sqrt(n) can reach below 0 when the spread is large
// against the mean and n is small (n = 2: t = 12.71, so any s > mean / 9 does). Such a
// limit is impossible, not merely unlikely, so the interval is truncated at the
// quantity's floor: low = max(floor, mean - half width), and `low_truncated()` says it
// was. Truncation keeps the interval's coverage (the true value is never below the
// floor, so cutting there drops no probability of covering it) and leaves the upper
// limit, the half-width and the standard deviation as computed; a log-scale interval
// would change the upper limit too and is undefined when a replicate extracts 0 %.

#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "plant_models/extraction.h"

namespace sampleline::plant {

struct ReplicateStats {
  int n = 0;
  double mean = 0.0;
  /// Defined for n >= 2 only.
  std::optional<double> stddev;
  std::optional<double> variance;
  std::optional<double> half_width;  // of the two-sided interval at `confidence`
  double confidence = 0.95;
  /// The quantity's lower bound (0 for an extraction); -infinity: unbounded.
  double floor = -std::numeric_limits<double>::infinity();
  /// max(floor, mean - half width).
  std::optional<double> low() const;
  std::optional<double> high() const;
  /// The symmetric lower limit fell below `floor` and was cut there.
  bool low_truncated() const;
};

/// The two-sided Student t quantile t(p, dof), e.g. t(0.975, 2) = 4.3027.
/// @throws std::invalid_argument unless 0 < p < 1 and dof > 0.
double StudentTQuantile(double p, double dof);

/// `floor`: the lowest value the quantity can take (0 for an extraction).
/// @throws std::invalid_argument if `values` is empty, holds a non-finite value or one
/// below `floor`, or `confidence` is not in (0, 1).
ReplicateStats ComputeReplicateStats(std::span<const double> values, double confidence = 0.95,
                                     double floor = -std::numeric_limits<double>::infinity());

/// Per-class statistics of extractions over replicates (floor 0). A replicate without an
/// extraction for a class does not count for that class; a class with none has nullopt.
/// @throws std::invalid_argument if the replicates differ in class count.
std::vector<std::optional<ReplicateStats>> ExtractionStats(
    const std::vector<Extraction>& replicates, double confidence = 0.95);

}  // namespace sampleline::plant
