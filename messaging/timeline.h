#pragma once

// Recorded messages -> the per-cycle timelines the plant's timing checks take
// (plant_models/checks/checks.h), for `sampleline check-timing --log LOG`:
//
//   const RecordedLog log = ReadRecordedLog(path);
//   const auto verdicts = plant::CheckTiming(TimelinesFromMessages(log.messages),
//                                            plant::TimingGeometry::FromConfig(config));
//
// Works on a log the twin wrote and on one that plant instrumentation published with our
// types: whatever a source did not send stays unset and the checks say so.

#include <vector>

#include "messaging/decoder.h"
#include "plant_models/checks/checks.h"

namespace sampleline::messaging {

/// One timeline per cycle seen, in cycle order. Sources per field:
/// - primary: primary_cut_t (command = start_s, park = end_s);
/// - vezin start / stop / park and park angle: vezin_phase_t, else cycle_summary_t;
/// - pile head and tail: cycle_summary_t only (both 0 there means none arrived: the line
///   reports an absent time as 0, and no material reaches the vezin at t = 0);
/// - increments: vezin_cut_t, in recorded order.
/// A repeated message (the same cycle's phase twice) keeps the first.
std::vector<plant::CycleTimeline> TimelinesFromMessages(
    const std::vector<DecodedMessage>& messages);

}  // namespace sampleline::messaging
