#pragma once

// The Bullet particle stage behind plant::CutterPassModel (issue #5, docs/dem.md).
//
// One pass, in order:
//   1. material still in flight after the previous pass of this cutter is put to reject
//      (between passes the cutter is out of the stream for most of a turn);
//   2. the stream over the window becomes real particles (stream_generator.h: whole spheres
//      of their class's mass, the part of a particle left over carried to the next pass)
//      that enter the domain injection_height above the knife edges, in free fall from the
//      drop height;
//   3. particles resting on the lips after earlier passes are put back on the lips (cutter
//      frame), moving with the cutter;
//   4. fixed steps: the lips (kinematic) follow the plant's motion samples, new particles
//      enter at their times, Bullet steps once, and every particle whose centre is below
//      the lip bottom is classified (throat: sample; elsewhere: reject) and removed;
//   5. after the window (plus the time to fall through the lips) stepping goes on until
//      every particle left is at rest relative to the cutter (or settle_max_s has passed);
//      those at rest are resting on the lips and kept for the next pass, the others are in
//      flight.
// Steps 1 and 2's stream, the counts and the conservation checks are the pass ledger's
// (pass_ledger.h), shared with the LIGGGHTS engine; this stage moves the particles.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "LinearMath/btTransform.h"
#include "dem/bullet_globals.h"
#include "dem/contact_law.h"
#include "dem/dem_config.h"
#include "dem/pass_ledger.h"
#include "dem/pass_leftovers.h"
#include "dem/task_scheduler.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::dem {

/// What one pass cost and how the world behaved (tests and the benchmark read it).
struct PassDiagnostics {
  std::int64_t steps = 0;
  std::int64_t particle_steps = 0;
  std::int64_t particles_generated = 0;
  std::int64_t injection_redraws = 0;  // overlapping entry positions drawn again
  std::int64_t max_active = 0;
  std::int64_t max_broadphase_pairs = 0;
  double max_wall_penetration_fraction = 0.0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  /// The particles still simulated at the end (resting and in flight), pass_leftovers.h.
  std::vector<LeftParticle> left;
};

struct RestingParticle {
  std::int64_t id = 0;
  int class_index = 0;
  btTransform local;  // in the cutter frame
};

/// Owns Bullet's process-wide globals (bullet_globals.h) for its lifetime: one model alive
/// at a time per process.
class BulletPassModel : public plant::CutterPassModel {
 public:
  /// @throws std::invalid_argument on a bad configuration (threads, time step).
  /// @throws std::logic_error while another BulletPassModel (or BulletGlobals) is alive.
  explicit BulletPassModel(DemConfig config = {});

  std::string name() const override { return "dem"; }
  plant::CutterPassResult Pass(const plant::CutterPassRequest& request) override;
  /// The cycle of `kind`'s cutter ends (the vezin parks out of the stream): the spheres in
  /// flight fall to reject; those resting on the parked cutter (blade tops, chute) and the
  /// stream's part-sphere remainders stay, carried over into the next cycle's first pass.
  plant::CycleEndResult EndCycle(plant::CutterKind kind, std::size_t class_count) override;

  const DemConfig& config() const { return config_; }
  const PassDiagnostics& last_diagnostics() const { return diagnostics_; }
  /// Particles resting on this kind of cutter's lips now.
  const std::vector<RestingParticle>& resting(plant::CutterKind kind) const;

 private:
  DemConfig config_;
  std::unique_ptr<const ContactLaw> law_;
  std::unique_ptr<DemTaskScheduler> scheduler_;
  BulletGlobals globals_;     // after the scheduler it installs: ends before it
  PassLedger ledger_{"dem"};  // the passes' books: counts, remainders, checks (pass_ledger.h)
  std::map<plant::CutterKind, std::vector<RestingParticle>> resting_;
  PassDiagnostics diagnostics_;
};

}  // namespace sampleline::dem
