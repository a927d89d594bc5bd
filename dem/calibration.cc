#include "dem/calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <sstream>

#include "dem/impulse_contact_law.h"
#include "dem/lab_world.h"
#include "dem/task_scheduler.h"

namespace sampleline::dem {
namespace {

// A flat slab, top face at z = 0.
std::vector<btVector3> Slab(double half_x_m, double half_y_m, double thickness_m) {
  std::vector<btVector3> pts;
  for (double x : {-half_x_m, half_x_m}) {
    for (double y : {-half_y_m, half_y_m}) {
      for (double z : {-thickness_m, 0.0}) {
        pts.emplace_back(static_cast<btScalar>(x), static_cast<btScalar>(y),
                         static_cast<btScalar>(z));
      }
    }
  }
  return pts;
}

btTransform Identity() {
  btTransform t;
  t.setIdentity();
  return t;
}

}  // namespace

DropTestResult RunDropTest(const DemConfig& config, double diameter_m, double density_kg_per_m3,
                           double height_m) {
  LabWorld lab(config, {diameter_m}, density_kg_per_m3, 1);
  ParticleWorld& world = lab.world;
  world.AddWall(Slab(0.1, 0.1, 0.02), SurfaceKind::kSampler, Identity(), false);
  const double r = 0.5 * diameter_m;
  const int slot = world.AddParticle(
      0, 0.0, 0, btVector3(0, 0, static_cast<btScalar>(r + height_m)), btVector3(0, 0, 0));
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

HeapTestResult RunHeapTest(const DemConfig& config, double diameter_m, double density_kg_per_m3,
                           int count, std::uint64_t seed) {
  const auto wall_start = std::chrono::steady_clock::now();
  LabWorld lab(config, {diameter_m}, density_kg_per_m3, config.threads);
  ParticleWorld& world = lab.world;
  world.AddWall(Slab(0.5, 0.5, 0.02), SurfaceKind::kBelt, Identity(), false);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double d = diameter_m;
  const double dt = config.time_step_s;
  // Pour slowly (a particle every 2 ms) from 3 diameters above the heap top, so the heap
  // builds by avalanches like a lab pour rather than by impacts.
  const auto interval = static_cast<int>(std::ceil(0.002 / dt));
  double top = 0.0;
  int poured = 0;
  int step = 0;
  const int settle = static_cast<int>(std::ceil(0.5 / dt));
  int settle_left = settle;
  while (settle_left > 0) {
    if (poured < count && step % interval == 0) {
      const double rho = 0.75 * d * std::sqrt(unit(rng));
      const double phi = 2.0 * std::numbers::pi * unit(rng);
      world.AddParticle(0, 0.0, poured,
                        btVector3(static_cast<btScalar>(rho * std::cos(phi)),
                                  static_cast<btScalar>(rho * std::sin(phi)),
                                  static_cast<btScalar>(top + 3.0 * d)),
                        btVector3(0, 0, -0.3f));
      ++poured;
    }
    world.Step();
    ++step;
    if (step % 50 == 0) {
      top = 0.0;
      for (int s : world.active()) {
        if (world.Velocity(s).length() < 0.05f) {
          top = std::max(top, static_cast<double>(world.Position(s).z()));
        }
      }
    }
    if (poured == count) --settle_left;
  }
  // Surface: highest particle top per ring around the heap axis; slope fitted over the
  // flank (20 % to 80 % of the heap radius), away from the rounded top and the loose foot.
  std::vector<std::array<double, 2>> rz;
  double cx = 0.0;
  double cy = 0.0;
  for (int s : world.active()) {
    const btVector3 x = world.Position(s);
    cx += static_cast<double>(x.x());
    cy += static_cast<double>(x.y());
  }
  const auto n = static_cast<double>(world.active().size());
  cx /= n;
  cy /= n;
  for (int s : world.active()) {
    const btVector3 x = world.Position(s);
    rz.push_back({std::hypot(static_cast<double>(x.x()) - cx, static_cast<double>(x.y()) - cy),
                  static_cast<double>(x.z()) + 0.5 * d});
  }
  double r_outer = 0.0;
  for (const auto& p : rz) r_outer = std::max(r_outer, p[0]);
  const double bin = 0.5 * d;
  const int bins = static_cast<int>(std::ceil(r_outer / bin)) + 1;
  std::vector<double> surface(static_cast<std::size_t>(bins), -1.0);
  for (const auto& p : rz) {
    const auto b = static_cast<std::size_t>(p[0] / bin);
    if (b < surface.size()) surface[b] = std::max(surface[b], p[1]);
  }
  // The heap's foot: the first ring, going out, where the surface is down to two layers
  // (particles that rolled away beyond it do not belong to the heap).
  double r_heap = r_outer;
  for (int b = 0; b < bins; ++b) {
    if (surface[static_cast<std::size_t>(b)] < 2.0 * d) {
      r_heap = b * bin;
      break;
    }
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (int b = 0; b < bins; ++b) {
    const double rc = (b + 0.5) * bin;
    if (rc < 0.2 * r_heap || rc > 0.8 * r_heap || surface[static_cast<std::size_t>(b)] < 0)
      continue;
    const double z = surface[static_cast<std::size_t>(b)];
    sx += rc;
    sy += z;
    sxx += rc * rc;
    sxy += rc * z;
    ++m;
  }
  HeapTestResult out;
  out.particles = static_cast<int>(world.active().size());
  out.radius_m = r_heap;
  out.height_m = *std::max_element(surface.begin(), surface.end());
  if (std::getenv("SAMPLELINE_DEM_HEAP_PROFILE") != nullptr) {
    for (int b = 0; b < bins; ++b) {
      std::fprintf(stderr, "r %.4f z %.4f\n", (b + 0.5) * bin,
                   surface[static_cast<std::size_t>(b)]);
    }
  }
  if (m >= 2) {
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    out.angle_rad = std::atan(-slope);
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

CalibrationReport Calibrate(const DemConfig& config, int heap_count, std::uint64_t heap_seed) {
  CalibrationReport report;
  report.config = config;
  const double density = 2830.0;
  const std::vector<double> diameters = {0.0025, 0.010};
  const ImpulseContactLaw law(config.material, config.knobs);
  const ContactTable table(law, diameters, density);
  report.pair_names = {"particle-particle 2.5 mm", "particle-particle 10 mm",
                       "particle(10 mm)-sampler", "particle(10 mm)-belt"};
  report.pairs = {table.Params(0, 0), table.Params(1, 1), table.Params(1, table.sampler_index()),
                  table.Params(1, table.belt_index())};
  report.drop = RunDropTest(config, 0.010, density, 0.05);
  // 10 mm spheres move < 2 mm per step at 4e-4 s: no need for the pass's fine step.
  DemConfig heap_config = config;
  heap_config.time_step_s = kHeapTimeStepS;
  report.heap = RunHeapTest(heap_config, 0.010, density, heap_count, heap_seed);
  return report;
}

std::string CalibrationReport::Format() const {
  std::ostringstream o;
  const double deg = 180.0 / std::numbers::pi;
  o << "DEM -> Bullet mapping (knobs: restitution_scale " << config.knobs.restitution_scale
    << ", rolling_scale " << config.knobs.rolling_scale << ", soft contacts "
    << (config.knobs.soft_contacts ? "on" : "off") << ", dt " << config.time_step_s << " s)\n";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    o << "  " << pair_names[i] << ": friction " << p.friction << ", rolling arm "
      << p.rolling_friction_m * 1e3 << " mm, restitution " << p.restitution << ", k "
      << p.stiffness_n_per_m << " N/m, c " << p.damping_n_s_per_m << " N s/m\n";
  }
  o << "drop test (10 mm sphere on the sampler plate, 50 mm): impact " << drop.impact_speed_m_per_s
    << " m/s, rebound " << drop.rebound_speed_m_per_s << " m/s, restitution " << drop.restitution
    << " (target " << config.material.restitution << ")\n";
  o << "poured heap (" << heap.particles
    << " spheres of 10 mm on the belt surface): angle of repose " << heap.angle_rad * deg
    << " deg (target 29), height " << heap.height_m * 1e3 << " mm, radius " << heap.radius_m * 1e3
    << " mm, wall " << heap.wall_s << " s\n";
  return o.str();
}

}  // namespace sampleline::dem
