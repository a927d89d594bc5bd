#pragma once

// Whether a run sends station-state samples and the 1 s twin status (scenario key
// `state_samples`). They are for people watching a run live (the dashboard, lcm-spy):
// at the default 0.1 s, four stations make ~3 MB of log per 10-minute cycle, and a run
// that is only logged (a study, a week or a month of plant time) has no one to watch it.
// Such a run leaves the samples out and writes a status every minute instead
// (docs/outputs.md, "Long runs").

#include <string>

#include "scenarios/scenario.h"

namespace sampleline::twin {

/// The twin status period of a run without state samples (simulated s).
inline constexpr double kLoggedStatusPeriodS = 60.0;
/// ... and with them (the live period the dashboard expects).
inline constexpr double kLiveStatusPeriodS = 1.0;

/// "auto": on for a live run (a bus, or paced at K x real time) and when the scenario
/// gives state_sample_period_s itself (it asks for samples); off otherwise.
inline bool StateSamplesOn(const scenarios::Scenario& s, bool live) {
  if (s.state_samples == "on") return true;
  if (s.state_samples == "off") return false;
  return live || s.where.count("state_sample_period_s") > 0;
}

/// The scenario as this run runs it: no state samples scheduled when they are off.
inline scenarios::Scenario WithStateSampling(scenarios::Scenario s, bool live) {
  if (!StateSamplesOn(s, live)) s.line.state_sample_period_s = 0.0;
  return s;
}

inline double StatusPeriodS(const scenarios::Scenario& s, bool live) {
  return StateSamplesOn(s, live) ? kLiveStatusPeriodS : kLoggedStatusPeriodS;
}

}  // namespace sampleline::twin
