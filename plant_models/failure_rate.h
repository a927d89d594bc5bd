#pragma once

// How often a check fails over many cycles (issue 27 item 2): the share of the cycles it
// checked that failed, with its exact (Clopper-Pearson) interval. With k failures in n
// cycles and alpha = 1 - confidence,
//
//   lower = B(alpha / 2; k, n - k + 1)        (0 when k = 0)
//   upper = B(1 - alpha / 2; k + 1, n - k)    (1 when k = n)
//
// B(q; a, b) the q quantile of the Beta(a, b) distribution (Boost.Math's ibeta_inv): the
// interval holds every rate p under which seeing k or more (lower) or k or fewer (upper)
// failures has probability at least alpha / 2. It never reaches below 0 or above 1 and
// covers the true rate in at least `confidence` of repeated runs, also at k = 0, where
// the normal approximation's interval is empty ([0, 0]): 0 failures in 200 cycles means a
// rate under 1.8 % at 95 %, not a rate of 0.

namespace sampleline::plant {

struct FailureRate {
  int failed = 0;
  int checked = 0;
  double confidence = 0.95;
  double lower = 0.0;  // with no cycle checked: [0, 1]
  double upper = 1.0;
  /// failed / checked; 0 with no cycle checked.
  double rate() const { return checked > 0 ? static_cast<double>(failed) / checked : 0.0; }
};

/// @throws std::invalid_argument unless 0 <= failed <= checked and confidence is in (0, 1).
FailureRate FailureRateOf(int failed, int checked, double confidence = 0.95);

}  // namespace sampleline::plant
