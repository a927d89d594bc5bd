#include "dem/lab/pour_inlet.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sampleline::dem {

double DeepestOverlap(const ParticleWorld& world, const btVector3& at, double radius_m) {
  double deepest = 0.0;
  for (int s : world.active()) {
    const double gap = static_cast<double>((world.Position(s) - at).length()) - radius_m -
                       world.particle(s).radius_m;
    deepest = std::max(deepest, -gap);
  }
  return deepest;
}

std::vector<btVector3> InletCandidates(const InletShape& shape, double radius_m, int tries,
                                       std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<btVector3> out;
  out.reserve(static_cast<std::size_t>(std::max(tries, 0)));
  for (int i = 0; i < tries; ++i) {
    double x = shape.x;
    double y = shape.y;
    if (shape.kind == InletShape::Kind::kDisk) {
      const double rho = shape.radius_m * std::sqrt(unit(rng));
      const double phi = 2.0 * std::numbers::pi * unit(rng);
      x += rho * std::cos(phi);
      y += rho * std::sin(phi);
    } else {
      const double hx = std::max(0.0, shape.half_x_m - radius_m);
      const double hy = std::max(0.0, shape.half_y_m - radius_m);
      x += (2.0 * unit(rng) - 1.0) * hx;
      y += (2.0 * unit(rng) - 1.0) * hy;
    }
    out.emplace_back(static_cast<btScalar>(x), static_cast<btScalar>(y),
                     static_cast<btScalar>(shape.z));
  }
  return out;
}

std::optional<btVector3> FirstFreePoint(const ParticleWorld& world,
                                        const std::vector<btVector3>& candidates, double radius_m,
                                        double clearance_m) {
  if (candidates.empty()) return std::nullopt;
  // Only particles within reach of the entry plane can be in the way: gather them once.
  double r_max = 0.0;
  for (int s : world.active()) r_max = std::max(r_max, world.particle(s).radius_m);
  const double reach = radius_m + r_max + clearance_m;
  double z_lo = static_cast<double>(candidates.front().z());
  double z_hi = z_lo;
  for (const auto& c : candidates) {
    z_lo = std::min(z_lo, static_cast<double>(c.z()));
    z_hi = std::max(z_hi, static_cast<double>(c.z()));
  }
  std::vector<int> near;
  for (int s : world.active()) {
    const double z = static_cast<double>(world.Position(s).z());
    if (z > z_lo - reach && z < z_hi + reach) near.push_back(s);
  }
  for (const auto& c : candidates) {
    bool free = true;
    for (int s : near) {
      const double gap = static_cast<double>((world.Position(s) - c).length()) - radius_m -
                         world.particle(s).radius_m;
      if (gap < clearance_m) {
        free = false;
        break;
      }
    }
    if (free) return c;
  }
  return std::nullopt;
}

}  // namespace sampleline::dem
