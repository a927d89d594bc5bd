#pragma once

// Cut sequences read back from an LCM log, for `sampleline check-timing --log`.

#include <cstdint>
#include <string>
#include <vector>

#include "messaging/replay.h"
#include "plant_models/checks/checks.h"

namespace sampleline::twin {

struct LogTimelines {
  /// The cycles to check, in cycle order.
  std::vector<plant::CycleTimeline> timelines;
  /// 0-based cycles after the last one the recording summarises, left out of the checks
  /// because the recording is incomplete (their verdicts would judge missing data).
  std::vector<int> unchecked_cycles;
  messaging::RecordingAssessment recording;  // kComplete or kIncomplete (never kNot...)
  std::string reading;                       // messaging::DescribeReading
};

/// Vezin increments a log may carry in all: a year of 10-minute cycles at 20 a cycle is
/// about 1e6. Bounds the timelines kept (24 B an increment, ~100 MB) whatever the log's
/// length, with the cycle bound (messaging::kMaxLogCycle).
inline constexpr std::uint64_t kMaxLogIncrements = 4'000'000;

/// Reads an LCM log with our types (the twin's own, or plant instrumentation publishing
/// the same types) and rebuilds its cycles' timelines with plant::TimelineRecorder.
/// @throws std::invalid_argument if the log cannot be read, is not a sampleline recording
/// (empty, not an LCM log, no channel under the prefix: says what was found), or carries a
/// cycle field out of range (says which record, byte, channel and value) or more than
/// `max_increments` vezin increments (says where the first one over is). Streams the log:
/// memory is that of the timelines, not of the log (issue 33).
LogTimelines TimelinesFromLog(const std::string& path,
                              const std::string& channel_prefix = "SAMPLELINE_",
                              std::uint64_t max_increments = kMaxLogIncrements);

}  // namespace sampleline::twin
