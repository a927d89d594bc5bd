#pragma once

// A running belt in the particle world, for the belt-transfer experiment (issue 14,
// docs/segregation.md "Fitting the model"): a kinematic slab that stays where it is while
// its surface moves. Its pose is held and its velocity set to the belt speed along +x
// every step (ParticleWorld::SetWallTarget), so the solver's friction and restitution see
// a surface moving at the belt speed, as for the cutter's lips, and no geometry travels
// (a real belt's surface is endless). SI units, world frame: x along the belt's travel,
// y across it, z up.

#include "dem/particle_world.h"

namespace sampleline::dem {

class RunningBelt {
 public:
  /// The belt's top surface spans [x0, x1] x [-width / 2, width / 2] at height top_z; the
  /// slab is `thickness_m` deep.
  /// @throws std::invalid_argument on x1 <= x0, a non-positive width or thickness, or a
  /// negative speed.
  RunningBelt(ParticleWorld& world, double x0_m, double x1_m, double width_m, double top_z_m,
              double speed_m_per_s, double thickness_m = 0.02);
  /// Call before every ParticleWorld::Step: the slab stays put, its surface at the speed.
  void Hold();
  int wall() const { return wall_; }
  double speed_m_per_s() const { return speed_m_per_s_; }

 private:
  ParticleWorld& world_;
  int wall_ = -1;
  btTransform pose_;
  double speed_m_per_s_ = 0.0;
};

}  // namespace sampleline::dem
