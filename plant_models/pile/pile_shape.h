#pragma once

// The shape of a burden as the primary cutter's discharge lays it on a moving belt.
//
// The discharge falls at one point for `discharge_duration_s` while the belt moves at
// `belt_speed_m_per_s`. The material heaps at its angle of repose phi: with the belt
// still it would be a cone; the belt draws it out into two half cones of base radius r
// joined by a ridge of triangular cross-section (base 2r, height r tan phi) whose length
// is the belt travel during the discharge, l = v * T. The volume fixes r:
//
//     V = (pi / 3) tan(phi) r^3 + tan(phi) r^2 l,          V = m / rho_bulk.
//
// If 2r would exceed the belt width b, the chute spreads the burden across the whole
// width: a prism of trapezoidal long section (end slopes at phi, flat top of length l)
// and area V / b = h (l + h / tan phi).
//
// The mass per unit length along the burden follows the cross-section area: on a half
// cone at distance u from its axis the section is
//     S(u) = tan(phi) (r Y - (u^2 / 2) ln((r + Y) / (r - Y))),  Y = sqrt(r^2 - u^2),
// equal to the ridge's r^2 tan(phi) at u = 0 and 0 at u = r. The size make-up is laid
// uniform: segregation starts on the belt (plant_models/pile/segregation.h).

#include <vector>

#include "plant_models/config.h"

namespace sampleline::plant {

struct BurdenShape {
  double length_m = 0.0;        // along the belt
  double front_offset_m = 0.0;  // front of the burden ahead of the landing point
  double radius_m = 0.0;        // half-cone radius (0 in the full-width case)
  double ridge_m = 0.0;         // l: length of the ridge or the flat top
  double height_m = 0.0;
  bool full_width = false;
  /// Fraction of the mass in each column, front first; sums to 1.
  std::vector<double> column_fraction;
};

/// @throws std::invalid_argument on a non-positive volume, width, angle or column count.
BurdenShape ShapeBurden(double volume_m3, double repose_angle_rad, double belt_speed_m_per_s,
                        double discharge_duration_s, double belt_width_m, int columns);

/// Mass of each class in each column: mass_kg[j] * column_fraction[i]. The last column
/// takes the rounding remainder so that every class sums exactly to mass_kg[j].
std::vector<PerClass> DistributeColumns(const BurdenShape& shape, const PerClass& mass_kg);

}  // namespace sampleline::plant
