#include "dem/liggghts/entry_plan.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "dem/contact_law.h"

namespace sampleline::dem::liggghts {

EntryKinematics EntryFor(double drop_height_m, double injection_height_m, double r_max_m) {
  const double g = kGravityMPerS2;
  EntryKinematics e;
  e.v_knife_m_per_s = std::sqrt(2.0 * g * drop_height_m);
  e.z_entry_m = std::min(injection_height_m + r_max_m, drop_height_m);
  const double v2 = e.v_knife_m_per_s * e.v_knife_m_per_s - 2.0 * g * e.z_entry_m;
  e.v_entry_m_per_s = std::sqrt(std::max(0.0, v2));
  e.entry_to_knife_s = (e.v_knife_m_per_s - e.v_entry_m_per_s) / g;
  return e;
}

EntryPlan PlanEntries(const EntryPlanInput& in, kernel::RandomEngine& redraw_rng) {
  const double g = kGravityMPerS2;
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

  // Stream particles in entry order; the ones still in free fall above the knife plane are
  // where their fall puts them, so a new entry point is checked against those (and against
  // the held particles, whose heap may reach the entry plane).
  struct Falling {
    double t_entry;
    Point3 x;
    double r;
  };
  std::vector<Falling> falling;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double depth = in.stream->slice_depth_m;
  for (const StreamParticle& sp : in.stream->particles) {
    const double t_entry = sp.cross_time_s - k.entry_to_knife_s;
    const double r = radius(sp.class_index);
    auto overlaps = [&](const Point3& x) {
      for (const Falling& f : falling) {
        const double dt = t_entry - f.t_entry;
        if (dt > k.entry_to_knife_s) continue;  // at or below the knife plane by now
        const double z = f.x[2] - (k.v_entry_m_per_s * dt + 0.5 * g * dt * dt);
        if (std::hypot(x[0] - f.x[0], x[1] - f.x[1], x[2] - z) < f.r + r) return true;
      }
      for (std::size_t i = 0; i < held_world.size(); ++i) {
        const Point3& h = held_world[i];
        const double rh = radius((*in.held)[i].class_index);
        if (std::hypot(x[0] - h[0], x[1] - h[1], x[2] - h[2]) < rh + r) return true;
      }
      return false;
    };
    Point3 x = ToPoint(in.cutter->StreamPoint(sp.s_m, sp.q_m, k.z_entry_m));
    for (int attempt = 0; attempt < 8 && overlaps(x); ++attempt) {
      ++plan.redraws;
      const double s = in.description->start_m + unit(redraw_rng) * in.description->width_m;
      x = ToPoint(in.cutter->StreamPoint(s, (unit(redraw_rng) - 0.5) * depth, k.z_entry_m));
    }
    falling.push_back({t_entry, x, r});
    // Keep only the last few hundred falling ones: older ones are far below.
    if (falling.size() > 512) falling.erase(falling.begin(), falling.begin() + 256);

    const double rel = (t_entry - in.t0_s) / in.slice_s;
    const int slice = std::clamp(static_cast<int>(std::floor(rel)), 0, in.slices - 1);
    const double back = t_entry - (in.t0_s + slice * in.slice_s);  // >= 0 up to rounding
    Point3 at = x;
    at[2] = x[2] + k.v_entry_m_per_s * back - 0.5 * g * back * back;
    const Point3 v{0.0, 0.0, -(k.v_entry_m_per_s - g * back)};
    plan.class_of_pid.push_back(sp.class_index);
    plan.per_slice[static_cast<std::size_t>(slice)].push_back(
        {static_cast<std::int64_t>(plan.class_of_pid.size()), ClassType(sp.class_index), 2.0 * r,
         at, v});
  }
  return plan;
}

}  // namespace sampleline::dem::liggghts
