#pragma once

// A complete sweep's verdict for a person (issue 27 item 4), the lines the terminal prints
// after the sweep's files:
//
//   2 of 6 points fail: vezin.delay_s 125 s (3 checks), 130 s (3 checks)
//     vezin.delay_s 125 s: timing increment_head_after_vezin_start failed 4 of 4 cycles
//     (100 %; 95 % interval 39.76-100 %), ...
//
// A check that fails at every point is said once, up front, as not depending on the swept
// parameter(s) within the sweep's range, and the points are then counted by the checks
// besides it; a sweep whose points all pass says so.

#include <string>
#include <vector>

#include "twin/sweep_outcome.h"

namespace sampleline::twin {

/// "vezin.delay_s 125 s" (with a grid's second parameter: ", belts.belt_1.speed_cm_per_s
/// 3 cm/s"): point k's values with the schema's units.
std::string SweepPointLabel(const SweepOutcome& outcome, std::size_t k);

/// "timing increment_head_after_vezin_start failed 4 of 4 cycles (100 %; 95 % interval
/// 39.76-100 %)", a sampling rule "sampling rule vezin_speed_at_most_0.6 failed".
std::string DescribeFailedCheck(const SweepCheckTally& tally);

std::vector<std::string> SweepVerdictLines(const SweepOutcome& outcome);

}  // namespace sampleline::twin
