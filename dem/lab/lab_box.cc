#include "dem/lab/lab_box.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"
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
  const std::size_t n = surface.size();
  const std::size_t far_from = n - std::max<std::size_t>(1, n / 3);
  std::vector<double> far(surface.begin() + static_cast<std::ptrdiff_t>(far_from), surface.end());
  std::nth_element(far.begin(), far.begin() + static_cast<std::ptrdiff_t>(far.size() / 2),
                   far.end());
  f.level_m = far[far.size() / 2];
  std::vector<double> envelope(surface);
  for (std::size_t b = n - 1; b-- > 0;) envelope[b] = std::min(envelope[b], envelope[b + 1]);
  const double rim = 0.85 * f.level_m;
  std::size_t b = 0;
  while (b < n && envelope[b] < rim) ++b;
  f.bins = static_cast<int>(b);
  if (b >= far_from) {
    f.bounded_by_wall = true;
    f.rim_m = static_cast<double>(far_from) * bin_m;
  } else if (b == 0) {
    f.rim_m = 0.5 * bin_m;
  } else {
    const double lo = envelope[b - 1];
    const double hi = envelope[b];
    f.rim_m = (static_cast<double>(b) - 0.5 + (rim - lo) / (hi - lo)) * bin_m;
  }
  f.angle_rad = std::atan2(rim, f.rim_m);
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

int RunLabBox(const DemConfig& config, const plant::MaterialConfig& material, int count,
              std::uint64_t seed, const LabBoxProcedure& procedure, LabBoxRunStats& stats) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<double> diameters = ClassDiameters(material);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const std::vector<int> sequence = PouredClassSequence(material, count, seed);
  const double wall_height = LabBoxWallHeight(material, diameters, sequence, procedure.box_length_m,
                                              procedure.box_depth_m);
  LabWorld lab(config, diameters, material.particle_density_kg_per_m3, config.threads);
  ParticleWorld& world = lab.world;
  const int opening = procedure.add_walls(world, wall_height);
  std::mt19937_64 rng(seed ^ procedure.fill_salt);
  const double dt = config.time_step_s;
  const LabBoxBed bed =
      FillLabBox(world, sequence, diameters, procedure.box_length_m, procedure.box_depth_m,
                 wall_height, dt, procedure.fill, rng, procedure.test);
  stats.particles = bed.particles;
  const double bin = LabBoxBin(material, count);
  stats.fill_height_m = BedLevel(world, procedure.box_length_m, bin);
  stats.overlapping_fills = bed.overlapping_fills;
  stats.filled_mass_kg = bed.filled_mass_kg;
  std::int64_t step = bed.steps;
  btTransform away = IdentityPose();
  const std::array<double, 3>& offset = procedure.opened_offset_per_wall_height;
  away.setOrigin(btVector3(static_cast<btScalar>(offset[0] * wall_height),
                           static_cast<btScalar>(offset[1] * wall_height),
                           static_cast<btScalar>(offset[2] * wall_height)));
  world.SetWallTarget(opening, away, btVector3(0, 0, 0), btVector3(0, 0, 0));
  const DrainTrace trace = procedure.trace ? procedure.trace(world, bin) : DrainTrace{};
  const int drained =
      DrainUntilAtRest(world, procedure.fill, d_max, dt, step, stats.at_rest, trace);
  procedure.measure(world, bin, d_max);
  stats.simulated_s = static_cast<double>(step) * dt;
  stats.particle_steps = world.stats().particle_steps;
  stats.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return drained;
}

}  // namespace sampleline::dem
