#include "dem/lab/box_flow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"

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
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<double> diameters = ClassDiameters(material);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const std::vector<int> sequence = PouredClassSequence(material, count, seed);
  const double wall_height =
      LabBoxWallHeight(material, diameters, sequence, o.box_length_m, o.box_depth_m);
  LabWorld lab(config, diameters, material.particle_density_kg_per_m3, config.threads);
  ParticleWorld& world = lab.world;
  const int gate = AddBox(world, o, wall_height);
  std::mt19937_64 rng(seed ^ 0x8cb92ba72f3d8dd7ULL);
  const double dt = config.time_step_s;
  const LabBoxBed bed = FillLabBox(world, sequence, diameters, o.box_length_m, o.box_depth_m,
                                   wall_height, dt, o.fill, rng, "box-flow test");
  BoxFlowResult out;
  out.particles = bed.particles;
  const double bin = LabBoxBin(material, count);
  out.fill_height_m = BedLevel(world, o.box_length_m, bin);
  out.overlapping_fills = bed.overlapping_fills;
  out.filled_mass_kg = bed.filled_mass_kg;
  std::int64_t step = bed.steps;
  // Open the gate: it leaves outwards, away from the bed, within one step (lifted or lowered
  // it would slide along the bed's face at the step's speed and drag it).
  btTransform away = IdentityPose();
  away.setOrigin(btVector3(static_cast<btScalar>(10.0 * wall_height), 0, 0));
  world.SetWallTarget(gate, away, btVector3(0, 0, 0), btVector3(0, 0, 0));
  DrainTrace drain_trace;
  if (trace) {
    drain_trace = [&](double drain_s, int drained) {
      const std::vector<double> surface = Surface(world, o, bin);
      trace(drain_s, drained, surface, FitFlank(surface, bin));
    };
  }
  out.flowed_out = DrainUntilAtRest(world, o.fill, d_max, dt, step, out.at_rest, drain_trace);
  out.slope = FitFlank(Surface(world, o, bin), bin);
  out.simulated_s = static_cast<double>(step) * dt;
  out.particle_steps = world.stats().particle_steps;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sampleline::dem
