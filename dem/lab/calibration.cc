#include "dem/lab/calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "dem/contact_laws.h"
#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"
#include "dem/lab/pour_inlet.h"

namespace sampleline::dem {

DropTestResult RunDropTest(const DemConfig& config, double diameter_m, double density_kg_per_m3,
                           double height_m) {
  LabWorld lab(config, {diameter_m}, density_kg_per_m3, 1);
  ParticleWorld& world = lab.world;
  world.AddWall(Box(-0.1, 0.1, -0.1, 0.1, -0.02, 0.0), SurfaceKind::kSampler, IdentityPose(),
                false);
  const double r = 0.5 * diameter_m;
  const int slot = world.AddParticle(0, 0, btVector3(0, 0, static_cast<btScalar>(r + height_m)),
                                     btVector3(0, 0, 0));
  DropTestResult out;
  double last_vz = 0.0;
  const auto max_steps = static_cast<int>(std::ceil(2.0 / config.time_step_s));
  for (int i = 0; i < max_steps; ++i) {
    world.Step();
    const auto vz = static_cast<double>(world.Velocity(slot).z());
    if (out.impact_speed_m_per_s == 0.0 && last_vz < 0.0 && vz > last_vz + 1e-3) {
      out.impact_speed_m_per_s = -last_vz;  // the last free-fall step before the contact
    }
    if (out.impact_speed_m_per_s > 0.0) {
      // A soft contact spreads the rebound over a few steps: take the top speed while the
      // sphere leaves the plate (before gravity turns it back).
      if (vz > out.rebound_speed_m_per_s) {
        out.rebound_speed_m_per_s = vz;
      } else if (vz < out.rebound_speed_m_per_s && out.rebound_speed_m_per_s > 0.0) {
        break;
      }
    }
    last_vz = vz;
  }
  out.restitution =
      out.impact_speed_m_per_s > 0.0 ? out.rebound_speed_m_per_s / out.impact_speed_m_per_s : 0.0;
  return out;
}

HeapTestResult RunHeapTest(const DemConfig& config, const plant::MaterialConfig& material,
                           int count, std::uint64_t seed, const HeapOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<double> diameters = ClassDiameters(material);
  LabWorld lab(config, diameters, material.particle_density_kg_per_m3, config.threads);
  ParticleWorld& world = lab.world;
  world.AddWall(Box(-0.5, 0.5, -0.5, 0.5, -0.02, 0.0), SurfaceKind::kBelt, IdentityPose(), false);
  const std::vector<int> sequence = PouredClassSequence(material, count, seed);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const double dt = config.time_step_s;
  const auto interval = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::llround(options.pour_interval_s / dt)));
  const auto settle_steps = static_cast<std::int64_t>(std::ceil(options.settle_max_s / dt));
  const auto max_wait_steps = static_cast<std::int64_t>(std::ceil(options.max_inlet_wait_s / dt));
  HeapTestResult out;
  double top = 0.0;
  std::size_t poured = 0;
  std::int64_t step = 0;
  std::int64_t next_entry = 0;  // the step the next particle is due at the inlet
  std::int64_t settle_left = settle_steps;
  while (settle_left > 0) {
    if (poured < sequence.size() && step >= next_entry) {
      // The inlet: a disk 1.5 top sizes across, 3 top sizes above the heap's resting top.
      // The particle enters where it overlaps nothing (pour_inlet.h), else it waits.
      const int c = sequence[poured];
      const double r_new = 0.5 * diameters[static_cast<std::size_t>(c)];
      InletShape inlet;
      inlet.radius_m = 0.75 * d_max;
      inlet.z = top + 3.0 * d_max;
      const std::optional<btVector3> at = FirstFreePoint(
          world, InletCandidates(inlet, r_new, kInletTriesPerStep, rng), r_new, kInletClearanceM);
      if (at) {
        // Counted independently of the inlet's check, over every particle in the world.
        const double overlap = DeepestOverlap(world, *at, r_new);
        if (overlap > 0.0) ++out.overlapping_pours;
        out.deepest_pour_overlap_m = std::max(out.deepest_pour_overlap_m, overlap);
        out.pour_wait_steps += step - next_entry;
        PourParticle(world, c, static_cast<std::int64_t>(poured), static_cast<double>(at->x()),
                     static_cast<double>(at->y()), static_cast<double>(at->z()));
        out.poured_mass_kg += world.particle(world.active().back()).mass_kg;
        ++poured;
        next_entry = step + interval;
        out.pour_s = static_cast<double>(step) * dt;
      } else if (step - next_entry > max_wait_steps) {
        throw std::runtime_error("heap test: the inlet stayed blocked for " +
                                 std::to_string(options.max_inlet_wait_s) + " s (particle " +
                                 std::to_string(poured) + " of " + std::to_string(sequence.size()) +
                                 ")");
      }
    }
    world.Step();
    ++step;
    if (step % 50 == 0) top = RestingTop(world);
    if (poured == sequence.size()) {
      --settle_left;
      if (step % 25 == 0 && MaxSpeed(world) < options.rest_speed_m_per_s) break;
    }
  }
  for (int s : world.active()) {
    const btVector3 x = world.Position(s);
    out.grains.push_back({static_cast<double>(x.x()), static_cast<double>(x.y()),
                          static_cast<double>(x.z()), world.particle(s).radius_m});
  }
  out.particles = static_cast<int>(world.active().size());
  MeasureHeap(out, HeapSurfaceOptionsFor(material, count));
  out.simulated_s = static_cast<double>(step) * dt;
  out.particle_steps = world.stats().particle_steps;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

HeapSurfaceOptions HeapSurfaceOptionsFor(const plant::MaterialConfig& material, int count) {
  const std::vector<double> diameters = ClassDiameters(material);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const double d_med = CountMedianDiameter(material, count);
  // Rings half a diameter wide (half the mean of the median and the top size when mixed):
  // a ring wider than the grains would see the surface's roughness, narrower ones hold no
  // particle on top.
  HeapSurfaceOptions o;
  o.ring_width_m = 0.5 * std::max(d_med, 0.5 * d_max);
  o.foot_height_m = 2.0 * d_med;
  return o;
}

void MeasureHeap(HeapTestResult& heap, const HeapSurfaceOptions& options) {
  heap.surface = MeasureHeapSurface(heap.grains, options);
  heap.radius_m = heap.surface.foot_radius_m;
  heap.height_m = heap.surface.height_m;
  heap.angle_rad = heap.surface.angle_rad;
}

double LabTimeStep(const DemConfig& config, const plant::MaterialConfig& material) {
  const auto law = MakeContactLaw(config);
  if (!law->soft()) return kLabTimeStepS;
  const ContactTable table(*law, ClassDiameters(material), material.particle_density_kg_per_m3);
  return std::min(kLabTimeStepS, table.max_time_step_s());
}

PairTable MappedPairs(const DemConfig& config, const plant::MaterialConfig& material) {
  const std::unique_ptr<const ContactLaw> law = MakeContactLaw(config);
  const std::vector<double> diameters = ClassDiameters(material);
  const ContactTable table(*law, diameters, material.particle_density_kg_per_m3);
  PairTable out;
  const auto mm = [](double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f mm", d * 1e3);
    return std::string(buf);
  };
  // A soft law's parameters depend on the overlap: shown at 1 um, a resting contact's order.
  const double gap = law->depends_on_overlap() ? -1e-6 : 0.0;
  for (std::size_t j = 0; j < diameters.size(); ++j) {
    const int c = static_cast<int>(j);
    const std::string d = mm(diameters[j]);
    out.names.push_back("particle-particle, " + d);
    out.params.push_back(table.Params(c, c, gap));
    out.names.push_back("particle-sampler, " + d);
    out.params.push_back(table.Params(c, table.sampler_index(), gap));
    out.names.push_back("particle-belt, " + d);
    out.params.push_back(table.Params(c, table.belt_index(), gap));
  }
  return out;
}

}  // namespace sampleline::dem
