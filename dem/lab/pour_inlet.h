#pragma once

// Where a poured particle may enter the virtual lab's world (calibration.h, draw_down.h):
// only where it overlaps nothing already there. An inlet that drops particles at random
// points of a small disk puts most of them inside the column of those poured just before
// (177 of 300 in a 300-particle heap, by up to 6.2 mm, docs/calibration.md): an impulse law
// pushes such pairs apart and releases the overlap as motion, a soft law fires them off.
// A lab funnel cannot do that; this inlet lets a particle in only where there is room, and
// otherwise the particle waits at the inlet until the column below has moved on.

#include <optional>
#include <random>
#include <vector>

#include "btBulletDynamicsCommon.h"
#include "dem/particle_world.h"

namespace sampleline::dem {

/// Deepest overlap (m) of a sphere of `radius_m` at `at` (m) with any particle of `world`
/// (sum of radii minus centre distance; 0 when it touches none). Every particle is checked.
double DeepestOverlap(const ParticleWorld& world, const btVector3& at, double radius_m);

/// Candidate entry points (m) of one pour attempt, drawn uniformly from a horizontal shape.
struct InletShape {
  enum class Kind { kDisk, kRectangle } kind = Kind::kDisk;
  double x = 0.0;  // centre (m)
  double y = 0.0;
  double z = 0.0;         // height of the entry plane (m)
  double radius_m = 0.0;  // kDisk
  double half_x_m = 0.0;  // kRectangle
  double half_y_m = 0.0;  // kRectangle
};

/// `tries` uniform points of `shape` for a sphere of `radius_m` (a rectangle is shrunk by
/// the radius, so the sphere lies inside it), in the order drawn from `rng`.
std::vector<btVector3> InletCandidates(const InletShape& shape, double radius_m, int tries,
                                       std::mt19937_64& rng);

/// The first of `candidates` where a sphere of `radius_m` keeps at least `clearance_m` from
/// every particle of `world`; nullopt when none does (the pour waits for room).
std::optional<btVector3> FirstFreePoint(const ParticleWorld& world,
                                        const std::vector<btVector3>& candidates, double radius_m,
                                        double clearance_m);

/// Candidates tried per step while a particle waits at an inlet.
constexpr int kInletTriesPerStep = 16;
/// Gap kept at entry (m): 1 um, above the single-precision rounding of a mm-scale position
/// (Bullet's 1 unit = 1 mm, float: 1e-7 relative), far below any contact's reach.
constexpr double kInletClearanceM = 1e-6;

}  // namespace sampleline::dem
