#pragma once

// Recorded logs: republishing them (sampleline replay) and reading them back into the
// line's event sequence (sampleline check-timing --log).

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "messaging/bus.h"
#include "messaging/channels.h"
#include "messaging/decoder.h"
#include "messaging/log_file.h"
#include "messaging/log_pacer.h"
#include "messaging/observer_feed.h"
#include "plant_models/checks/checks.h"
#include "plant_models/line_events.h"

namespace sampleline::messaging {

struct ReplayStats {
  std::uint64_t messages = 0;      // republished
  std::uint64_t bus_failures = 0;  // refused by the transport
  double log_span_s = 0.0;         // last minus first log timestamp, s
  double wall_s = 0.0;             // how long the replay took, s
  std::uint64_t gaps_capped = 0;   // waits cut to max_gap_s (LogPacer)
  double longest_gap_s = 0.0;      // the longest of them before the cut, wall s
};

/// How a replay keeps the recorded pace.
struct ReplayPacing {
  /// The longest wait between two records, wall seconds (> 0).
  double max_gap_s = kDefaultMaxGapS;
  /// Called when a wait is cut to max_gap_s, with the wait the log asked for (wall s).
  std::function<void(double asked_s)> on_gap_capped;
};

/// Republishes every event of the log at `path` on `bus`, on its recorded channel, in file
/// order. `speed` > 0 keeps the recorded spacing divided by `speed` (1: as recorded; the
/// twin's own logs are stamped in simulated time, so 1 is the plant's pace), no wait longer
/// than `pacing.max_gap_s`; `speed` <= 0 sends as fast as possible. The same as
/// `lcm-logplayer --speed=K LOG`, with the gaps capped.
/// @throws std::invalid_argument if the log cannot be opened.
ReplayStats ReplayLog(const std::string& path, double speed, Bus* bus,
                      const ReplayPacing& pacing = {});
/// The same on a new LcmBus for `url` ("" for LCM's default).
ReplayStats ReplayLog(const std::string& path, double speed, const std::string& url,
                      const ReplayPacing& pacing = {});

/// A log decoded: every message of our catalogue in file order, and what did not decode.
struct RecordedLog {
  std::uint64_t file_bytes = 0;
  bool starts_with_record = false;   // the file begins with the event-log sync word
  std::string first_bytes;           // the first bytes, printable, for "what was found"
  std::uint64_t records = 0;         // complete records in the file
  std::uint64_t other_channels = 0;  // records outside our prefix (skipped, not counted bad)
  std::vector<std::string> other_channel_names;  // the first few distinct ones
  std::vector<DecodedMessage> messages;          // empty if read without keeping them
  DecoderCounters counters;  // every record under our prefix went through the decoder
  LogDamage damage;          // what the reader met: skipped bytes, a cut-short end
  bool has_status = false;   // a twin_status_t was recorded: the twin publishes one at
  bool ended = false;        // the end of every run, with state "ended"
};

/// Reads and decodes a log (lcm-logger's, lcm-logplayer-fed, or the twin's own), with
/// LogReader's caps. `keep_messages` false: counts only (replay's check of a log).
/// @throws std::invalid_argument if it cannot be opened.
RecordedLog ReadRecordedLog(const std::string& path,
                            std::string_view prefix = kDefaultChannelPrefix,
                            bool keep_messages = true);
/// The same, handing each decoded message to `on_message` in file order and keeping none:
/// memory independent of the log's length (check-timing --log, issue 33).
RecordedLog ReadRecordedLog(const std::string& path, std::string_view prefix,
                            const std::function<void(const DecodedMessage&)>& on_message);

/// What a log is, for check-timing --log and replay (issue #15).
enum class RecordingState {
  kNotARecording,  // empty, not an LCM log, or an LCM log with no channel under our prefix
  kIncomplete,     // cut short, damaged, messages that do not decode, or no end of run
  kComplete,
};
struct RecordingAssessment {
  RecordingState state = RecordingState::kComplete;
  std::string text;  // what was found (not a recording) or what is missing (incomplete)
};
RecordingAssessment AssessRecording(const RecordedLog& log, const std::string& path,
                                    std::string_view prefix = kDefaultChannelPrefix);
/// "R record(s); D message(s) read, U could not be read (...)" for a report line.
std::string DescribeReading(const RecordedLog& log);

}  // namespace sampleline::messaging
