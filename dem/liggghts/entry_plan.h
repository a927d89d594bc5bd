#pragma once

// Where and when the stream's particles enter the LIGGGHTS domain: the same entry as the
// Bullet stage (bullet_pass_model.cc, step 2): the stream generator's particles (same seed,
// same random stream) enter injection_height above the knife edges on their own
// trajectories (stream_generator.h, StateAbove: with the head-pulley stream, the horizontal
// speed they left the pulley with; with the uniform footprint, vertical free fall from the
// drop height), an entry point that overlaps a particle already there drawn again from the
// stream's redraw stream at the same height with the same velocity. What differs is only
// how they are handed to the engine: LIGGGHTS takes particles between `run` commands, so
// each is created at the start of the slice in which it enters, where its ballistic
// trajectory puts it then (position and velocity exact: it reaches the entry plane at its
// own time in the Bullet stage's state; LIGGGHTS' velocity Verlet integrates free flight
// under gravity exactly).

#include <cstdint>
#include <vector>

#include "dem/cutter.h"
#include "dem/liggghts/pass_script.h"
#include "dem/pass_ledger.h"
#include "dem/stream_generator.h"
#include "kernel/random.h"

namespace sampleline::dem::liggghts {

// EntryKinematics and EntryFor, the free fall to the entry plane: pass_ledger.h (both
// engines).

/// A stream particle's entry: time, world position and velocity, its radius, and the time
/// from there to its crossing of the knife plane.
struct EntryState {
  double t_s = 0.0;
  double lead_s = 0.0;
  double r_m = 0.0;
  Point3 x{};
  Point3 v{};
};

/// The state in which the Bullet stage injects `particle` (z_entry above the knife plane).
EntryState StreamEntry(const CutterModel& cutter, const StreamParticle& particle, double z_entry_m);
/// Free flight under gravity from `e` for dt (either sign).
EntryState Ballistic(const EntryState& e, double dt_s);

/// A particle at rest on the lips from an earlier pass, in the cutter frame.
struct HeldParticle {
  int class_index = 0;
  Point3 local{};
};

struct EntryPlanInput {
  const GeneratedStream* stream = nullptr;
  const std::vector<HeldParticle>* held = nullptr;  // put back at the pass start
  const CutterModel* cutter = nullptr;
  const MotionPath* path = nullptr;
  const plant::StreamDescription* description = nullptr;
  std::vector<double> diameters_m;
  EntryKinematics entry;
  double t0_s = 0.0;
  double slice_s = 0.0;
  int slices = 0;
};

struct EntryPlan {
  /// Per slice, the particles created before it runs; pid 1..held are the held particles,
  /// then the stream's in its order.
  std::vector<std::vector<ScriptParticle>> per_slice;
  std::vector<int> class_of_pid;  // index pid - 1
  std::int64_t redraws = 0;
};

/// @param redraw_rng the stream's redraw stream ("dem.stream.redraw").
EntryPlan PlanEntries(const EntryPlanInput& in, kernel::RandomEngine& redraw_rng);

inline Point3 ToPoint(const btVector3& v) {
  return {static_cast<double>(v.x()), static_cast<double>(v.y()), static_cast<double>(v.z())};
}
inline btVector3 ToBt(const Point3& p) {
  return btVector3(static_cast<btScalar>(p[0]), static_cast<btScalar>(p[1]),
                   static_cast<btScalar>(p[2]));
}

}  // namespace sampleline::dem::liggghts
