#include "dem/bullet_pass_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>

#include "dem/contact_laws.h"
#include "dem/contact_table.h"
#include "dem/cutter.h"
#include "dem/particle_world.h"
#include "dem/stream_generator.h"
#include "dem/vtk_writer.h"
#include "kernel/random.h"

namespace sampleline::dem {
namespace {

void Validate(const plant::CutterPassRequest& r) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("dem pass (cycle " + std::to_string(r.cycle) + ", increment " +
                                std::to_string(r.increment) + "): " + what);
  };
  if (r.material.classes.empty()) fail("material has no size classes");
  if (!(r.window_end_s > r.window_start_s)) fail("window must end after it starts");
  if (!(r.stream.width_m > 0.0)) fail("stream width must be > 0");
  if (r.stream.depth_m < 0.0) fail("stream depth must be >= 0");
  if (!(r.stream.drop_height_m >= 0.0)) fail("drop height must be >= 0");
  if (!(r.material.particle_density_kg_per_m3 > 0.0)) fail("particle density must be > 0");
  if (r.motion.empty()) fail("no cutter motion samples");
}

}  // namespace

BulletPassModel::BulletPassModel(DemConfig config)
    : config_(std::move(config)),
      law_(MakeContactLaw(config_)),
      scheduler_(std::make_unique<DemTaskScheduler>(config_.threads)),
      globals_(StageBulletGlobals(*law_, scheduler_.get())) {
  if (!(config_.time_step_s > 0.0) || config_.time_step_s > 1e-2) {
    throw std::invalid_argument("DemConfig: time step must be in (0, 0.01] s");
  }
  if (!(config_.injection_height_m > 0.0) || config_.rest_steps < 1 ||
      !(config_.settle_max_s >= 0.0) || config_.vtk_every_steps < 1) {
    throw std::invalid_argument(
        "DemConfig: injection height > 0; rest steps, vtk period >= 1; settle >= 0");
  }
}

const std::vector<RestingParticle>& BulletPassModel::resting(plant::CutterKind kind) const {
  static const std::vector<RestingParticle> kNone;
  auto it = states_.find(kind);
  return it == states_.end() ? kNone : it->second.resting;
}

plant::CycleEndResult BulletPassModel::EndCycle(plant::CutterKind kind, std::size_t class_count) {
  plant::CycleEndResult end{plant::PerClass(class_count, 0.0), plant::PerClass(class_count, 0.0),
                            plant::PerClass(class_count, 0.0)};
  auto it = states_.find(kind);
  if (it == states_.end() || it->second.class_count == 0) return end;
  CutterState& state = it->second;
  if (state.class_count != class_count) {
    throw std::invalid_argument("dem: EndCycle with " + std::to_string(class_count) +
                                " classes, the passes had " + std::to_string(state.class_count));
  }
  for (std::size_t c = 0; c < class_count; ++c) {
    end.reject_kg[c] = static_cast<double>(state.in_flight_count[c]) * state.unit_kg[c];
    state.in_flight_count[c] = 0;
    end.carried_kg[c] = state.remainder_kg[c];
  }
  for (const auto& r : state.resting) {
    const auto c = static_cast<std::size_t>(r.class_index);
    end.carried_kg[c] += state.unit_kg[c];
  }
  return end;
}

plant::CutterPassResult BulletPassModel::Pass(const plant::CutterPassRequest& request) {
  const auto wall_start = std::chrono::steady_clock::now();
  Validate(request);
  diagnostics_ = PassDiagnostics{};
  const auto& material = request.material;
  const std::size_t n_classes = material.classes.size();
  CutterState& state = states_[request.geometry.kind];
  if (state.class_count != 0 && state.class_count != n_classes) {
    throw std::invalid_argument("dem pass: the number of size classes changed between passes");
  }
  state.class_count = n_classes;
  const bool rotary = request.geometry.kind == plant::CutterKind::kVezinRotary;
  const double slice_cfg = rotary ? config_.vezin_slice_depth_m : config_.primary_slice_depth_m;
  {
    // One simulated sphere stands for `multiplicity` plant spheres of its class (1 when the
    // whole stream depth is simulated); fixed for a cutter, since what it holds is counted
    // in spheres.
    const double multiplicity =
        request.stream.depth_or_width_m() / SliceDepth(request.stream, slice_cfg);
    plant::PerClass unit_kg = plant::ClassParticleMasses(material);
    for (double& u : unit_kg) u *= multiplicity;
    if (!state.unit_kg.empty() && state.unit_kg != unit_kg) {
      throw std::invalid_argument(
          "dem pass: the particle masses or the simulated slice changed between passes");
    }
    state.unit_kg = unit_kg;
  }
  if (state.in_flight_count.empty()) state.in_flight_count.assign(n_classes, 0);
  if (state.remainder_kg.empty()) state.remainder_kg.assign(n_classes, 0.0);

  plant::CutterPassResult result;
  result.model = "dem";
  result.sample_kg.assign(n_classes, 0.0);
  result.reject_kg.assign(n_classes, 0.0);
  result.resting_kg.assign(n_classes, 0.0);
  result.in_flight_kg.assign(n_classes, 0.0);
  result.sample_count.assign(n_classes, 0);
  result.reject_count.assign(n_classes, 0);
  // Held before, in spheres per class (and the stream's remainder, in kg).
  std::vector<std::int64_t> held_before = state.in_flight_count;
  for (const auto& r : state.resting) ++held_before[static_cast<std::size_t>(r.class_index)];
  const plant::PerClass remainder_before = state.remainder_kg;
  for (std::size_t c = 0; c < n_classes; ++c) {
    // Fell while the cutter was away from the stream.
    result.reject_count[c] += state.in_flight_count[c];
    state.in_flight_count[c] = 0;
  }
  std::vector<std::int64_t> resting_count(n_classes, 0);
  std::vector<std::int64_t> flying_count(n_classes, 0);

  const kernel::RandomStreams streams(request.seed);
  kernel::RandomEngine rng = streams.Stream("dem.stream");
  kernel::RandomEngine redraw_rng = streams.Stream("dem.stream.redraw");
  GeneratedStream gen =
      GenerateStream(request, slice_cfg, state.remainder_kg, next_id_, rng,
                     {config_.stream_model, config_.discharge, config_.material.restitution});
  state.remainder_kg = gen.remainder_kg;
  next_id_ += static_cast<std::int64_t>(gen.particles.size());
  result.fed_kg = gen.fed_kg;
  diagnostics_.particles_generated = static_cast<std::int64_t>(gen.particles.size());

  std::vector<double> diameters;
  for (const auto& c : material.classes) diameters.push_back(c.diameter_m);
  double r_max = 0.0;
  for (double d : diameters) r_max = std::max(r_max, 0.5 * d);

  if (!gen.particles.empty()) {
    const ContactTable table(*law_, diameters, material.particle_density_kg_per_m3);
    const CutterModel cutter(request.geometry, 0.5 * gen.slice_depth_m + config_.lip_margin_m);
    const MotionPath path(request.motion);
    ParticleWorld world(config_, table, *scheduler_, globals_);

    const double g = kGravityMPerS2;
    const double v_lip = std::sqrt(2.0 * g * request.stream.drop_height_m);
    const double z_in = std::min(config_.injection_height_m + r_max, request.stream.drop_height_m);
    const double v_in = std::sqrt(std::max(0.0, v_lip * v_lip - 2.0 * g * z_in));
    const double tau = (v_lip - v_in) / g;  // injection to knife-plane crossing
    const double h = request.geometry.blade_height_m;
    const double dt = config_.time_step_s;
    const double t0 = std::min(gen.particles.front().cross_time_s - tau, request.window_start_s);
    const double t_clear = (std::sqrt(v_lip * v_lip + 2.0 * g * (h + 2.0 * r_max)) - v_lip) / g;
    const double t_min_end =
        std::max(gen.particles.back().cross_time_s, request.window_end_s) + t_clear + 0.005;
    const auto steps_min = static_cast<std::int64_t>(std::ceil((t_min_end - t0) / dt));
    const auto steps_max =
        steps_min + static_cast<std::int64_t>(std::ceil(config_.settle_max_s / dt));

    const btTransform pose0 = cutter.Pose(path.Position(t0));
    std::vector<int> lip_walls;
    for (const auto& lip : cutter.lips()) {
      lip_walls.push_back(world.AddWall(lip, SurfaceKind::kSampler, pose0, true));
    }
    lip_walls.push_back(world.AddWall(cutter.chute(), SurfaceKind::kSampler, pose0, true));
    const double z_exit = cutter.chute_exit_z_m() - r_max;
    for (const auto& r : state.resting) {
      const btVector3 x = (pose0 * r.local).getOrigin();
      world.AddParticle(r.class_index, r.id, x,
                        cutter.VelocityAt(x, path.Position(t0), path.Speed(t0)));
    }
    state.resting.clear();

    std::string vtk_prefix;
    if (!config_.vtk_dir.empty()) {
      std::filesystem::create_directories(config_.vtk_dir);
      // Cycle and pass numbered from 1 in file names people read (docs/outputs.md).
      vtk_prefix = config_.vtk_dir + "/dem_" + (rotary ? "vezin" : "primary") + "_cycle" +
                   std::to_string(request.cycle + 1) + "_pass" +
                   std::to_string(request.increment + 1) + "_";
    }
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double depth = gen.slice_depth_m;
    std::size_t next = 0;
    std::vector<int> snapshot;
    std::int64_t k = 0;
    for (; k < steps_max; ++k) {
      const double t = t0 + static_cast<double>(k) * dt;
      const double t_next = t + dt;
      const double s_next = path.Position(t_next);
      const btTransform pose_next = cutter.Pose(s_next);
      btVector3 lin;
      btVector3 ang;
      // Mean speed over the step: the pose change divided by dt, in double precision.
      cutter.FrameVelocity((s_next - path.Position(t)) / dt, &lin, &ang);
      for (int w : lip_walls) world.SetWallTarget(w, pose_next, lin, ang);
      while (next < gen.particles.size() &&
             gen.particles[next].cross_time_s - StateAbove(gen.particles[next], z_in).lead_s <
                 t_next) {
        const StreamParticle& sp = gen.particles[next++];
        // Each particle on its own trajectory (stream_generator.h), z_in above the knives.
        const InjectionState in = StateAbove(sp, z_in);
        const double delta = t - (sp.cross_time_s - in.lead_s);
        const double z = in.z_m + in.v_z_m_per_s * delta - 0.5 * g * delta * delta;
        const double s_in = in.s_m + in.v_s_m_per_s * delta;
        const double q_in = in.q_m + in.v_q_m_per_s * delta;
        const double r = 0.5 * diameters[static_cast<std::size_t>(sp.class_index)];
        btVector3 x = cutter.StreamPoint(s_in, q_in, z);
        // Horizontal velocity in the world frame: the stream point's motion over 1 ms.
        constexpr double kProbeS = 1e-3;
        btVector3 vel = (cutter.StreamPoint(s_in + in.v_s_m_per_s * kProbeS,
                                            q_in + in.v_q_m_per_s * kProbeS, z) -
                         x) /
                        static_cast<btScalar>(kProbeS);
        vel.setZ(static_cast<btScalar>(in.v_z_m_per_s - g * delta));
        // Two spheres drawn on top of each other would be blown apart by the solver: draw
        // the entry point again (a few times) when it overlaps a particle in the domain.
        for (int attempt = 0; attempt < 8; ++attempt) {
          bool overlaps = false;
          for (int slot : world.active()) {
            const Particle& o = world.particle(slot);
            const double gap =
                static_cast<double>((world.Position(slot) - x).length()) - o.radius_m - r;
            if (gap < 0.0) {
              overlaps = true;
              break;
            }
          }
          if (!overlaps) break;
          ++diagnostics_.injection_redraws;
          x = cutter.StreamPoint(request.stream.start_m + unit(redraw_rng) * request.stream.width_m,
                                 (unit(redraw_rng) - 0.5) * depth, z);
        }
        world.AddParticle(sp.class_index, sp.id, x, vel);
      }
      world.Step();
      diagnostics_.max_active = std::max<std::int64_t>(
          diagnostics_.max_active, static_cast<std::int64_t>(world.active().size()));

      const double v_now = path.Speed(t_next);
      snapshot = world.active();
      bool all_slow = true;
      for (int slot : snapshot) {
        Particle& p = world.particle(slot);
        const btVector3 x = world.Position(slot);
        const auto c = static_cast<std::size_t>(p.class_index);
        const auto z = static_cast<double>(x.z());
        const bool far =
            z > z_in + 1.0 ||
            std::hypot(static_cast<double>(x.x()), static_cast<double>(x.y())) > 2.0 + 2.0 * depth;
        if (z < -h || far) {
          // Below the lips: in the throat's footprint it is in the chute, and sample once it
          // has left the resolved chute (below it, or out of the footprint: the chute's
          // walls carry it on); anywhere else it is reject.
          const bool in_throat = !far && cutter.InThroat(pose_next.invXform(x));
          p.in_chute = p.in_chute || in_throat;
          if (p.in_chute && in_throat && z >= z_exit) {
            // Still on or above the chute floor: stepped on (it may come to rest there).
          } else {
            ++(p.in_chute ? result.sample_count[c] : result.reject_count[c]);
            world.RemoveParticle(slot);
            continue;
          }
        }
        const btVector3 v_rel = world.Velocity(slot) - cutter.VelocityAt(x, s_next, v_now);
        if (static_cast<double>(v_rel.length()) < config_.rest_speed_m_per_s) {
          ++p.slow_steps;
        } else {
          p.slow_steps = 0;
        }
        all_slow = all_slow && p.slow_steps >= config_.rest_steps;
      }
      if (!vtk_prefix.empty() && k % config_.vtk_every_steps == 0) {
        char frame[32];
        std::snprintf(frame, sizeof frame, "%06lld",
                      static_cast<long long>(k / config_.vtk_every_steps));
        WriteVtkFrame(world, vtk_prefix + frame + ".vtk", t_next);
      }
      if (k + 1 >= steps_min && next == gen.particles.size() && all_slow) {
        ++k;
        break;
      }
    }
    const double t_end = t0 + static_cast<double>(k) * dt;
    const btTransform pose_end = cutter.Pose(path.Position(t_end));
    const double v_end = path.Speed(t_end);
    for (int slot : world.active()) {
      const Particle& p = world.particle(slot);
      const auto c = static_cast<std::size_t>(p.class_index);
      const btVector3 x = world.Position(slot);
      const btVector3 local = pose_end.invXform(x);
      const btVector3 v_rel =
          world.Velocity(slot) - cutter.VelocityAt(x, path.Position(t_end), v_end);
      diagnostics_.left.push_back({p.id,
                                   p.class_index,
                                   {static_cast<double>(local.x()), static_cast<double>(local.y()),
                                    static_cast<double>(local.z())},
                                   PlaceOf(cutter, local, 0.5 * diameters[c]),
                                   static_cast<double>(v_rel.length()),
                                   static_cast<double>(p.slow_steps) * dt,
                                   p.slow_steps >= config_.rest_steps});
      if (p.slow_steps >= config_.rest_steps) {
        state.resting.push_back({p.id, p.class_index, pose_end.inverse() * world.Transform(slot)});
        ++resting_count[c];
      } else {
        ++flying_count[c];
      }
    }
    const WorldStats& ws = world.stats();
    diagnostics_.steps = ws.steps;
    diagnostics_.particle_steps = ws.particle_steps;
    diagnostics_.max_broadphase_pairs = ws.max_broadphase_pairs;
    diagnostics_.max_wall_penetration_fraction = ws.max_wall_penetration_fraction;
    diagnostics_.simulated_s = t_end - t0;
  } else {
    // Nothing falls: nothing disturbs the material on the lips.
    for (const auto& r : state.resting) ++resting_count[static_cast<std::size_t>(r.class_index)];
  }
  state.in_flight_count = flying_count;

  // Masses from counts: every sphere weighs one sphere of its class (times the slice
  // multiplicity). Accounting (always on): spheres are conserved exactly, and the mass too.
  for (std::size_t c = 0; c < n_classes; ++c) {
    if (held_before[c] + gen.count[c] !=
        result.sample_count[c] + result.reject_count[c] + resting_count[c] + flying_count[c]) {
      throw std::logic_error("dem pass: particles not conserved for class " + std::to_string(c));
    }
    const double unit = state.unit_kg[c];
    result.sample_kg[c] = static_cast<double>(result.sample_count[c]) * unit;
    result.reject_kg[c] = static_cast<double>(result.reject_count[c]) * unit;
    result.resting_kg[c] = static_cast<double>(resting_count[c]) * unit;
    result.in_flight_kg[c] = static_cast<double>(flying_count[c]) * unit + state.remainder_kg[c];
    const double in =
        result.fed_kg[c] + static_cast<double>(held_before[c]) * unit + remainder_before[c];
    const double out =
        result.sample_kg[c] + result.reject_kg[c] + result.resting_kg[c] + result.in_flight_kg[c];
    if (std::fabs(in - out) > 1e-9 * std::max(1e-3, in)) {
      throw std::logic_error("dem pass: mass not conserved for class " + std::to_string(c) +
                             ": in " + std::to_string(in) + " kg, out " + std::to_string(out) +
                             " kg");
    }
  }
  diagnostics_.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.wall_seconds = diagnostics_.wall_s;
  return result;
}

}  // namespace sampleline::dem
