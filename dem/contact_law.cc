#include "dem/contact_law.h"

#include <stdexcept>

namespace sampleline::dem {

double PairFriction(const DemMaterial& material, SurfaceKind a, SurfaceKind b) {
  if (IsWall(a) && IsWall(b)) {
    throw std::invalid_argument("PairFriction: no friction is defined between two walls");
  }
  const SurfaceKind wall = IsWall(a) ? a : b;
  switch (wall) {
    case SurfaceKind::kParticle:
      return material.friction_particle_particle;
    case SurfaceKind::kSampler:
      return material.friction_particle_sampler;
    case SurfaceKind::kBelt:
      return material.friction_particle_belt;
  }
  throw std::logic_error("PairFriction: unknown surface kind");
}

double Reduced(double x_a, double x_b) {
  if (x_a <= 0.0) return x_b;
  if (x_b <= 0.0) return x_a;
  return 1.0 / (1.0 / x_a + 1.0 / x_b);
}

}  // namespace sampleline::dem
