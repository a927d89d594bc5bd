#pragma once

// The central-flow (draw-down) test of the study's calibration (the ore's
// draw-down angle is 67 deg). A box is filled by pouring the ore's size distribution, a
// slot in the middle of its floor is opened, the material drains through it, and the angle
// of the crater's flanks left standing on both sides of the slot is the draw-down angle.
// Quasi-2D: the box is a few top sizes deep (y) so the crater is a trough along y and its
// flanks are planes, each read from the slot's edge to its rim (lab_box.h FitFlank). Walls
// are the sampler's steel (the lab box), floor too.

#include <cstdint>

#include "dem/dem_config.h"
#include "dem/lab/lab_box.h"
#include "plant_models/config.h"

namespace sampleline::dem {

/// The box, sized for the plant's ore (top size d_max = 15 mm) by DrawDownBoxFor's rule:
/// - the slot: a bed arches (bridges) over an opening narrower than about 5-6 particle
///   diameters (Beverloo's law's empty annulus k d, k about 1.5 (1-3), on both sides, and the
///   5-6 d of the arching rule for coarse free-flowing material), so the slot is 6 d_max =
///   90 mm: no arch of the coarse spheres spans it, and the fines (2.5 mm) see 36 diameters.
///   The box of the first design (70 x 30 mm, a 25 mm slot, 1.7 d_max) bridged;
/// - the shoulders: the crater's wall is read from the slot's edge to where it reaches 85 %
///   of the bed's level, and the lab's test reads the wall of a crater, not a bed drained to
///   the end walls. A wall as
///   shallow as 30 deg (just above the ore's 29 deg repose: a drained crater stands at its
///   repose or steeper) rising 0.85 of a 4 d_max fill ends 0.85 x 60 mm / tan 30 = 88 mm
///   from the slot's edge, so each shoulder is 6 d_max = 90 mm (the ore's 67 deg wall covers
///   0.24 of it). The box of issue 12 (3 d_max shoulders) was bounded by its end walls below
///   45 deg (docs/calibration.md): a flank whose rim lies in the shoulder's far third is
///   flagged (Flank::bounded_by_wall);
/// - depth 2 d_max (quasi-2D): 270 x 30 mm, about 8000 particles for a 4 d_max fill.
struct DrawDownOptions {
  double box_length_m = 0.27;  // x: the slot plus two shoulders of 90 mm
  double box_depth_m = 0.03;   // y: 2 top sizes
  double slot_width_m = 0.09;  // 6 top sizes: no arch spans it
  LabBoxFill fill;
};

/// The bed and its cost (lab_box.h LabBoxRunStats), and the crater.
struct DrawDownResult : LabBoxRunStats {
  int drained = 0;         // left through the slot
  double angle_rad = 0.0;  // mean of the two flanks (0 where a side has no flank)
  double left_angle_rad = 0.0;
  double right_angle_rad = 0.0;
  /// Whole bins from each slot edge to its rim (lab_box.h Flank).
  int left_bins = 0;
  int right_bins = 0;
  /// Particles still standing over the slot after the drain (above the floor's level, a top
  /// size or more in from its edges): a bed that arched over it keeps a column there and has
  /// no crater.
  int over_slot = 0;
  /// A flank the box is too short for (lab_box.h Flank::bounded_by_wall): no reading of the
  /// material.
  bool left_bounded = false;
  bool right_bounded = false;
  /// The slot cleared: fewer particles over it than 1 % of the bed.
  bool HasCrater() const { return over_slot * 100 < particles; }
  bool Bounded() const { return left_bounded || right_bounded; }
};

/// The box of DrawDownOptions' rule for `material`'s top size d_max: slot 6 d_max, shoulders
/// 6 d_max, depth 2 d_max (the defaults are this box for the plant's ore).
DrawDownOptions DrawDownBoxFor(const plant::MaterialConfig& material);

/// @throws std::invalid_argument when the box cannot hold the particles or the slot is
///         not inside the floor.
DrawDownResult RunDrawDownTest(const DemConfig& config, const plant::MaterialConfig& material,
                               int count, std::uint64_t seed, const DrawDownOptions& options = {});

}  // namespace sampleline::dem
