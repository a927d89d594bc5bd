#pragma once

// The pile on a belt as the belt-transfer experiment (belt_transfer_experiment.h) measures
// it: its profile column by column, its front and top, and the grains apart from the heap
// (the drop's splash). Belt frame: x along the travel. SI units.

#include <cstddef>
#include <string>
#include <vector>

#include "dem/particle_world.h"

namespace sampleline::dem {

/// One column of a pile's profile, front first, in the belt's frame.
struct PileColumn {
  double x_from_front_m = 0.0;  // start of the column behind the pile's front
  double length_m = 0.0;
  double top_m = 0.0;                 // highest particle top above the belt
  std::vector<double> mass_kg;        // per class
  std::vector<double> mean_height_m;  // per class, centre above the belt (0: none there)
};

struct StageProfile {
  std::string stage;  // "belt_1" (settled after the pour), "belt_2" (after the transfer)
  double length_m = 0.0;
  std::vector<PileColumn> columns;
};

/// The highest column top of a profile (0 with no columns).
double PileTop(const StageProfile& stage);

/// The particles' front along the belt: the largest x + radius (-1e300 with none).
double PileFront(const ParticleWorld& world);

/// Slots of the particles apart from the heap along the belt: sorted by x, the heap is the
/// heaviest run of particles whose neighbours along x are closer than kSplashGapM; the rest
/// (grains that bounced ahead or behind over a gap with no grain) are the splash. (A first
/// version asked for grain contacts, gaps under 1 mm, in 3-D: after the 1.23 m drop the pile
/// on belt 2 is a scattered layer, not a heap of touching grains, and 361 of 396 grains
/// came out as "splash".)
std::vector<int> ApartFromTheHeap(const ParticleWorld& world);

/// The profile of the particles on a belt whose top is at `belt_top_z`: `bins` equal
/// columns from the pile's front back over its length, each with its top and, per class
/// (of `classes`), its mass and mean centre height above the belt.
StageProfile ProfileOnBelt(const ParticleWorld& world, const std::string& stage, double belt_top_z,
                           int bins, std::size_t classes);

}  // namespace sampleline::dem
