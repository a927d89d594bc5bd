#include "dem/lab/lab_box.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "dem/lab/lab_tools.h"
#include "dem/lab/pour_inlet.h"

namespace sampleline::dem {

double LabBoxWallHeight(const plant::MaterialConfig& material, const std::vector<double>& diameters,
                        const std::vector<int>& sequence, double length_m, double depth_m) {
  double solid_m3 = 0.0;
  for (int c : sequence) {
    const double r = 0.5 * diameters[static_cast<std::size_t>(c)];
    solid_m3 += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  const double bulk_fraction =
      material.bulk_density_kg_per_m3 / material.particle_density_kg_per_m3;
  const double fill_estimate = solid_m3 / bulk_fraction / (length_m * depth_m);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  return 2.0 * fill_estimate + 4.0 * d_max;
}

LabBoxBed FillLabBox(ParticleWorld& world, const std::vector<int>& sequence,
                     const std::vector<double>& diameters, double length_m, double depth_m,
                     double wall_height_m, double dt, const LabBoxFill& fill, std::mt19937_64& rng,
                     const char* test) {
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const auto max_wait_steps = static_cast<std::int64_t>(std::ceil(fill.max_fill_wait_s / dt));
  const double per_step = dt / fill.fill_interval_s;
  LabBoxBed bed;
  std::int64_t waiting_since = 0;
  std::size_t poured = 0;
  double top = 0.0;
  while (poured < sequence.size()) {
    const auto due = std::min(
        sequence.size(),
        static_cast<std::size_t>(std::floor(static_cast<double>(bed.steps) * per_step)) + 1);
    while (poured < due) {
      const int c = sequence[poured];
      const double r = 0.5 * diameters[static_cast<std::size_t>(c)];
      InletShape rain;
      rain.kind = InletShape::Kind::kRectangle;
      rain.half_x_m = 0.5 * length_m;
      rain.half_y_m = 0.5 * depth_m;
      rain.z = top + 2.0 * d_max;
      const std::optional<btVector3> at = FirstFreePoint(
          world, InletCandidates(rain, r, kInletTriesPerStep, rng), r, kInletClearanceM);
      if (!at) break;  // no room this step: the rest of the due particles wait
      if (DeepestOverlap(world, *at, r) > 0.0) ++bed.overlapping_fills;
      PourParticle(world, c, static_cast<std::int64_t>(poured), static_cast<double>(at->x()),
                   static_cast<double>(at->y()), static_cast<double>(at->z()));
      bed.filled_mass_kg += world.particle(world.active().back()).mass_kg;
      ++poured;
      waiting_since = bed.steps;
    }
    if (bed.steps - waiting_since > max_wait_steps) {
      throw std::invalid_argument(std::string(test) + ": the rain found no room for " +
                                  std::to_string(fill.max_fill_wait_s) + " s (particle " +
                                  std::to_string(poured) + ")");
    }
    world.Step();
    ++bed.steps;
    if (bed.steps % 50 == 0) {
      top = RestingTop(world);
      if (top + 3.0 * d_max > wall_height_m) {
        throw std::invalid_argument(std::string(test) + ": the box overflows while filling");
      }
    }
  }
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(std::ceil(fill.settle_s / dt)); ++k) {
    world.Step();
    ++bed.steps;
  }
  bed.particles = static_cast<int>(world.active().size());
  for (int s : world.active()) {
    bed.highest_top_m = std::max(
        bed.highest_top_m, static_cast<double>(world.Position(s).z()) + world.particle(s).radius_m);
  }
  return bed;
}

int DrainUntilAtRest(ParticleWorld& world, const LabBoxFill& fill, double d_max, double dt,
                     std::int64_t& steps, bool& at_rest, const DrainTrace& trace) {
  const auto drain_steps = static_cast<std::int64_t>(std::ceil(fill.drain_max_s / dt));
  const auto trace_every = std::max<std::int64_t>(1, std::llround(0.1 / dt));
  int drained = 0;
  at_rest = false;
  for (std::int64_t k = 0; k < drain_steps; ++k) {
    world.Step();
    ++steps;
    for (int s : std::vector<int>(world.active())) {
      if (static_cast<double>(world.Position(s).z()) < -2.0 * d_max) {
        world.RemoveParticle(s);
        ++drained;
      }
    }
    if (trace && (k + 1) % trace_every == 0) trace(static_cast<double>(k + 1) * dt, drained);
    if (k > 100 && k % 25 == 0 && MaxSpeed(world) < fill.rest_speed_m_per_s) {
      at_rest = true;
      break;
    }
  }
  return drained;
}

Flank FitFlank(const std::vector<double>& surface, double bin_m) {
  Flank f;
  if (surface.empty()) return f;
  const std::size_t far_from = surface.size() - std::max<std::size_t>(1, surface.size() / 3);
  std::vector<double> far(surface.begin() + static_cast<std::ptrdiff_t>(far_from), surface.end());
  std::nth_element(far.begin(), far.begin() + static_cast<std::ptrdiff_t>(far.size() / 2),
                   far.end());
  f.level_m = far[far.size() / 2];
  std::vector<std::array<double, 2>> pts;
  std::size_t last = 0;
  for (std::size_t b = 0; b < surface.size(); ++b) {
    const double z = surface[b];
    if (z < 0.15 * f.level_m || z > 0.85 * f.level_m) continue;
    pts.push_back({(static_cast<double>(b) + 0.5) * bin_m, z});
    last = b;
  }
  f.bins = static_cast<int>(pts.size());
  f.angle_rad = f.bins >= 2 ? std::atan(FitSlope(pts)) : 0.0;
  f.bounded_by_wall = f.bins >= 2 && last >= far_from;
  return f;
}

double BedLevel(const ParticleWorld& world, double length_m, double bin_m) {
  const auto bins = static_cast<std::size_t>(std::floor(length_m / bin_m + 1e-9));
  std::vector<double> surface(bins, 0.0);
  for (int s : world.active()) {
    const double x = static_cast<double>(world.Position(s).x()) + 0.5 * length_m;
    if (x < 0.0) continue;
    const auto b = static_cast<std::size_t>(x / bin_m);
    if (b >= bins) continue;
    surface[b] = std::max(surface[b],
                          static_cast<double>(world.Position(s).z()) + world.particle(s).radius_m);
  }
  if (surface.empty()) return 0.0;
  std::nth_element(surface.begin(), surface.begin() + static_cast<std::ptrdiff_t>(bins / 2),
                   surface.end());
  return surface[bins / 2];
}

double LabBoxBin(const plant::MaterialConfig& material, int count) {
  const std::vector<double> diameters = ClassDiameters(material);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  return 0.5 * std::max(CountMedianDiameter(material, count), 0.5 * d_max);
}

}  // namespace sampleline::dem
