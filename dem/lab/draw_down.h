#pragma once

// The central-flow (draw-down) test of the study's calibration (the ore's
// draw-down angle is 67 deg). A box is filled by pouring the ore's size distribution, a
// slot in the middle of its floor is opened, the material drains through it, and the angle
// of the crater's flanks left standing on both sides of the slot is the draw-down angle.
// Quasi-2D: the box is a few top sizes deep (y) so the crater is a trough along y and its
// flanks are planes, fitted as the highest particle top per x bin between 15 % and 85 %
// of the fill height. Walls are the sampler's steel (the lab box), floor too.

#include <cstdint>

#include "dem/dem_config.h"
#include "plant_models/config.h"

namespace sampleline::dem {

/// The box, sized for the plant's ore (top size d_max = 15 mm). The slot: a bed arches
/// (bridges) over an opening narrower than about 5-6 particle diameters (Beverloo's law's
/// empty annulus k d, k about 1.5 (1-3), on both sides, and the 5-6 d of the arching rule for
/// coarse free-flowing material), so the slot is 6 d_max = 90 mm: no arch of the coarse
/// spheres can span it, and the fines (2.5 mm) see 36 diameters. The box of the first design
/// (70 x 30 mm, a 25 mm slot, 1.7 d_max) bridged (docs/calibration.md). Shoulders of 3 d_max
/// (45 mm) on each side: a flank at the ore's 67 deg rising a fill height of 3 d_max from the
/// slot edge covers 0.42 of that, one at 45 deg all of it, so a flank of 45 deg or steeper
/// stands on the floor, not on the end walls (the shipped knobs' 22 deg does not:
/// docs/calibration.md). Depth 2 d_max (quasi-2D, as before).
struct DrawDownOptions {
  double box_length_m = 0.18;  // x: the slot plus two shoulders of 45 mm
  double box_depth_m = 0.03;   // y: 2 top sizes
  double slot_width_m = 0.09;  // 6 top sizes: no arch spans it
  /// Particles enter the rain over the whole box at this mean rate, several per step where
  /// there is room (pour_inlet.h), from 2 top sizes above the bed.
  double fill_interval_s = 2.5e-5;
  double settle_s = 0.1;     // after filling, before the slot opens
  double drain_max_s = 0.5;  // drain until at rest, at most this long
  double rest_speed_m_per_s = 0.01;
  /// A particle that finds no room in the rain waits; longer than this is an error.
  double max_fill_wait_s = 1.0;
};

struct DrawDownResult {
  int particles = 0;  // filled
  int drained = 0;    // left through the slot
  double fill_height_m = 0.0;
  double angle_rad = 0.0;  // mean of the two flanks (0 where a side has no flank)
  double left_angle_rad = 0.0;
  double right_angle_rad = 0.0;
  /// Bins of each flank inside the fitted band (15-85 % of the fill height): a side with
  /// fewer than 2 has no flank (no crater formed, e.g. the bed bridged over the slot).
  int left_bins = 0;
  int right_bins = 0;
  /// Particles that entered overlapping one already in the box (counted over all of them).
  int overlapping_fills = 0;
  double filled_mass_kg = 0.0;
  double simulated_s = 0.0;
  std::int64_t particle_steps = 0;
  double wall_s = 0.0;
  bool HasCrater() const { return left_bins >= 2 && right_bins >= 2; }
};

/// The box of DrawDownOptions' rule for `material`'s top size d_max: slot 6 d_max, shoulders
/// 3 d_max, depth 2 d_max (the defaults are this box for the plant's ore).
DrawDownOptions DrawDownBoxFor(const plant::MaterialConfig& material);

/// @throws std::invalid_argument when the box cannot hold the particles or the slot is
///         not inside the floor.
DrawDownResult RunDrawDownTest(const DemConfig& config, const plant::MaterialConfig& material,
                               int count, std::uint64_t seed, const DrawDownOptions& options = {});

}  // namespace sampleline::dem
