#include "plant_models/expected_counts.h"

#include <cmath>

namespace sampleline::plant {

PerClass ExpectedPassCounts(const PerClass& fed_kg, const PerClass& particle_kg,
                            double sector_share) {
  PerClass out(fed_kg.size(), 0.0);
  for (std::size_t j = 0; j < fed_kg.size() && j < particle_kg.size(); ++j) {
    if (particle_kg[j] > 0.0) out[j] = fed_kg[j] / particle_kg[j] * sector_share;
  }
  return out;
}

std::size_t UnitsToResolve(double count_per_unit) {
  if (!(count_per_unit > 0.0)) return 0;
  return static_cast<std::size_t>(std::ceil(kResolvedCount / count_per_unit));
}

}  // namespace sampleline::plant
