#pragma once

// Arithmetic on per-class masses and flows (PerClass, config.h), shared by the stations.

#include <cstddef>

#include "plant_models/config.h"

namespace sampleline::plant {

/// a += b, class by class (a grows to b's size).
inline void AddTo(PerClass& a, const PerClass& b) {
  if (a.size() < b.size()) a.resize(b.size(), 0.0);
  for (std::size_t j = 0; j < b.size(); ++j) a[j] += b[j];
}

/// a * k, class by class.
inline PerClass Scaled(const PerClass& a, double k) {
  PerClass out(a);
  for (double& v : out) v *= k;
  return out;
}

inline PerClass Zeros(std::size_t classes) { return PerClass(classes, 0.0); }

}  // namespace sampleline::plant
