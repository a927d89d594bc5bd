#include "dem/lab/draw_down.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/lab/lab_tools.h"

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
void MeasureFlanks(const ParticleWorld& world, const DrawDownOptions& o, double bin, double d_max,
                   DrawDownResult& out) {
  const double hx = 0.5 * o.box_length_m;
  const double hs = 0.5 * o.slot_width_m;
  // Whole bins only: a part-bin at the wall would read empty, as a flank the wall ends.
  const auto bins = static_cast<std::size_t>(std::floor((hx - hs) / bin + 1e-9));
  std::vector<double> left(bins, -1.0);
  std::vector<double> right(bins, -1.0);
  // Over the slot, a top size in from its edges: a sphere leaning on an edge is no arch.
  const double interior = std::max(hs - d_max, 0.5 * hs);
  for (int s : world.active()) {
    const btVector3 p = world.Position(s);
    const double z = static_cast<double>(p.z()) + world.particle(s).radius_m;
    const double x = static_cast<double>(p.x());
    if (z < 0.0) continue;
    if (std::fabs(x) < interior && static_cast<double>(p.z()) > 0.0) ++out.over_slot;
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
  if (!(o.slot_width_m > 0.0 && o.slot_width_m < o.box_length_m)) {
    throw std::invalid_argument("draw-down test: the slot must be narrower than the box");
  }
  DrawDownResult out;
  LabBoxProcedure procedure;
  procedure.test = "draw-down test";
  procedure.fill_salt = 0xd1b54a32d192ed03ULL;
  procedure.box_length_m = o.box_length_m;
  procedure.box_depth_m = o.box_depth_m;
  procedure.fill = o.fill;
  procedure.add_walls = [&o](ParticleWorld& world, double wall_height) {
    return AddBox(world, o, wall_height);
  };
  // Open the slot: the plug drops out of the way within one step.
  procedure.opened_offset_per_wall_height = {0.0, 0.0, -10.0};
  procedure.measure = [&o, &out](const ParticleWorld& world, double bin, double d_max) {
    MeasureFlanks(world, o, bin, d_max, out);
    out.angle_rad = 0.5 * (out.left_angle_rad + out.right_angle_rad);
  };
  out.drained = RunLabBox(config, material, count, seed, procedure, out);
  return out;
}

}  // namespace sampleline::dem
