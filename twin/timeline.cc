#include "twin/timeline.h"

#include <algorithm>
#include <stdexcept>
#include <variant>

namespace sampleline::twin {

LogTimelines TimelinesFromLog(const std::string& path, const std::string& channel_prefix) {
  const messaging::RecordedLog log = messaging::ReadRecordedLog(path, channel_prefix);
  LogTimelines out;
  out.recording = messaging::AssessRecording(log, path, channel_prefix);
  if (out.recording.state == messaging::RecordingState::kNotARecording) {
    throw std::invalid_argument(out.recording.text);
  }
  out.reading = messaging::DescribeReading(log);
  try {
    messaging::CheckCycleFields(log.messages);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("LCM log \"" + path + "\": " + e.what());
  }
  plant::TimelineRecorder recorder;
  messaging::FeedToObserver(log.messages, &recorder);
  std::vector<plant::CycleTimeline> all = recorder.timelines();
  int last_summarised = -1;
  bool summarises = log.has_status;  // the twin summarises every cycle it finishes
  for (const messaging::DecodedMessage& m : log.messages) {
    if (const auto* s = std::get_if<messaging::lcmt::cycle_summary_t>(&m.message)) {
      last_summarised = std::max(last_summarised, s->cycle);
      summarises = true;
    }
  }
  // A recording cut short ends inside a cycle: check only the cycles it summarises (if its
  // source summarises cycles: plant instrumentation may publish cut times only).
  const bool cut = out.recording.state == messaging::RecordingState::kIncomplete && summarises;
  for (plant::CycleTimeline& t : all) {
    if (cut && t.cycle > last_summarised) {
      out.unchecked_cycles.push_back(t.cycle);
    } else {
      out.timelines.push_back(std::move(t));
    }
  }
  return out;
}

}  // namespace sampleline::twin
