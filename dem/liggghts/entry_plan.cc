#include "dem/liggghts/entry_plan.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "dem/contact_law.h"

namespace sampleline::dem::liggghts {

EntryState StreamEntry(const CutterModel& cutter, const StreamParticle& particle,
                       double z_entry_m) {
  // The Bullet stage's entry (bullet_pass_model.cc): StateAbove gives the trajectory's
  // state z_entry above the knife plane in path coordinates; the world velocity across is
  // the stream point's motion over 1 ms, the vertical one exact.
  const InjectionState s = StateAbove(particle, z_entry_m);
  EntryState e;
  e.t_s = particle.cross_time_s - s.lead_s;
  e.lead_s = s.lead_s;
  const btVector3 x = cutter.StreamPoint(s.s_m, s.q_m, s.z_m);
  constexpr double kProbeS = 1e-3;
  const btVector3 ahead =
      cutter.StreamPoint(s.s_m + s.v_s_m_per_s * kProbeS, s.q_m + s.v_q_m_per_s * kProbeS, s.z_m);
  e.x = ToPoint(x);
  const Point3 d = ToPoint(ahead - x);
  e.v = {d[0] / kProbeS, d[1] / kProbeS, s.v_z_m_per_s};
  return e;
}

EntryState Ballistic(const EntryState& e, double dt_s) {
  const double g = kGravityMPerS2;
  EntryState out = e;
  out.t_s = e.t_s + dt_s;
  out.lead_s = e.lead_s - dt_s;
  out.x = {e.x[0] + e.v[0] * dt_s, e.x[1] + e.v[1] * dt_s,
           e.x[2] + e.v[2] * dt_s - 0.5 * g * dt_s * dt_s};
  out.v = {e.v[0], e.v[1], e.v[2] - g * dt_s};
  return out;
}

EntryPlan PlanEntries(const EntryPlanInput& in, kernel::RandomEngine& redraw_rng) {
  const EntryKinematics& k = in.entry;
  EntryPlan plan;
  plan.per_slice.resize(static_cast<std::size_t>(in.slices));
  auto radius = [&](int c) { return 0.5 * in.diameters_m.at(static_cast<std::size_t>(c)); };

  // Held particles: back on the lips at the pass start, moving with the cutter.
  const double s0 = in.path->Position(in.t0_s);
  const btTransform pose0 = in.cutter->Pose(s0);
  std::vector<Point3> held_world;
  for (const HeldParticle& h : *in.held) {
    const btVector3 x = pose0 * ToBt(h.local);
    const btVector3 v = in.cutter->VelocityAt(x, s0, in.path->Speed(in.t0_s));
    plan.class_of_pid.push_back(h.class_index);
    held_world.push_back(ToPoint(x));
    plan.per_slice.front().push_back({static_cast<std::int64_t>(plan.class_of_pid.size()),
                                      ClassType(h.class_index), 2.0 * radius(h.class_index),
                                      ToPoint(x), ToPoint(v)});
  }

  // Stream particles in entry order; the ones still in flight above the knife plane are
  // where their trajectories put them, so a new entry point is checked against those (and
  // against the held particles, whose heap may reach the entry plane).
  std::vector<EntryState> falling;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double depth = in.stream->slice_depth_m;
  for (const StreamParticle& sp : in.stream->particles) {
    EntryState e = StreamEntry(*in.cutter, sp, k.z_entry_m);
    e.r_m = radius(sp.class_index);
    auto overlaps = [&](const Point3& x) {
      for (const EntryState& f : falling) {
        const double dt = e.t_s - f.t_s;
        if (dt > f.lead_s) continue;  // at or below the knife plane by now
        const Point3 at = Ballistic(f, dt).x;
        if (std::hypot(x[0] - at[0], x[1] - at[1], x[2] - at[2]) < f.r_m + e.r_m) return true;
      }
      for (std::size_t i = 0; i < held_world.size(); ++i) {
        const Point3& h = held_world[i];
        const double rh = radius((*in.held)[i].class_index);
        if (std::hypot(x[0] - h[0], x[1] - h[1], x[2] - h[2]) < rh + e.r_m) return true;
      }
      return false;
    };
    for (int attempt = 0; attempt < 8 && overlaps(e.x); ++attempt) {
      // As the Bullet stage: a new point in the footprint at the same height, the same
      // velocity.
      ++plan.redraws;
      const double s = in.description->start_m + unit(redraw_rng) * in.description->width_m;
      e.x = ToPoint(in.cutter->StreamPoint(s, (unit(redraw_rng) - 0.5) * depth, e.x[2]));
    }
    falling.push_back(e);
    // Keep only the last few hundred in flight: older ones are far below.
    if (falling.size() > 512) falling.erase(falling.begin(), falling.begin() + 256);

    const double rel = (e.t_s - in.t0_s) / in.slice_s;
    const int slice = std::clamp(static_cast<int>(std::floor(rel)), 0, in.slices - 1);
    // Created at the slice's start where its trajectory puts it then (>= 0 up to rounding).
    const EntryState at = Ballistic(e, (in.t0_s + slice * in.slice_s) - e.t_s);
    plan.class_of_pid.push_back(sp.class_index);
    plan.per_slice[static_cast<std::size_t>(slice)].push_back(
        {static_cast<std::int64_t>(plan.class_of_pid.size()), ClassType(sp.class_index),
         2.0 * e.r_m, at.x, at.v});
  }
  return plan;
}

}  // namespace sampleline::dem::liggghts
