#include "dem/lab/draw_down.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"
#include "dem/lab/pour_inlet.h"

namespace sampleline::dem {
namespace {

// Flank on one side: the surface (highest particle top per bin) against the distance from
// the slot edge, fitted where the surface is between 15 % and 85 % of the fill height.
// Returns the angle and the number of bins fitted (under 2: no flank, angle 0).
std::pair<double, int> FlankAngle(const std::vector<double>& surface, double bin,
                                  double fill_height) {
  std::vector<std::array<double, 2>> pts;
  for (std::size_t b = 0; b < surface.size(); ++b) {
    const double z = surface[b];
    if (z < 0.15 * fill_height || z > 0.85 * fill_height) continue;
    pts.push_back({(static_cast<double>(b) + 0.5) * bin, z});
  }
  const int n = static_cast<int>(pts.size());
  return {n >= 2 ? std::atan(FitSlope(pts)) : 0.0, n};
}

// The walls' height: twice the height the poured sequence fills at the ore's bulk density
// (the lab's loose fill), plus 4 d_max.
double WallHeight(const plant::MaterialConfig& material, const std::vector<double>& diameters,
                  const std::vector<int>& sequence, const DrawDownOptions& o, double d_max) {
  double solid_m3 = 0.0;
  for (int c : sequence) {
    const double r = 0.5 * diameters[static_cast<std::size_t>(c)];
    solid_m3 += 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
  }
  const double bulk_fraction =
      material.bulk_density_kg_per_m3 / material.particle_density_kg_per_m3;
  const double fill_estimate = solid_m3 / bulk_fraction / (o.box_length_m * o.box_depth_m);
  return 2.0 * fill_estimate + 4.0 * d_max;
}

// The box: its floor in three parts (the middle one the movable plug over the slot) and
// its four walls. Returns the plug's wall.
int AddBox(ParticleWorld& world, const DrawDownOptions& o, double wall_height) {
  const double hx = 0.5 * o.box_length_m;
  const double hy = 0.5 * o.box_depth_m;
  const double hs = 0.5 * o.slot_width_m;
  const double t = 0.01;  // wall thickness
  world.AddWall(Box(-hx, -hs, -hy, hy, -t, 0.0), SurfaceKind::kSampler, IdentityPose(), false);
  world.AddWall(Box(hs, hx, -hy, hy, -t, 0.0), SurfaceKind::kSampler, IdentityPose(), false);
  const int plug =
      world.AddWall(Box(-hs, hs, -hy, hy, -t, 0.0), SurfaceKind::kSampler, IdentityPose(), true);
  world.AddWall(Box(-hx - t, -hx, -hy - t, hy + t, -t, wall_height), SurfaceKind::kSampler,
                IdentityPose(), false);
  world.AddWall(Box(hx, hx + t, -hy - t, hy + t, -t, wall_height), SurfaceKind::kSampler,
                IdentityPose(), false);
  world.AddWall(Box(-hx, hx, -hy - t, -hy, -t, wall_height), SurfaceKind::kSampler, IdentityPose(),
                false);
  world.AddWall(Box(-hx, hx, hy, hy + t, -t, wall_height), SurfaceKind::kSampler, IdentityPose(),
                false);
  return plug;
}

// Fill: particles rain in over the whole box from above the growing bed, so the bed is
// level (as a lab box filled by a spreading pour) and the pour adds no heap of its own.
// Each enters only where it overlaps nothing (pour_inlet.h); several per step when due.
// Returns the steps taken.
std::int64_t Fill(ParticleWorld& world, const std::vector<int>& sequence,
                  const std::vector<double>& diameters, const DrawDownOptions& o, double d_max,
                  double wall_height, double dt, std::mt19937_64& rng, DrawDownResult& out) {
  const double hx = 0.5 * o.box_length_m;
  const double hy = 0.5 * o.box_depth_m;
  const auto max_wait_steps = static_cast<std::int64_t>(std::ceil(o.max_fill_wait_s / dt));
  const double per_step = dt / o.fill_interval_s;
  std::int64_t step = 0;
  std::int64_t waiting_since = 0;
  std::size_t poured = 0;
  double top = 0.0;
  while (poured < sequence.size()) {
    const auto due =
        std::min(sequence.size(),
                 static_cast<std::size_t>(std::floor(static_cast<double>(step) * per_step)) + 1);
    while (poured < due) {
      const int c = sequence[poured];
      const double r = 0.5 * diameters[static_cast<std::size_t>(c)];
      InletShape rain;
      rain.kind = InletShape::Kind::kRectangle;
      rain.half_x_m = hx;
      rain.half_y_m = hy;
      rain.z = top + 2.0 * d_max;
      const std::optional<btVector3> at = FirstFreePoint(
          world, InletCandidates(rain, r, kInletTriesPerStep, rng), r, kInletClearanceM);
      if (!at) break;  // no room this step: the rest of the due particles wait
      if (DeepestOverlap(world, *at, r) > 0.0) ++out.overlapping_fills;
      PourParticle(world, c, static_cast<std::int64_t>(poured), static_cast<double>(at->x()),
                   static_cast<double>(at->y()), static_cast<double>(at->z()));
      out.filled_mass_kg += world.particle(world.active().back()).mass_kg;
      ++poured;
      waiting_since = step;
    }
    if (step - waiting_since > max_wait_steps) {
      throw std::invalid_argument("draw-down test: the rain found no room for " +
                                  std::to_string(o.max_fill_wait_s) + " s (particle " +
                                  std::to_string(poured) + ")");
    }
    world.Step();
    ++step;
    if (step % 50 == 0) {
      top = RestingTop(world);
      if (top + 3.0 * d_max > wall_height) {
        throw std::invalid_argument("draw-down test: the box overflows while filling");
      }
    }
  }
  return step;
}

// Flanks: from each slot edge outwards, the highest particle top per bin, and each side's
// angle fitted against the fill height.
void MeasureFlanks(const ParticleWorld& world, const DrawDownOptions& o, double bin, double fill,
                   DrawDownResult& out) {
  const double hx = 0.5 * o.box_length_m;
  const double hs = 0.5 * o.slot_width_m;
  const auto bins = static_cast<std::size_t>(std::ceil((hx - hs) / bin));
  std::vector<double> left(bins, -1.0);
  std::vector<double> right(bins, -1.0);
  for (int s : world.active()) {
    const btVector3 p = world.Position(s);
    const double z = static_cast<double>(p.z()) + world.particle(s).radius_m;
    const double x = static_cast<double>(p.x());
    if (z < 0.0) continue;
    if (x <= -hs) {
      const auto b = static_cast<std::size_t>((-hs - x) / bin);
      if (b < bins) left[b] = std::max(left[b], z);
    } else if (x >= hs) {
      const auto b = static_cast<std::size_t>((x - hs) / bin);
      if (b < bins) right[b] = std::max(right[b], z);
    }
  }
  std::tie(out.left_angle_rad, out.left_bins) = FlankAngle(left, bin, fill);
  std::tie(out.right_angle_rad, out.right_bins) = FlankAngle(right, bin, fill);
}

}  // namespace

DrawDownOptions DrawDownBoxFor(const plant::MaterialConfig& material) {
  const std::vector<double> diameters = ClassDiameters(material);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  DrawDownOptions o;
  o.slot_width_m = 6.0 * d_max;
  o.box_length_m = o.slot_width_m + 2.0 * 3.0 * d_max;
  o.box_depth_m = 2.0 * d_max;
  return o;
}

DrawDownResult RunDrawDownTest(const DemConfig& config, const plant::MaterialConfig& material,
                               int count, std::uint64_t seed, const DrawDownOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!(o.slot_width_m > 0.0 && o.slot_width_m < o.box_length_m)) {
    throw std::invalid_argument("draw-down test: the slot must be narrower than the box");
  }
  const std::vector<double> diameters = ClassDiameters(material);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const double d_med = CountMedianDiameter(material, count);
  const std::vector<int> sequence = PouredClassSequence(material, count, seed);
  const double wall_height = WallHeight(material, diameters, sequence, o, d_max);
  LabWorld lab(config, diameters, material.particle_density_kg_per_m3, config.threads);
  ParticleWorld& world = lab.world;
  const int plug = AddBox(world, o, wall_height);
  std::mt19937_64 rng(seed ^ 0xd1b54a32d192ed03ULL);
  const double dt = config.time_step_s;
  DrawDownResult out;
  std::int64_t step = Fill(world, sequence, diameters, o, d_max, wall_height, dt, rng, out);
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(std::ceil(o.settle_s / dt)); ++k) {
    world.Step();
    ++step;
  }
  out.particles = static_cast<int>(world.active().size());
  double fill = 0.0;
  for (int s : world.active()) {
    fill = std::max(fill, static_cast<double>(world.Position(s).z()) + world.particle(s).radius_m);
  }
  out.fill_height_m = fill;
  // Open the slot: the plug drops out of the way within one step.
  btTransform away = IdentityPose();
  away.setOrigin(btVector3(0, 0, static_cast<btScalar>(-10.0 * wall_height)));
  world.SetWallTarget(plug, away, btVector3(0, 0, 0), btVector3(0, 0, 0));
  const auto drain_steps = static_cast<std::int64_t>(std::ceil(o.drain_max_s / dt));
  for (std::int64_t k = 0; k < drain_steps; ++k) {
    world.Step();
    ++step;
    for (int s : std::vector<int>(world.active())) {
      if (static_cast<double>(world.Position(s).z()) < -2.0 * d_max) {
        world.RemoveParticle(s);
        ++out.drained;
      }
    }
    if (k > 100 && k % 25 == 0 && MaxSpeed(world) < o.rest_speed_m_per_s) break;
  }
  const double bin = 0.5 * std::max(d_med, 0.5 * d_max);
  MeasureFlanks(world, o, bin, fill, out);
  out.angle_rad = 0.5 * (out.left_angle_rad + out.right_angle_rad);
  out.simulated_s = static_cast<double>(step) * dt;
  out.particle_steps = world.stats().particle_steps;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sampleline::dem
