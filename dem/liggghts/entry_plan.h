#pragma once

// Where and when the stream's particles enter the LIGGGHTS domain: the same entry as the
// Bullet stage (bullet_pass_model.h, step 2): the stream generator's particles (same seed,
// same random stream) enter injection_height above the knife edges in free fall from the
// drop height, an entry point that overlaps a particle already there drawn again from the
// stream's redraw stream. What differs is only how they are handed to the engine: LIGGGHTS
// takes particles between `run` commands, so each is created at the start of the slice in
// which it enters, where its free fall puts it then (position and velocity exact).
// Not yet the same: with the head-pulley stream (dem.stream_model) the Bullet stage enters
// each particle on its own ballistic trajectory (stream_generator.h, StateAbove), with the
// horizontal speed it left the pulley with; here it enters in vertical free fall through
// the point where that trajectory crosses the knife plane (same crossing point and time,
// without the ~0.1 m/s horizontal component beside ~2.4 m/s down).

#include <cstdint>
#include <vector>

#include "dem/cutter.h"
#include "dem/liggghts/pass_script.h"
#include "dem/stream_generator.h"
#include "twin/kernel/random.h"

namespace sampleline::dem::liggghts {

/// Free fall from the chute to the entry plane and the knife plane (as the Bullet stage).
struct EntryKinematics {
  double z_entry_m = 0.0;         // height of the entry plane above the knife edges
  double v_entry_m_per_s = 0.0;   // downward speed there
  double v_knife_m_per_s = 0.0;   // downward speed at the knife plane
  double entry_to_knife_s = 0.0;  // from the entry plane to the knife plane
};

EntryKinematics EntryFor(double drop_height_m, double injection_height_m, double r_max_m);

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
