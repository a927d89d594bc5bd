#include "twin/timeline.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

namespace sampleline::twin {

LogTimelines TimelinesFromLog(const std::string& path, const std::string& channel_prefix,
                              std::uint64_t max_increments) {
  // Streamed: each message goes into the recorder as it is read and none is kept, so memory
  // does not grow with the log (a log at the 1 GB cap is ~99.8 % station states, which the
  // recorder ignores; issue 33).
  plant::TimelineRecorder recorder;
  messaging::ObserverFeed feed(&recorder);
  std::optional<std::string> bad_cycle;  // the first, reported after the assessment
  std::uint64_t increments = 0;
  int last_summarised = -1;
  bool summarises = false;
  const messaging::RecordedLog log =
      messaging::ReadRecordedLog(path, channel_prefix, [&](const messaging::DecodedMessage& m) {
        if (bad_cycle) return;  // nothing more is delivered: the log is refused
        bad_cycle = messaging::CycleFieldProblem(m);
        if (!bad_cycle && m.kind == messaging::MessageKind::kVezinCut &&
            ++increments > max_increments) {
          bad_cycle = "record " + std::to_string(m.record + 1) + " at byte " +
                      std::to_string(m.offset) + ": more than " + std::to_string(max_increments) +
                      " vezin increments in one log (a year of cycles has about 1000000)";
        }
        if (bad_cycle) return;
        if (const auto* s = std::get_if<messaging::lcmt::cycle_summary_t>(&m.message)) {
          last_summarised = std::max(last_summarised, s->cycle);
          summarises = true;
        }
        feed.Feed(m);
      });
  feed.Finish();
  LogTimelines out;
  out.recording = messaging::AssessRecording(log, path, channel_prefix);
  if (out.recording.state == messaging::RecordingState::kNotARecording) {
    throw std::invalid_argument(out.recording.text);
  }
  out.reading = messaging::DescribeReading(log);
  if (bad_cycle) throw std::invalid_argument("LCM log \"" + path + "\": " + *bad_cycle);
  summarises = summarises || log.has_status;  // the twin summarises every cycle it finishes
  // A recording cut short ends inside a cycle: check only the cycles it summarises (if its
  // source summarises cycles: plant instrumentation may publish cut times only).
  const bool cut = out.recording.state == messaging::RecordingState::kIncomplete && summarises;
  for (plant::CycleTimeline& t : recorder.timelines()) {
    if (cut && t.cycle > last_summarised) {
      out.unchecked_cycles.push_back(t.cycle);
    } else {
      out.timelines.push_back(std::move(t));
    }
  }
  return out;
}

}  // namespace sampleline::twin
