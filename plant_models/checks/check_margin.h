#pragma once

// How far a check of one cycle was from its limit (issue 27 item 2): positive when it
// passed with room to spare, negative when it failed (or warned) by that much, in the
// check's own unit. Over many cycles the distribution of a check's margin says how close
// the plant runs to failing it, which its pass/fail count alone does not.
//
//   increment_head_after_vezin_start  head - vezin start (s)
//   vezin_at_speed_at_head            head - (vezin start + rotor settle time) (s)
//   increment_tail_before_vezin_stop  the nearer of stop - tail and tail - start (s)
//   cycles_do_not_overlap             next cut - cycle end (s)
//   primary_constant_speed            slower edge speed - full speed's lower bound (m/s)
//   vezin_constant_speed              slowest increment - full speed's lower bound (m/s)
//   min_increments_per_primary        increments - the minimum (count)
//
// Other checks (the park, the overflow checks, increment_in_vezin_window) have none.

#include <optional>
#include <string>

#include "plant_models/line_events.h"

namespace sampleline::plant {

/// The margin of `check` from its figures; none for a rule without one (above).
std::optional<double> CheckMargin(const CheckResult& check);

/// The unit of `rule`'s margin ("s", "m/s", "increments"), "" for a rule without one.
std::string CheckMarginUnit(const std::string& rule);

}  // namespace sampleline::plant
