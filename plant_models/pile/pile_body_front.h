#pragma once

// The front of a pile's body: where the particle runs' discharge starts and where the line
// puts the increment's head. The particle runs' bins start at the first grain of the body,
// the grains ahead of the last stretch of `gap_m` (kBodyGapM, 3 cm) with no grain being the
// splash they take off (dem/lab/belt_transfer_experiment.h). With the grains placed
// independently at the model's linear density lambda(x) (particles per m: mass over the
// class's particle mass), a grain is followed by such a gap with probability exp(-lambda g),
// so gaps occur at the rate r(x) = lambda exp(-lambda g) per m, and the probability that no
// gap lies between x and the pile's middle (its median particle) is exp(-N_g(x)), N_g the
// integral of r over that stretch. The body's front (the last gap) then lies ahead of x with
// probability exp(-N_g(x)); its median is where N_g = ln 2. A run of columns with no
// particle at all, `gap_m` or longer, is a gap for certain: the front is where it starts.

#include <vector>

#include "plant_models/per_class.h"

namespace sampleline::plant {

/// The particle runs' splash gap (dem/lab/belt_transfer_pile.cc, kSplashGapM).
inline constexpr double kBodyGapM = 0.03;

/// The expected front of a pile's body behind the front of equal columns of
/// `column_m`: where N_g, the expected number of gaps of `gap_m` or more between there and
/// the median particle, is ln 2 (0 when fewer are expected ahead of the median, or the pile
/// holds no particle). Particles are mass / particle_kg per class.
double ExpectedBodyFront(const std::vector<PerClass>& columns, double column_m,
                         const PerClass& particle_kg, double gap_m);

}  // namespace sampleline::plant
