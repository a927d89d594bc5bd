#include "dem/lab/box_flow.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dem/lab/lab_tools.h"

namespace sampleline::dem {
namespace {

// The box: floor, back wall (x = -L/2), the two side walls, and the gate (x = +L/2), whose
// wall is returned. The floor ends at the gate: what passes it falls away.
int AddBox(ParticleWorld& world, const BoxFlowOptions& o, double wall_height) {
  const double hx = 0.5 * o.box_length_m;
  const double hy = 0.5 * o.box_depth_m;
  const double t = 0.01;  // wall thickness
  world.AddWall(Box(-hx, hx, -hy, hy, -t, 0.0), SurfaceKind::kSampler, IdentityPose(), false);
  world.AddWall(Box(-hx - t, -hx, -hy - t, hy + t, -t, wall_height), SurfaceKind::kSampler,
                IdentityPose(), false);
  world.AddWall(Box(-hx, hx, -hy - t, -hy, -t, wall_height), SurfaceKind::kSampler, IdentityPose(),
                false);
  world.AddWall(Box(-hx, hx, hy, hy + t, -t, wall_height), SurfaceKind::kSampler, IdentityPose(),
                false);
  return world.AddWall(Box(hx, hx + t, -hy - t, hy + t, -t, wall_height), SurfaceKind::kSampler,
                       IdentityPose(), true);
}

// The surface: from the gate inwards, the highest particle top per bin.
std::vector<double> Surface(const ParticleWorld& world, const BoxFlowOptions& o, double bin) {
  const double hx = 0.5 * o.box_length_m;
  const auto bins = static_cast<std::size_t>(std::floor(o.box_length_m / bin + 1e-9));
  std::vector<double> surface(bins, -1.0);
  for (int s : world.active()) {
    const btVector3 p = world.Position(s);
    const double z = static_cast<double>(p.z()) + world.particle(s).radius_m;
    const double from_gate = hx - static_cast<double>(p.x());
    if (z < 0.0 || from_gate < 0.0) continue;
    const auto b = static_cast<std::size_t>(from_gate / bin);
    if (b < bins) surface[b] = std::max(surface[b], z);
  }
  return surface;
}

}  // namespace

BoxFlowOptions BoxFlowBoxFor(const plant::MaterialConfig& material) {
  const std::vector<double> diameters = ClassDiameters(material);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  BoxFlowOptions o;
  o.box_length_m = 6.0 * d_max;
  o.box_depth_m = 2.0 * d_max;
  return o;
}

BoxFlowResult RunBoxFlowTest(const DemConfig& config, const plant::MaterialConfig& material,
                             int count, std::uint64_t seed, const BoxFlowOptions& o,
                             const BoxFlowTrace& trace) {
  BoxFlowResult out;
  LabBoxProcedure procedure;
  procedure.test = "box-flow test";
  procedure.fill_salt = 0x8cb92ba72f3d8dd7ULL;
  procedure.box_length_m = o.box_length_m;
  procedure.box_depth_m = o.box_depth_m;
  procedure.fill = o.fill;
  procedure.add_walls = [&o](ParticleWorld& world, double wall_height) {
    return AddBox(world, o, wall_height);
  };
  // Open the gate: it leaves outwards, away from the bed, within one step (lifted or lowered
  // it would slide along the bed's face at the step's speed and drag it).
  procedure.opened_offset_per_wall_height = {10.0, 0.0, 0.0};
  if (trace) {
    procedure.trace = [&o, &trace](const ParticleWorld& world, double bin) -> DrainTrace {
      return [&world, &o, &trace, bin](double drain_s, int drained) {
        const std::vector<double> surface = Surface(world, o, bin);
        trace(drain_s, drained, surface, FitFlank(surface, bin));
      };
    };
  }
  procedure.measure = [&o, &out](const ParticleWorld& world, double bin, double /*d_max*/) {
    out.slope = FitFlank(Surface(world, o, bin), bin);
  };
  out.flowed_out = RunLabBox(config, material, count, seed, procedure, out);
  return out;
}

}  // namespace sampleline::dem
