#include "plant_models/primary_kinematics.h"

#include <algorithm>

namespace sampleline::plant {

PrimaryKinematics PrimaryKinematics::FromConfig(const LineConfig& config) {
  PrimaryKinematics k;
  k.clearance_m = config.primary.park_clearance_m;
  k.stream_width_m = config.feed.stream_width_m;
  k.aperture_m = config.primary.aperture_m;
  k.speed_m_per_s = config.primary.speed_m_per_s;
  k.acceleration_m_per_s2 = config.primary.acceleration_m_per_s2;
  k.deceleration_m_per_s2 = config.primary.deceleration_m_per_s2;
  return k;
}

double PrimaryKinematics::OverlapFraction(double s_m) const {
  const double lead = s_m - clearance_m;
  const double overlap = std::min(lead, stream_width_m) - std::max(lead - aperture_m, 0.0);
  return std::max(0.0, overlap) / stream_width_m;
}

}  // namespace sampleline::plant
