#include "dem/lab/draw_down.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"

namespace sampleline::dem {
namespace {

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

// Flanks: from each slot edge outwards, the highest particle top per bin, and each side's
// angle fitted against the level its shoulder still stands at (lab_box.h FitFlank).
void MeasureFlanks(const ParticleWorld& world, const DrawDownOptions& o, double bin,
                   DrawDownResult& out) {
  const double hx = 0.5 * o.box_length_m;
  const double hs = 0.5 * o.slot_width_m;
  // Whole bins only: a part-bin at the wall would read empty, as a flank the wall ends.
  const auto bins = static_cast<std::size_t>(std::floor((hx - hs) / bin + 1e-9));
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
  const Flank l = FitFlank(left, bin);
  const Flank r = FitFlank(right, bin);
  out.left_angle_rad = l.angle_rad;
  out.left_bins = l.bins;
  out.left_bounded = l.bounded_by_wall;
  out.right_angle_rad = r.angle_rad;
  out.right_bins = r.bins;
  out.right_bounded = r.bounded_by_wall;
}

}  // namespace

DrawDownOptions DrawDownBoxFor(const plant::MaterialConfig& material) {
  const std::vector<double> diameters = ClassDiameters(material);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  DrawDownOptions o;
  o.slot_width_m = 6.0 * d_max;
  o.box_length_m = o.slot_width_m + 2.0 * 6.0 * d_max;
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
  const std::vector<int> sequence = PouredClassSequence(material, count, seed);
  const double wall_height =
      LabBoxWallHeight(material, diameters, sequence, o.box_length_m, o.box_depth_m);
  LabWorld lab(config, diameters, material.particle_density_kg_per_m3, config.threads);
  ParticleWorld& world = lab.world;
  const int plug = AddBox(world, o, wall_height);
  std::mt19937_64 rng(seed ^ 0xd1b54a32d192ed03ULL);
  const double dt = config.time_step_s;
  const LabBoxBed bed = FillLabBox(world, sequence, diameters, o.box_length_m, o.box_depth_m,
                                   wall_height, dt, o.fill, rng, "draw-down test");
  DrawDownResult out;
  out.particles = bed.particles;
  const double bin = LabBoxBin(material, count);
  out.fill_height_m = BedLevel(world, o.box_length_m, bin);
  out.overlapping_fills = bed.overlapping_fills;
  out.filled_mass_kg = bed.filled_mass_kg;
  std::int64_t step = bed.steps;
  // Open the slot: the plug drops out of the way within one step.
  btTransform away = IdentityPose();
  away.setOrigin(btVector3(0, 0, static_cast<btScalar>(-10.0 * wall_height)));
  world.SetWallTarget(plug, away, btVector3(0, 0, 0), btVector3(0, 0, 0));
  out.drained = DrainUntilAtRest(world, o.fill, d_max, dt, step, out.at_rest);
  MeasureFlanks(world, o, bin, out);
  out.angle_rad = 0.5 * (out.left_angle_rad + out.right_angle_rad);
  out.simulated_s = static_cast<double>(step) * dt;
  out.particle_steps = world.stats().particle_steps;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sampleline::dem
