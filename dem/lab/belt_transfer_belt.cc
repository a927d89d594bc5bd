#include "dem/lab/belt_transfer_belt.h"

#include <stdexcept>

#include "dem/lab/lab_tools.h"

namespace sampleline::dem {

RunningBelt::RunningBelt(ParticleWorld& world, double x0_m, double x1_m, double width_m,
                         double top_z_m, double speed_m_per_s, double thickness_m)
    : world_(world), pose_(IdentityPose()), speed_m_per_s_(speed_m_per_s) {
  if (!(x1_m > x0_m) || !(width_m > 0.0) || !(thickness_m > 0.0) || !(speed_m_per_s >= 0.0)) {
    throw std::invalid_argument(
        "RunningBelt: need x1 > x0, width > 0, thickness > 0 and speed >= 0");
  }
  wall_ =
      world_.AddWall(Box(x0_m, x1_m, -0.5 * width_m, 0.5 * width_m, top_z_m - thickness_m, top_z_m),
                     SurfaceKind::kBelt, pose_, true);
  Hold();
}

void RunningBelt::Hold() {
  world_.SetWallTarget(wall_, pose_, btVector3(static_cast<btScalar>(speed_m_per_s_), 0, 0),
                       btVector3(0, 0, 0));
}

}  // namespace sampleline::dem
