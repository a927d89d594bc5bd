#pragma once

// A what-if against its baseline, replicate by replicate (issue 27 item 1). Both runs use
// common random numbers (replicate i of each draws from the same seed and the same named
// streams, kernel/random.h), so the differences d_i = whatif_i - base_i are paired and the
// test is the paired t test:
//
//   mean difference   dbar = sum d_i / n,   sd of the differences s (n - 1),
//   95 % interval     dbar -+ t(0.975, n - 1) s / sqrt(n)            (Student t),
//   two-sided p       2 (1 - F_t(|dbar| / (s / sqrt(n)); n - 1)),  significant when p < 0.05.
//
// Replicates needed to resolve a difference delta with power 0.8 at 5 % two-sided: the
// smallest n >= 2 whose exact power reaches 0.8, taking s as the sd of the differences,
//
//   power(n) = P(T' > t_c) + P(T' < -t_c),  T' ~ noncentral t(n - 1, delta sqrt(n) / s),
//   t_c = t(0.975, n - 1)
//
// (Boost.Math's noncentral t; the normal approximation ((z_.975 + z_.8) s / delta)^2 is
// smaller by about z_.975^2 / 2 = 1.9, Guenther 1981). A planning figure: s is estimated
// from the replicates at hand.
//
// Limits: with n < 2 pairs the sd, the interval, p, the significance and the replicates
// needed are not estimable (absent). With s = 0 (every replicate differs by the same
// amount, for instance a what-if equal to its baseline) the interval is [dbar, dbar], p is
// 1 when dbar = 0 and 0 otherwise, and any n >= 2 resolves delta.

#include <optional>
#include <span>
#include <string>

namespace sampleline::plant {

struct PairedDifference {
  int n = 0;                         // pairs
  std::optional<double> mean;        // of whatif - base; absent with no pair
  std::optional<double> stddev;      // of the differences, n - 1; n >= 2
  std::optional<double> half_width;  // t(0.5 + confidence / 2, n - 1) s / sqrt(n); n >= 2
  std::optional<double> p_value;     // two-sided; n >= 2
  double confidence = 0.95;
  std::optional<double> low() const;
  std::optional<double> high() const;
  /// p < 1 - confidence; absent when p is.
  std::optional<bool> significant() const;
};

/// The paired statistics of `whatif[i] - base[i]`.
/// @throws std::invalid_argument when the spans differ in length, a value is not finite
/// or `confidence` is not in (0, 1).
PairedDifference ComparePaired(std::span<const double> base, std::span<const double> whatif,
                               double confidence = 0.95);

/// The power of the two-sided paired t test at level `alpha` with `n` >= 2 pairs to detect
/// a true mean difference `delta` when the differences' sd is `sd` > 0 (noncentral t).
/// @throws std::invalid_argument on n < 2, sd <= 0 or alpha outside (0, 1).
double PairedTestPower(int n, double delta, double sd, double alpha = 0.05);

struct ReplicatesNeeded {
  enum class Kind {
    kNotEstimable,  // fewer than 2 pairs: no sd
    kAny,           // sd = 0: any n >= 2 resolves delta
    kCount,         // `n` replicates
    kMoreThan,      // more than `n` (the search's cap)
  };
  Kind kind = Kind::kNotEstimable;
  int n = 0;
  /// "not estimable", "any", "34", "more than 100000".
  std::string Text() const;
};

/// The search's cap: past it, ReplicatesNeeded says "more than".
inline constexpr int kMaxReplicatesNeeded = 100000;

/// The smallest n >= 2 with PairedTestPower(n, delta, sd, alpha) >= power; `sd` absent:
/// not estimable. @throws std::invalid_argument on delta <= 0, sd < 0, or alpha or power
/// outside (0, 1).
ReplicatesNeeded ReplicatesToResolve(double delta, std::optional<double> sd, double alpha = 0.05,
                                     double power = 0.8);

}  // namespace sampleline::plant
