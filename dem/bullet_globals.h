#pragma once

// Bullet's process-wide state, owned by one particle stage at a time.
//
// Bullet keeps its contact thresholds (gContactBreakingThreshold, gDbvtMargin), its contact
// callbacks (gContactAddedCallback and the processed/destroyed/started/ended ones) and its
// task scheduler in globals. The stage needs its own values in all of them (particle_world.h:
// the mm scale, the per-pair contact law), and two stages in one process would silently
// share them. One BulletGlobals object installs the stage's values for its lifetime and
// restores what it found when it ends; while it lives, a second one is refused.

#include <atomic>

#include "BulletCollision/CollisionDispatch/btManifoldResult.h"
#include "BulletCollision/NarrowPhaseCollision/btPersistentManifold.h"
#include "LinearMath/btScalar.h"
#include "LinearMath/btThreads.h"

namespace sampleline::dem {

/// The values of every Bullet global the stage sets.
struct BulletGlobalSettings {
  btScalar contact_breaking_threshold = 0;  // Bullet length units
  btScalar dbvt_margin = 0;                 // Bullet length units
  ContactAddedCallback contact_added = nullptr;
  ContactProcessedCallback contact_processed = nullptr;
  ContactDestroyedCallback contact_destroyed = nullptr;
  ContactStartedCallback contact_started = nullptr;
  ContactEndedCallback contact_ended = nullptr;
  btITaskScheduler* task_scheduler = nullptr;  // null: none installed

  /// What the globals hold now.
  static BulletGlobalSettings Current();
  bool operator==(const BulletGlobalSettings&) const = default;
};

class BulletGlobals {
 public:
  /// Installs `settings`.
  /// @throws std::logic_error when another BulletGlobals is alive in this process.
  explicit BulletGlobals(const BulletGlobalSettings& settings);
  /// Restores the values found at construction.
  ~BulletGlobals();
  BulletGlobals(const BulletGlobals&) = delete;
  BulletGlobals& operator=(const BulletGlobals&) = delete;

  const BulletGlobalSettings& settings() const { return settings_; }
  /// True while some BulletGlobals is alive.
  static bool owned() { return owned_.load(); }

 private:
  static void Install(const BulletGlobalSettings& s);
  static std::atomic<bool> owned_;
  BulletGlobalSettings previous_;
  BulletGlobalSettings settings_;
};

}  // namespace sampleline::dem
