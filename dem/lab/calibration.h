#pragma once

// The virtual lab (issue 12 item 4), the study's calibration tests reproduced with the
// stage's own contact law (the study's calibration, docs/calibration.md): a drop test for the
// coefficient of restitution, a poured heap (free-flow test) for the angle of repose, and a
// central-flow test for the draw-down angle (draw_down.h). The designed experiment
// over the contact knobs that uses them is calibration_design.h.

#include <cstdint>
#include <string>
#include <vector>

#include "dem/contact_law.h"
#include "dem/dem_config.h"
#include "dem/lab/heap_surface.h"
#include "plant_models/config.h"

namespace sampleline::dem {

struct DropTestResult {
  double impact_speed_m_per_s = 0.0;
  double rebound_speed_m_per_s = 0.0;
  double restitution = 0.0;  // rebound / impact
};

/// Drops one sphere of `diameter_m` from `height_m` (gap to the plate) onto a sampler plate.
DropTestResult RunDropTest(const DemConfig& config, double diameter_m, double density_kg_per_m3,
                           double height_m);

struct HeapOptions {
  /// One particle enters every this long, from a small inlet 3 largest diameters above the
  /// heap's top: the heap builds by avalanches, as a lab pour does, not by impacts.
  double pour_interval_s = 5e-4;
  /// After the last particle: settle until every particle is slower than rest_speed, at
  /// most this long.
  double settle_max_s = 0.3;
  double rest_speed_m_per_s = 0.01;
  /// A particle that finds no room at the inlet waits (pour_inlet.h); waiting longer than
  /// this means the inlet is buried, an error.
  double max_inlet_wait_s = 1.0;
};

struct HeapTestResult {
  int particles = 0;
  double angle_rad = 0.0;  // the cone's angle (surface.angle_rad)
  double height_m = 0.0;
  double radius_m = 0.0;             // the foot's
  HeapSurface surface;               // the profile, per-sector angles and the heap's error bar
  std::vector<SettledGrain> grains;  // the settled heap (for the report's dumps)
  /// Particles that entered overlapping one already in the world, and the deepest overlap
  /// (m), counted over every particle at each entry: 0 with the inlet of pour_inlet.h (the
  /// inlet before it put 177 of 300 inside others, docs/calibration.md).
  int overlapping_pours = 0;
  double deepest_pour_overlap_m = 0.0;
  /// Mass that entered (kg, the sum of the poured particles' masses), the steps particles
  /// spent waiting at the inlet for room (summed), and when the last one entered (s).
  double poured_mass_kg = 0.0;
  std::int64_t pour_wait_steps = 0;
  double pour_s = 0.0;
  double simulated_s = 0.0;
  std::int64_t particle_steps = 0;
  double wall_s = 0.0;
};

/// Pours `count` particles of `material`'s size distribution (by mass, as counts) onto a
/// belt-surface floor, lets them settle and measures the heap's angle (heap_surface.h) on
/// rings half a grain wide (half the mean of the count-median and the top size), 8 sectors,
/// the foot where the surface is down to two count-median diameters.
HeapTestResult RunHeapTest(const DemConfig& config, const plant::MaterialConfig& material,
                           int count, std::uint64_t seed, const HeapOptions& options = {});

/// The surface grid of a heap of `count` particles of `material`: rings half a grain wide
/// (half the mean of the count-median and the top size), the foot at two count-median
/// diameters, 8 sectors, the 20-80 % height band.
HeapSurfaceOptions HeapSurfaceOptionsFor(const plant::MaterialConfig& material, int count);

/// Measures `heap`'s surface from its grains and sets its angle, height and foot radius.
void MeasureHeap(HeapTestResult& heap, const HeapSurfaceOptions& options);

/// The lab's time step for the impulse law (s): the fines (1.25 mm radius) poured from
/// 3 x 15 mm fall at about 1 m/s, 0.4 mm per step, under half a radius (the tunnelling
/// bound of dem_config.h).
constexpr double kLabTimeStepS = 4e-4;

/// The time step a lab test runs at with `config`'s law: kLabTimeStepS for an impulse law,
/// the law's resolving step for the material's smallest class for a soft law.
double LabTimeStep(const DemConfig& config, const plant::MaterialConfig& material);

/// The mapped Bullet parameters of each pair type (printed with the calibration report).
struct PairTable {
  std::vector<std::string> names;
  std::vector<BulletContactParams> params;
};
PairTable MappedPairs(const DemConfig& config, const plant::MaterialConfig& material);

}  // namespace sampleline::dem
