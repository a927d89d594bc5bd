#pragma once

// The angle of repose of a poured heap from its settled particles (issue 12 item 4,
// docs/calibration.md "The angle estimator"). The surface is sampled on a polar grid around
// the heap's axis (the particles' centroid): rings `ring_width_m` wide, each cut into
// `sectors` equal sectors; a cell's surface is its highest particle top. The ring's surface is
// the median of its cells over the sectors, so one coarse sphere resting on the flank (a
// 15 mm sphere stands 15 mm proud of a 2.5 mm bed) moves one cell of a ring, not the ring.
// The heap's height is the highest ring surface, its foot the first ring beyond the peak
// whose surface is down to `foot_height_m`. The fitted band is the rings whose surface lies
// between `band_low` and `band_high` of the height above the foot: that drops the rounded
// apex cap (where the pour lands) and the toe (the loose grains rolled out beyond the cone)
// by a rule in height, which holds whatever the foot's extent; for an ideal cone it is the
// same band as 20-80 % of its radius. The angle is the cone's: the slope of a line fitted to
// the ring surfaces of the band. Each sector fitted alone over the same rings gives one more
// angle; their spread over sqrt(sectors) is the heap's own error bar.

#include <array>
#include <vector>

namespace sampleline::dem {

/// A settled particle: centre (m) and radius (m).
struct SettledGrain {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double radius = 0.0;
};

struct HeapSurfaceOptions {
  double ring_width_m = 3.75e-3;
  int sectors = 8;
  double foot_height_m = 5e-3;
  double band_low = 0.2;
  double band_high = 0.8;
};

struct HeapSurface {
  std::vector<double> ring_r_m;               // ring centres
  std::vector<double> ring_z_m;               // median over sectors of the cells (-1: no cell)
  std::vector<std::vector<double>> cell_z_m;  // [ring][sector], -1: empty cell
  std::vector<int> fitted_rings;              // rings inside the band
  double height_m = 0.0;
  double foot_radius_m = 0.0;
  double angle_rad = 0.0;                // the cone's (ring medians); 0 without a flank
  std::vector<double> sector_angle_rad;  // per sector with >= 2 cells in the band
  double sector_sd_rad = 0.0;            // spread of the sector angles
  double standard_error_rad = 0.0;       // sector_sd / sqrt(sectors fitted)
  /// The estimator of the run of 2026-12-15 on the same grains, for comparison: the highest
  /// top per ring over all azimuths, a line over 20-80 % of the foot radius.
  double ring_max_angle_rad = 0.0;
};

/// @throws std::invalid_argument for a ring width <= 0, sectors < 1 or a band outside
/// 0 <= low < high <= 1.
HeapSurface MeasureHeapSurface(const std::vector<SettledGrain>& grains,
                               const HeapSurfaceOptions& options);

}  // namespace sampleline::dem
