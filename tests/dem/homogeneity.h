#pragma once

// Pearson's chi-square test of homogeneity on a 2 x K table (sampled / rejected counts per
// size class), its critical value, and its power against one class sampled at a reduced
// rate. For the particle stage's "every class extracted alike" tests (pass_test.cc).
//
// Chi-square with an even number of degrees of freedom k = 2m has the closed-form CDF
// F_k(x) = 1 - exp(-x/2) sum_{i<m} (x/2)^i / i!; the noncentral chi-square with
// noncentrality lambda is the Poisson(lambda / 2) mixture of central ones of k + 2j degrees
// of freedom (Johnson, Kotz and Balakrishnan, Continuous Univariate Distributions 2,
// ch. 29). Under the alternative, the Pearson statistic of a 2 x K table is approximately
// noncentral chi-square with K - 1 degrees of freedom and
// lambda = sum_j n_j (p_j - p_bar)^2 / (p_bar (1 - p_bar)), p_bar = sum_j n_j p_j / sum_j n_j
// (Cochran 1952), for row totals n_j and sampling probabilities p_j.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace sampleline::dem::testing {

/// CDF of the central chi-square with an even number k of degrees of freedom.
inline double ChiSquareCdfEven(double x, int k) {
  if (k <= 0 || k % 2 != 0) throw std::invalid_argument("ChiSquareCdfEven: k must be even > 0");
  if (x <= 0.0) return 0.0;
  double term = 1.0;
  double sum = 0.0;
  for (int i = 0; i < k / 2; ++i) {
    sum += term;
    term *= 0.5 * x / (i + 1);
  }
  return 1.0 - std::exp(-0.5 * x) * sum;
}

/// CDF of the noncentral chi-square (k even, noncentrality lambda >= 0).
inline double NoncentralChiSquareCdfEven(double x, int k, double lambda) {
  double weight = std::exp(-0.5 * lambda);
  double cdf = 0.0;
  // Poisson weights to j = 2000 cover lambda up to several hundred to < 1e-12.
  for (int j = 0; j < 2000; ++j) {
    cdf += weight * ChiSquareCdfEven(x, k + 2 * j);
    weight *= 0.5 * lambda / (j + 1);
    if (j > lambda && weight < 1e-15) break;
  }
  return cdf;
}

/// Upper-tail critical value: P(X > c) = alpha for chi-square with k (even) degrees of freedom.
inline double ChiSquareCritical(double alpha, int k) {
  double lo = 0.0;
  double hi = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (1.0 - ChiSquareCdfEven(mid, k) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Pearson chi-square of the 2 x K table (sampled[j], rejected[j]).
inline double PearsonChiSquare(const std::vector<double>& sampled,
                               const std::vector<double>& rejected) {
  double total_s = 0.0;
  double total = 0.0;
  for (std::size_t j = 0; j < sampled.size(); ++j) {
    total_s += sampled[j];
    total += sampled[j] + rejected[j];
  }
  double chi2 = 0.0;
  for (std::size_t j = 0; j < sampled.size(); ++j) {
    const double row = sampled[j] + rejected[j];
    const double es = row * total_s / total;
    const double er = row - es;
    chi2 +=
        (sampled[j] - es) * (sampled[j] - es) / es + (rejected[j] - er) * (rejected[j] - er) / er;
  }
  return chi2;
}

/// Power of the level-alpha test for K = rows.size() classes (K - 1 even) with these row
/// totals, when every class is sampled with probability p except one, sampled with
/// `ratio` x p (ratio 0.8: that class's extraction 20 % lower relative to the others). The
/// least over which class is the odd one.
inline double HomogeneityPower(const std::vector<double>& rows, double p, double ratio,
                               double alpha) {
  const int k = static_cast<int>(rows.size()) - 1;
  const double critical = ChiSquareCritical(alpha, k);
  double least = 1.0;
  for (std::size_t odd = 0; odd < rows.size(); ++odd) {
    double n = 0.0;
    double np = 0.0;
    for (std::size_t j = 0; j < rows.size(); ++j) {
      n += rows[j];
      np += rows[j] * (j == odd ? ratio * p : p);
    }
    const double p_bar = np / n;
    double lambda = 0.0;
    for (std::size_t j = 0; j < rows.size(); ++j) {
      const double pj = j == odd ? ratio * p : p;
      lambda += rows[j] * (pj - p_bar) * (pj - p_bar);
    }
    lambda /= p_bar * (1.0 - p_bar);
    least = std::min(least, 1.0 - NoncentralChiSquareCdfEven(critical, k, lambda));
  }
  return least;
}

}  // namespace sampleline::dem::testing
