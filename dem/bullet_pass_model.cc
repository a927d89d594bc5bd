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
#include "dem/pass_ledger.h"
#include "dem/stream_generator.h"
#include "dem/vtk_writer.h"

namespace sampleline::dem {
namespace {

// Steps 3 to 5 of a pass (bullet_pass_model.h) in one Bullet world: the particles moved,
// and where each one went counted into the pass's books (pass_ledger.h).
class WorldPass {
 public:
  WorldPass(const DemConfig& config, const ContactLaw& law, DemTaskScheduler& scheduler,
            const BulletGlobals& globals, const plant::CutterPassRequest& request, PassBooks& books,
            PassDiagnostics& diagnostics);
  /// Steps until the stream has entered and everything left rests (or settle_max_s has
  /// passed); the particles resting then replace `resting`.
  void Run(std::vector<RestingParticle>* resting);

 private:
  /// The lips and the chute at the pass's first pose, and what rested on them put back.
  void AddCutter(std::vector<RestingParticle>* resting);
  /// The stream's particles that enter during the step from t to t_next.
  void InjectDue(double t);
  void Inject(const StreamParticle& sp, double t);
  /// Classifies what is below the lips and removes it; true when all that is left rests.
  bool ClassifyStep(const btTransform& pose_next, double s_next, double t_next);
  void WriteFrame(std::int64_t k, double t_next);
  /// What is left at t_end: resting (kept for the next pass) or in flight.
  void Collect(double t_end, std::vector<RestingParticle>* resting);

  const DemConfig& config_;
  const plant::CutterPassRequest& request_;
  PassBooks& books_;
  PassDiagnostics& diagnostics_;
  const GeneratedStream& gen_;
  const PassFrame frame_;  // timing, cutter, path
  const ContactTable table_;
  ParticleWorld world_;
  const double dt_;
  const double t0_;
  std::vector<int> lip_walls_;
  std::string vtk_prefix_;
  std::size_t next_ = 0;  // the first stream particle not yet injected
  std::uniform_real_distribution<double> unit_{0.0, 1.0};  // redrawn entry points
};

WorldPass::WorldPass(const DemConfig& config, const ContactLaw& law, DemTaskScheduler& scheduler,
                     const BulletGlobals& globals, const plant::CutterPassRequest& request,
                     PassBooks& books, PassDiagnostics& diagnostics)
    : config_(config),
      request_(request),
      books_(books),
      diagnostics_(diagnostics),
      gen_(books.stream),
      frame_(request, books.stream, config),
      table_(law, frame_.timing.diameters_m, request.material.particle_density_kg_per_m3),
      world_(config, table_, scheduler, globals),
      dt_(config.time_step_s),
      // From the first particle's entry (falling from the entry plane) or the window start.
      t0_(std::min(gen_.particles.front().cross_time_s - frame_.timing.entry.entry_to_knife_s,
                   request.window_start_s)) {
  if (!config_.vtk_dir.empty()) {
    std::filesystem::create_directories(config_.vtk_dir);
    // Cycle and pass numbered from 1 in file names people read (docs/outputs.md).
    const bool rotary = request.geometry.kind == plant::CutterKind::kVezinRotary;
    vtk_prefix_ = config_.vtk_dir + "/dem_" + (rotary ? "vezin" : "primary") + "_cycle" +
                  std::to_string(request.cycle + 1) + "_pass" +
                  std::to_string(request.increment + 1) + "_";
  }
}

void WorldPass::AddCutter(std::vector<RestingParticle>* resting) {
  const btTransform pose0 = frame_.cutter.Pose(frame_.path.Position(t0_));
  for (const auto& lip : frame_.cutter.lips()) {
    lip_walls_.push_back(world_.AddWall(lip, SurfaceKind::kSampler, pose0, true));
  }
  lip_walls_.push_back(world_.AddWall(frame_.cutter.chute(), SurfaceKind::kSampler, pose0, true));
  for (const auto& r : *resting) {
    const btVector3 x = (pose0 * r.local).getOrigin();
    world_.AddParticle(
        r.class_index, r.id, x,
        frame_.cutter.VelocityAt(x, frame_.path.Position(t0_), frame_.path.Speed(t0_)));
  }
  resting->clear();
}

void WorldPass::Run(std::vector<RestingParticle>* resting) {
  AddCutter(resting);
  const auto steps_min =
      static_cast<std::int64_t>(std::ceil((frame_.timing.min_end_s - t0_) / dt_));
  const auto steps_max =
      steps_min + static_cast<std::int64_t>(std::ceil(config_.settle_max_s / dt_));
  std::int64_t k = 0;
  for (; k < steps_max; ++k) {
    const double t = t0_ + static_cast<double>(k) * dt_;
    const double t_next = t + dt_;
    const double s_next = frame_.path.Position(t_next);
    const btTransform pose_next = frame_.cutter.Pose(s_next);
    btVector3 lin;
    btVector3 ang;
    // Mean speed over the step: the pose change divided by dt, in double precision.
    frame_.cutter.FrameVelocity((s_next - frame_.path.Position(t)) / dt_, &lin, &ang);
    for (int w : lip_walls_) world_.SetWallTarget(w, pose_next, lin, ang);
    InjectDue(t);
    world_.Step();
    diagnostics_.max_active = std::max<std::int64_t>(
        diagnostics_.max_active, static_cast<std::int64_t>(world_.active().size()));
    const bool all_slow = ClassifyStep(pose_next, s_next, t_next);
    WriteFrame(k, t_next);
    if (k + 1 >= steps_min && next_ == gen_.particles.size() && all_slow) {
      ++k;
      break;
    }
  }
  Collect(t0_ + static_cast<double>(k) * dt_, resting);
}

void WorldPass::InjectDue(double t) {
  const double t_next = t + dt_;
  while (next_ < gen_.particles.size() &&
         gen_.particles[next_].cross_time_s -
                 StateAbove(gen_.particles[next_], frame_.timing.entry.z_entry_m).lead_s <
             t_next) {
    Inject(gen_.particles[next_++], t);
  }
}

void WorldPass::Inject(const StreamParticle& sp, double t) {
  const double g = kGravityMPerS2;
  // Each particle on its own trajectory (stream_generator.h), z_in above the knives.
  const InjectionState in = StateAbove(sp, frame_.timing.entry.z_entry_m);
  const double delta = t - (sp.cross_time_s - in.lead_s);
  const double z = in.z_m + in.v_z_m_per_s * delta - 0.5 * g * delta * delta;
  const double s_in = in.s_m + in.v_s_m_per_s * delta;
  const double q_in = in.q_m + in.v_q_m_per_s * delta;
  const double r = 0.5 * frame_.timing.diameters_m[static_cast<std::size_t>(sp.class_index)];
  btVector3 x = frame_.cutter.StreamPoint(s_in, q_in, z);
  // Horizontal velocity in the world frame: the stream point's motion over 1 ms.
  constexpr double kProbeS = 1e-3;
  btVector3 vel = (frame_.cutter.StreamPoint(s_in + in.v_s_m_per_s * kProbeS,
                                             q_in + in.v_q_m_per_s * kProbeS, z) -
                   x) /
                  static_cast<btScalar>(kProbeS);
  vel.setZ(static_cast<btScalar>(in.v_z_m_per_s - g * delta));
  // Two spheres drawn on top of each other would be blown apart by the solver: draw
  // the entry point again (a few times) when it overlaps a particle in the domain.
  for (int attempt = 0; attempt < 8; ++attempt) {
    bool overlaps = false;
    for (int slot : world_.active()) {
      const Particle& o = world_.particle(slot);
      const double gap = static_cast<double>((world_.Position(slot) - x).length()) - o.radius_m - r;
      if (gap < 0.0) {
        overlaps = true;
        break;
      }
    }
    if (!overlaps) break;
    ++diagnostics_.injection_redraws;
    x = frame_.cutter.StreamPoint(
        request_.stream.start_m + unit_(books_.redraw_rng) * request_.stream.width_m,
        (unit_(books_.redraw_rng) - 0.5) * gen_.slice_depth_m, z);
  }
  world_.AddParticle(sp.class_index, sp.id, x, vel);
}

bool WorldPass::ClassifyStep(const btTransform& pose_next, double s_next, double t_next) {
  const double h = request_.geometry.blade_height_m;
  const double depth = gen_.slice_depth_m;
  const double v_now = frame_.path.Speed(t_next);
  const std::vector<int> snapshot = world_.active();  // RemoveParticle changes the list
  bool all_slow = true;
  for (int slot : snapshot) {
    Particle& p = world_.particle(slot);
    const btVector3 x = world_.Position(slot);
    const auto c = static_cast<std::size_t>(p.class_index);
    const auto z = static_cast<double>(x.z());
    const bool far =
        z > frame_.timing.entry.z_entry_m + 1.0 ||
        std::hypot(static_cast<double>(x.x()), static_cast<double>(x.y())) > 2.0 + 2.0 * depth;
    if (z < -h || far) {
      // Below the lips: in the throat's footprint it is in the chute, and sample once it
      // has left the resolved chute (below it, or out of the footprint: the chute's
      // walls carry it on); anywhere else it is reject.
      const bool in_throat = !far && frame_.cutter.InThroat(pose_next.invXform(x));
      p.in_chute = p.in_chute || in_throat;
      if (p.in_chute && in_throat && z >= frame_.chute_exit_z_m) {
        // Still on or above the chute floor: stepped on (it may come to rest there).
      } else {
        ++(p.in_chute ? books_.sample[c] : books_.reject[c]);
        world_.RemoveParticle(slot);
        continue;
      }
    }
    const btVector3 v_rel = world_.Velocity(slot) - frame_.cutter.VelocityAt(x, s_next, v_now);
    if (static_cast<double>(v_rel.length()) < config_.rest_speed_m_per_s) {
      ++p.slow_steps;
    } else {
      p.slow_steps = 0;
    }
    all_slow = all_slow && p.slow_steps >= config_.rest_steps;
  }
  return all_slow;
}

void WorldPass::WriteFrame(std::int64_t k, double t_next) {
  if (vtk_prefix_.empty() || k % config_.vtk_every_steps != 0) return;
  char frame[32];
  std::snprintf(frame, sizeof frame, "%06lld", static_cast<long long>(k / config_.vtk_every_steps));
  WriteVtkFrame(world_, vtk_prefix_ + frame + ".vtk", t_next);
}

void WorldPass::Collect(double t_end, std::vector<RestingParticle>* resting) {
  const btTransform pose_end = frame_.cutter.Pose(frame_.path.Position(t_end));
  const double v_end = frame_.path.Speed(t_end);
  for (int slot : world_.active()) {
    const Particle& p = world_.particle(slot);
    const auto c = static_cast<std::size_t>(p.class_index);
    const btVector3 x = world_.Position(slot);
    const btVector3 local = pose_end.invXform(x);
    const btVector3 v_rel =
        world_.Velocity(slot) - frame_.cutter.VelocityAt(x, frame_.path.Position(t_end), v_end);
    const bool rests = p.slow_steps >= config_.rest_steps;
    diagnostics_.left.push_back({p.id,
                                 p.class_index,
                                 {static_cast<double>(local.x()), static_cast<double>(local.y()),
                                  static_cast<double>(local.z())},
                                 PlaceOf(frame_.cutter, local, 0.5 * frame_.timing.diameters_m[c]),
                                 static_cast<double>(v_rel.length()),
                                 static_cast<double>(p.slow_steps) * dt_,
                                 rests});
    if (rests) {
      resting->push_back({p.id, p.class_index, pose_end.inverse() * world_.Transform(slot)});
      ++books_.resting[c];
    } else {
      ++books_.flying[c];
    }
  }
  const WorldStats& ws = world_.stats();
  diagnostics_.steps = ws.steps;
  diagnostics_.particle_steps = ws.particle_steps;
  diagnostics_.max_broadphase_pairs = ws.max_broadphase_pairs;
  diagnostics_.max_wall_penetration_fraction = ws.max_wall_penetration_fraction;
  diagnostics_.simulated_s = t_end - t0_;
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
  auto it = resting_.find(kind);
  return it == resting_.end() ? kNone : it->second;
}

plant::CycleEndResult BulletPassModel::EndCycle(plant::CutterKind kind, std::size_t class_count) {
  // What rests stays on the parked cutter: only the books change.
  return ledger_.EndCycle(kind, class_count);
}

plant::CutterPassResult BulletPassModel::Pass(const plant::CutterPassRequest& request) {
  diagnostics_ = PassDiagnostics{};
  PassBooks books = ledger_.Open(request, config_);
  diagnostics_.particles_generated = static_cast<std::int64_t>(books.stream.particles.size());
  std::vector<RestingParticle>& resting = resting_[request.geometry.kind];
  if (books.stream.particles.empty()) {
    books.KeepResting();  // nothing falls: nothing disturbs the material on the lips
  } else {
    WorldPass(config_, *law_, *scheduler_, globals_, request, books, diagnostics_).Run(&resting);
  }
  const plant::CutterPassResult result = ledger_.Close(books);
  diagnostics_.wall_s = result.wall_seconds;
  return result;
}

}  // namespace sampleline::dem
