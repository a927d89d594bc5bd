#pragma once

// What the timing geometry's closed forms say of one setting of a key (issue 27 item 3),
// before any simulation: the sampling rules of the configuration (plant_models/checks/,
// CheckSamplingRules, the predicted increments among them) and the cycle's prediction
// (PredictCycle: the burden's head and tail into the vezin feed from the belts' lengths and
// speeds), which decide the two window checks of a nominal cycle:
//
//   increment_head_after_vezin_start  holds when  head_after_cut > vezin.delay_s
//   increment_tail_before_vezin_stop  holds when  tail_after_cut < vezin.delay_s + vezin.run_s
//
// `window` brackets the window with them and refines its edges by simulation (window.h).

#include <string>
#include <vector>

#include "plant_models/checks/checks.h"
#include "scenarios/scenario.h"

namespace sampleline::twin {

struct PredictedSetting {
  double value = 0.0;
  /// The scenario refused the value (a cross-field check: a delay past the cut interval);
  /// `invalid` says why. Such a setting holds nothing.
  std::string invalid;
  std::vector<plant::CheckResult> rules;  // the configuration's sampling rules
  plant::CyclePrediction cycle;
  /// The checks predicted to fail: "sampling rule RULE" or "timing RULE".
  std::vector<std::string> failing;
};

/// "sampling rule RULE" / "timing RULE", as the window names a check.
std::string RuleCheckName(const std::string& rule);
std::string TimingCheckName(const std::string& rule);

/// `base` with `key` = `value` (plant units) through the closed forms; never throws for a
/// value the scenario refuses (`invalid` then).
PredictedSetting PredictSetting(const scenarios::Scenario& base, const std::string& key,
                                double value);

}  // namespace sampleline::twin
