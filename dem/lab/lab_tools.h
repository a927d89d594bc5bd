#pragma once

// What the virtual lab's tests (calibration.h, draw_down.h) share: slabs and boxes as
// convex walls, the order in which a poured sample's particles arrive, and the surface
// profile of a settled bed. SI units (the world converts to Bullet's mm).

#include <array>
#include <cstdint>
#include <vector>

#include "btBulletDynamicsCommon.h"
#include "dem/particle_world.h"
#include "plant_models/config.h"

namespace sampleline::dem {

/// Corner points of an axis-aligned box [x0, x1] x [y0, y1] x [z0, z1] (m).
std::vector<btVector3> Box(double x0, double x1, double y0, double y1, double z0, double z1);

btTransform IdentityPose();

/// The classes of `count` particles of `material`'s size distribution (mass fractions turned
/// into counts, n_j ~ f_j / d_j^3, rounded to `count` by largest remainder), in a random
/// order from `seed`. Every class with a mass fraction appears in its count's proportion.
std::vector<int> PouredClassSequence(const plant::MaterialConfig& material, int count,
                                     std::uint64_t seed);

/// Particle diameters of the material's classes (m).
std::vector<double> ClassDiameters(const plant::MaterialConfig& material);

/// The count-weighted median diameter of `count` poured particles (m): the surface
/// profiles' bin width scale (the fines for the plant's ore, 92 % of the count).
double CountMedianDiameter(const plant::MaterialConfig& material, int count);

/// Adds a poured particle at (x, y, z) (m), entering at the pour's 0.3 m/s downwards.
void PourParticle(ParticleWorld& world, int class_index, std::int64_t id, double x, double y,
                  double z);

/// Height of the highest resting particle's centre (slower than 5 cm/s; 0 for none): where
/// the next poured particle must enter above.
double RestingTop(const ParticleWorld& world);

/// Largest speed of the particles in the world (m/s).
double MaxSpeed(const ParticleWorld& world);

/// Least-squares slope of z over x for the points (x, z); 0 with fewer than 2 points.
double FitSlope(const std::vector<std::array<double, 2>>& points);

}  // namespace sampleline::dem
