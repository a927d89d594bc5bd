#pragma once

// The bus's message types: lcm-gen's C++ classes of messaging/types/*.lcm (the top-level
// ones; each includes the types it nests), generated into the build tree, under the short
// name `lcmt` that the codec (codec.h) and the wire check (wire_check.cc) share.

#include "sampleline_lcm/alarm_t.hpp"
#include "sampleline_lcm/cycle_summary_t.hpp"
#include "sampleline_lcm/increment_result_t.hpp"
#include "sampleline_lcm/pile_profile_t.hpp"
#include "sampleline_lcm/primary_cut_t.hpp"
#include "sampleline_lcm/station_state_t.hpp"
#include "sampleline_lcm/twin_status_t.hpp"
#include "sampleline_lcm/vezin_cut_t.hpp"
#include "sampleline_lcm/vezin_phase_t.hpp"

namespace sampleline::messaging {

namespace lcmt = ::sampleline_lcm;

}  // namespace sampleline::messaging
