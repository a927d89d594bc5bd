#pragma once

// The central-flow (draw-down) test of the study's calibration (physics.md: the ore's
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

struct DrawDownOptions {
  double box_length_m = 0.07;       // x: slot in the middle
  double box_depth_m = 0.03;        // y: 2 top sizes
  double slot_width_m = 0.025;      // 1.7 top sizes: the few 15 mm spheres pass
  double fill_interval_s = 2.5e-4;  // one particle enters every this long while filling
  double settle_s = 0.1;            // after filling, before the slot opens
  double drain_max_s = 0.5;         // drain until at rest, at most this long
  double rest_speed_m_per_s = 0.01;
};

struct DrawDownResult {
  int particles = 0;  // filled
  int drained = 0;    // left through the slot
  double fill_height_m = 0.0;
  double angle_rad = 0.0;  // mean of the two flanks
  double left_angle_rad = 0.0;
  double right_angle_rad = 0.0;
  double simulated_s = 0.0;
  std::int64_t particle_steps = 0;
  double wall_s = 0.0;
};

/// @throws std::invalid_argument when the box cannot hold the particles or the slot is
///         not inside the floor.
DrawDownResult RunDrawDownTest(const DemConfig& config, const plant::MaterialConfig& material,
                               int count, std::uint64_t seed, const DrawDownOptions& options = {});

}  // namespace sampleline::dem
