#pragma once

// How many particles of each class a sample is expected to hold (issue 30): a pass's
// sample, from what fell in its window; a composite, the sum over its passes. A class whose
// composite expects fewer than kResolvedCount particles is unresolved: its extraction is a
// count of a few spheres, so a 0 % or a 400 % says nothing about the cutter.

#include <cstddef>

#include "plant_models/config.h"

namespace sampleline::plant {

/// The count below which a composite's class is unresolved. A Poisson count of mean 5 has
/// a relative standard deviation of 1 / sqrt(5) = 45 %: below it, one replicate's extraction
/// of the class is mostly counting noise.
inline constexpr double kResolvedCount = 5.0;

/// Expected particles of each class in a pass's sample: the mass of the class that fell in
/// the pass window over the mass of one of its particles, times the sector's share of the
/// window (VezinGeometry::sector_share_of_window: what a cutter takes of a stream that falls
/// evenly through the window, with no exclusion of any size).
PerClass ExpectedPassCounts(const PerClass& fed_kg, const PerClass& particle_kg,
                            double sector_share);

/// Whether an expected count resolves its class (>= kResolvedCount).
inline bool Resolved(double expected_count) { return expected_count >= kResolvedCount; }

/// How many of a unit (cycles in a replicate's composite, or replicates pooled) that expects
/// `count_per_unit` particles would expect kResolvedCount: ceil(5 / count); 0 when none is
/// expected at all (no number of units would do).
std::size_t UnitsToResolve(double count_per_unit);

}  // namespace sampleline::plant
