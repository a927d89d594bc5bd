#include "dem/bullet_globals.h"

#include <stdexcept>
#include <tuple>

#include "BulletCollision/BroadphaseCollision/btDbvtBroadphase.h"

namespace sampleline::dem {

std::atomic<bool> BulletGlobals::owned_{false};

BulletGlobalSettings BulletGlobalSettings::Current() {
  return {gContactBreakingThreshold, gDbvtMargin,
          gContactAddedCallback,     gContactProcessedCallback,
          gContactDestroyedCallback, gContactStartedCallback,
          gContactEndedCallback,     btGetTaskScheduler()};
}

BulletGlobals::BulletGlobals(const BulletGlobalSettings& settings) : settings_(settings) {
  bool expected = false;
  if (!owned_.compare_exchange_strong(expected, true)) {
    throw std::logic_error(
        "particle stage: Bullet's process-wide settings (contact thresholds, contact "
        "callbacks, task scheduler) are already owned by another particle stage in this "
        "process; run one particle stage (one dem pass model) at a time");
  }
  previous_ = BulletGlobalSettings::Current();
  Install(settings_);
}

BulletGlobals::~BulletGlobals() {
  Install(previous_);
  owned_.store(false);
}

void BulletGlobals::Install(const BulletGlobalSettings& s) {
  std::tie(gContactBreakingThreshold, gDbvtMargin, gContactAddedCallback, gContactProcessedCallback,
           gContactDestroyedCallback, gContactStartedCallback, gContactEndedCallback) =
      std::tie(s.contact_breaking_threshold, s.dbvt_margin, s.contact_added, s.contact_processed,
               s.contact_destroyed, s.contact_started, s.contact_ended);
  btSetTaskScheduler(s.task_scheduler);
}

}  // namespace sampleline::dem
