#include "messaging/replay.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <variant>

#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"

namespace sampleline::messaging {

ReplayStats ReplayLog(const std::string& path, double speed, Bus* bus, const ReplayPacing& pacing) {
  LogReader reader(path);
  ReplayStats stats;
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<LogPacer> pacer;
  if (speed > 0.0) pacer.emplace(speed, pacing.max_gap_s);
  std::optional<std::int64_t> first_us;
  std::int64_t last_us = 0;
  while (std::optional<LogRecord> record = reader.Next()) {
    if (!first_us) first_us = record->timestamp_us;
    last_us = record->timestamp_us;
    if (pacer) {
      const std::uint64_t capped_before = pacer->gaps_capped();
      const double due_s = pacer->DueSeconds(record->timestamp_us);
      if (pacer->gaps_capped() != capped_before && pacing.on_gap_capped) {
        pacing.on_gap_capped(pacer->last_wait_asked_s());
      }
      std::this_thread::sleep_until(wall_start +
                                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(due_s)));
    }
    if (!bus->Publish(record->channel, record->data)) ++stats.bus_failures;
    ++stats.messages;
  }
  if (first_us) stats.log_span_s = MicrosBetween(*first_us, last_us) * 1e-6;
  if (pacer) {
    stats.gaps_capped = pacer->gaps_capped();
    stats.longest_gap_s = pacer->longest_gap_s();
  }
  stats.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return stats;
}

ReplayStats ReplayLog(const std::string& path, double speed, const std::string& url,
                      const ReplayPacing& pacing) {
  LcmBus bus(url);
  return ReplayLog(path, speed, &bus, pacing);
}

RecordedLog ReadRecordedLog(const std::string& path, std::string_view prefix, bool keep_messages) {
  RecordedLog kept;
  RecordedLog log =
      ReadRecordedLog(path, prefix, [&kept, keep_messages](const DecodedMessage& message) {
        if (keep_messages) kept.messages.push_back(message);
      });
  log.messages = std::move(kept.messages);
  return log;
}

RecordedLog ReadRecordedLog(const std::string& path, std::string_view prefix,
                            const std::function<void(const DecodedMessage&)>& on_message) {
  LogReader reader(path);
  Decoder decoder(prefix);
  RecordedLog log;
  log.file_bytes = reader.file_bytes();
  log.starts_with_record = reader.starts_with_record();
  {
    std::ifstream head(path, std::ios::binary);
    char bytes[24] = {};
    head.read(bytes, sizeof(bytes));
    for (std::streamsize i = 0; i < head.gcount(); ++i) {
      const auto c = static_cast<unsigned char>(bytes[i]);
      if (c >= 0x20 && c < 0x7f && c != '\\') {
        log.first_bytes.push_back(static_cast<char>(c));
      } else {
        static constexpr char kHex[] = "0123456789abcdef";
        log.first_bytes += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
      }
    }
  }
  constexpr std::size_t kNamesKept = 5;
  const std::string& ours = decoder.channels().prefix();
  while (std::optional<LogRecord> record = reader.Next()) {
    ++log.records;
    if (record->channel.compare(0, ours.size(), ours) != 0) {
      ++log.other_channels;
      if (log.other_channel_names.size() < kNamesKept &&
          std::find(log.other_channel_names.begin(), log.other_channel_names.end(),
                    record->channel) == log.other_channel_names.end()) {
        log.other_channel_names.push_back(record->channel);
      }
      continue;
    }
    std::optional<DecodedMessage> message =
        decoder.Decode(record->channel, record->data, record->timestamp_us);
    if (!message) continue;
    message->record = static_cast<std::int64_t>(record->index);
    message->offset = static_cast<std::int64_t>(record->offset);
    if (const auto* status = std::get_if<lcmt::twin_status_t>(&message->message)) {
      log.has_status = true;
      log.ended = log.ended || status->state == lcmt::twin_status_t::STATE_ENDED;
    }
    on_message(*message);
  }
  log.counters = decoder.counters();
  log.damage = reader.damage();
  return log;
}

std::string DescribeReading(const RecordedLog& log) {
  const DecoderCounters& c = log.counters;
  std::ostringstream s;
  s << log.records << " record(s); " << c.decoded << " message(s) read";
  const std::uint64_t unreadable =
      c.too_short + c.wrong_fingerprint + c.malformed + c.trailing_bytes;
  s << ", " << unreadable << " could not be read";
  if (unreadable != 0) {
    s << " (malformed " << c.malformed << ", wrong type " << c.wrong_fingerprint << ", too short "
      << c.too_short << ", trailing bytes " << c.trailing_bytes << "; last: " << c.last_problem
      << ")";
  }
  if (c.foreign != 0) s << ", " << c.foreign << " on unknown channels under our prefix";
  if (log.other_channels != 0) s << ", " << log.other_channels << " on other channels";
  return s.str();
}

RecordingAssessment AssessRecording(const RecordedLog& log, const std::string& path,
                                    std::string_view prefix) {
  RecordingAssessment out;
  const std::string name = "\"" + path + "\"";
  if (log.file_bytes == 0) {
    return {RecordingState::kNotARecording, name + " is empty (0 bytes): not an LCM log"};
  }
  if (!log.starts_with_record) {
    return {RecordingState::kNotARecording,
            name + " is not an LCM log: it starts with \"" + log.first_bytes +
                "\", not the event-log sync word \\xed\\xa1\\xda\\x01"};
  }
  if (log.counters.received == 0 && !log.damage.truncated) {
    std::string names;
    for (const std::string& n : log.other_channel_names) names += (names.empty() ? "" : ", ") + n;
    return {RecordingState::kNotARecording,
            name + " is an LCM log of " + std::to_string(log.records) +
                " record(s) with no channel under the prefix " + std::string(prefix) +
                (names.empty() ? ""
                               : " (channels: " + names +
                                     (log.other_channel_names.size() >= 5 ? ", ..." : "") + ")") +
                ": not a sampleline recording"};
  }
  std::vector<std::string> missing;
  if (log.damage.damaged()) missing.push_back("the log is " + log.damage.Report());
  const DecoderCounters& c = log.counters;
  const std::uint64_t unreadable =
      c.too_short + c.wrong_fingerprint + c.malformed + c.trailing_bytes;
  if (unreadable != 0) {
    missing.push_back(std::to_string(unreadable) + " of " + std::to_string(c.received) +
                      " message(s) under " + std::string(prefix) +
                      " could not be read (last: " + c.last_problem + ")");
  }
  if (log.has_status && !log.ended) {
    missing.push_back("the twin's end-of-run status (state \"ended\") is not in it");
  }
  if (missing.empty()) return out;
  out.state = RecordingState::kIncomplete;
  for (const std::string& m : missing) out.text += (out.text.empty() ? "" : "; ") + m;
  return out;
}

}  // namespace sampleline::messaging
