#include "dem/contact_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>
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

double EffectiveModulus(const DemMaterial& material, SurfaceKind a, SurfaceKind b) {
  const double nu2 = material.poisson_ratio * material.poisson_ratio;
  const auto young = [&](SurfaceKind kind) {
    return IsWall(kind) ? material.young_boundary_pa : material.young_particle_pa;
  };
  return 1.0 / ((1.0 - nu2) / young(a) + (1.0 - nu2) / young(b));
}

BulletContactParams TangentialAndRolling(const DemMaterial& material, double rolling_scale,
                                         double friction_scale, const ContactSide& a,
                                         const ContactSide& b) {
  BulletContactParams p;
  p.friction = PairFriction(material, a.kind, b.kind) * friction_scale;
  p.rolling_friction_m =
      material.rolling_friction * Reduced(a.radius_m, b.radius_m) * rolling_scale;
  return p;
}

double DampingRatio(double restitution) {
  const double ln_e = std::log(std::max(restitution, 1e-6));
  return -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
}

double Reduced(double x_a, double x_b) {
  if (x_a <= 0.0) return x_b;
  if (x_b <= 0.0) return x_a;
  return 1.0 / (1.0 / x_a + 1.0 / x_b);
}

}  // namespace sampleline::dem
