#include "dem/lab/heap_surface.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/lab/lab_tools.h"

namespace sampleline::dem {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The estimator of the run of 2026-12-15 (highest top per ring, 20-80 % of the foot radius).
double RingMaxAngle(const std::vector<std::vector<double>>& cells, double width, double foot) {
  std::vector<double> top(cells.size(), -1.0);
  for (std::size_t b = 0; b < cells.size(); ++b) {
    for (double z : cells[b]) top[b] = std::max(top[b], z);
  }
  double r_heap = static_cast<double>(cells.size()) * width;
  for (std::size_t b = 0; b < top.size(); ++b) {
    if (top[b] < foot) {
      r_heap = static_cast<double>(b) * width;
      break;
    }
  }
  std::vector<std::array<double, 2>> flank;
  for (std::size_t b = 0; b < top.size(); ++b) {
    const double rc = (static_cast<double>(b) + 0.5) * width;
    if (rc < 0.2 * r_heap || rc > 0.8 * r_heap || top[b] < 0) continue;
    flank.push_back({rc, top[b]});
  }
  return flank.size() >= 2 ? std::atan(-FitSlope(flank)) : 0.0;
}

// The grid of rings about the grains' centroid and sectors: each cell's highest grain top
// (-1 where empty), into s.cell_z_m. Returns the rings.
std::size_t FillCells(const std::vector<SettledGrain>& grains, const HeapSurfaceOptions& o,
                      HeapSurface& s) {
  double cx = 0.0;
  double cy = 0.0;
  for (const auto& g : grains) {
    cx += g.x;
    cy += g.y;
  }
  cx /= static_cast<double>(grains.size());
  cy /= static_cast<double>(grains.size());
  double r_outer = 0.0;
  for (const auto& g : grains) r_outer = std::max(r_outer, std::hypot(g.x - cx, g.y - cy));
  const auto rings = static_cast<std::size_t>(std::ceil(r_outer / o.ring_width_m)) + 1;
  const auto sectors = static_cast<std::size_t>(o.sectors);
  s.cell_z_m.assign(rings, std::vector<double>(sectors, -1.0));
  for (const auto& g : grains) {
    const double dx = g.x - cx;
    const double dy = g.y - cy;
    const auto b =
        std::min(rings - 1, static_cast<std::size_t>(std::hypot(dx, dy) / o.ring_width_m));
    const double phi = std::atan2(dy, dx) + std::numbers::pi;  // [0, 2 pi]
    const auto k = std::min(sectors - 1, static_cast<std::size_t>(phi / (2.0 * std::numbers::pi) *
                                                                  static_cast<double>(sectors)));
    s.cell_z_m[b][k] = std::max(s.cell_z_m[b][k], g.z + g.radius);
  }
  return rings;
}

// The flank fitted sector by sector over the fitted rings, and the spread of those angles.
void SectorSpread(HeapSurface& s, std::size_t sectors) {
  for (std::size_t k = 0; k < sectors; ++k) {
    std::vector<std::array<double, 2>> pts;
    for (int b : s.fitted_rings) {
      const double z = s.cell_z_m[static_cast<std::size_t>(b)][k];
      if (z >= 0.0) pts.push_back({s.ring_r_m[static_cast<std::size_t>(b)], z});
    }
    if (pts.size() >= 2) s.sector_angle_rad.push_back(std::atan(-FitSlope(pts)));
  }
  const auto m = static_cast<double>(s.sector_angle_rad.size());
  if (m >= 2) {
    double mean = 0.0;
    for (double a : s.sector_angle_rad) mean += a;
    mean /= m;
    double ss = 0.0;
    for (double a : s.sector_angle_rad) ss += (a - mean) * (a - mean);
    s.sector_sd_rad = std::sqrt(ss / (m - 1.0));
    s.standard_error_rad = s.sector_sd_rad / std::sqrt(m);
  }
}

}  // namespace

HeapSurface MeasureHeapSurface(const std::vector<SettledGrain>& grains,
                               const HeapSurfaceOptions& o) {
  if (!(o.ring_width_m > 0.0) || o.sectors < 1 || !(o.band_low >= 0.0) ||
      !(o.band_high > o.band_low) || o.band_high > 1.0) {
    throw std::invalid_argument(
        "heap surface: ring width > 0, sectors >= 1 and a band 0 <= low < high <= 1");
  }
  HeapSurface s;
  if (grains.empty()) return s;
  const std::size_t rings = FillCells(grains, o, s);
  const auto sectors = static_cast<std::size_t>(o.sectors);
  std::size_t peak = 0;
  for (std::size_t b = 0; b < rings; ++b) {
    s.ring_r_m.push_back((static_cast<double>(b) + 0.5) * o.ring_width_m);
    std::vector<double> filled;
    for (double z : s.cell_z_m[b]) {
      if (z >= 0.0) filled.push_back(z);
    }
    // A ring is sampled when at least half its sectors hold a particle; an emptier ring (the
    // apex's first ring, whose cells are smaller than a grain, or the scattered toe) has no
    // surface of its own.
    s.ring_z_m.push_back(2 * filled.size() >= sectors ? Median(filled) : -1.0);
    if (s.ring_z_m[b] > s.ring_z_m[peak]) peak = b;
  }
  s.height_m = std::max(0.0, s.ring_z_m[peak]);
  std::size_t foot = rings;
  for (std::size_t b = peak; b < rings; ++b) {
    if (s.ring_z_m[b] < o.foot_height_m) {
      foot = b;
      break;
    }
  }
  s.foot_radius_m = static_cast<double>(foot) * o.ring_width_m;
  s.ring_max_angle_rad = RingMaxAngle(s.cell_z_m, o.ring_width_m, o.foot_height_m);
  const double z_low = o.foot_height_m + o.band_low * (s.height_m - o.foot_height_m);
  const double z_high = o.foot_height_m + o.band_high * (s.height_m - o.foot_height_m);
  std::vector<std::array<double, 2>> flank;
  for (std::size_t b = peak; b < foot; ++b) {
    const double z = s.ring_z_m[b];
    if (z < z_low || z > z_high) continue;
    s.fitted_rings.push_back(static_cast<int>(b));
    flank.push_back({s.ring_r_m[b], z});
  }
  if (flank.size() < 2) return s;
  s.angle_rad = std::atan(-FitSlope(flank));
  SectorSpread(s, sectors);
  return s;
}

}  // namespace sampleline::dem
