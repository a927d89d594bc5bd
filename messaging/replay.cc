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

ReplayStats ReplayLog(const std::string& path, double speed, Bus* bus) {
  LogReader reader(path);
  ReplayStats stats;
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<std::int64_t> first_us;
  std::int64_t last_us = 0;
  while (std::optional<LogRecord> record = reader.Next()) {
    if (!first_us) first_us = record->timestamp_us;
    last_us = record->timestamp_us;
    if (speed > 0.0) {
      const double due_s = static_cast<double>(record->timestamp_us - *first_us) * 1e-6 / speed;
      std::this_thread::sleep_until(wall_start +
                                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(due_s)));
    }
    if (!bus->Publish(record->channel, record->data)) ++stats.bus_failures;
    ++stats.messages;
  }
  if (first_us) stats.log_span_s = static_cast<double>(last_us - *first_us) * 1e-6;
  stats.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return stats;
}

ReplayStats ReplayLog(const std::string& path, double speed, const std::string& url) {
  LcmBus bus(url);
  return ReplayLog(path, speed, &bus);
}

RecordedLog ReadRecordedLog(const std::string& path, std::string_view prefix, bool keep_messages) {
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
    if (keep_messages) log.messages.push_back(std::move(*message));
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

namespace {

std::optional<std::int32_t> CycleOf(const Message& message) {
  return std::visit(
      [](const auto& m) -> std::optional<std::int32_t> {
        if constexpr (requires { m.cycle; }) {
          return m.cycle;
        } else {
          return std::nullopt;
        }
      },
      message);
}

}  // namespace

void CheckCycleFields(const std::vector<DecodedMessage>& messages) {
  for (const DecodedMessage& m : messages) {
    const std::optional<std::int32_t> cycle = CycleOf(m.message);
    if (!cycle || (*cycle >= 0 && *cycle < kMaxLogCycle)) continue;
    std::string where = m.record >= 0 ? "record " + std::to_string(m.record + 1) + " at byte " +
                                            std::to_string(m.offset) + ", "
                                      : std::string();
    throw std::invalid_argument(where + "channel " + m.channel + ": cycle " +
                                std::to_string(*cycle) + " out of range (a 0-based index, 0 to " +
                                std::to_string(kMaxLogCycle - 1) + ")");
  }
}

FeedStats FeedToObserver(const std::vector<DecodedMessage>& messages,
                         plant::LineObserver* observer) {
  CheckCycleFields(messages);
  FeedStats stats;
  const lcmt::vezin_cut_t* pending_cut = nullptr;
  auto flush_cut = [&] {
    if (pending_cut == nullptr) return;
    observer->OnVezinIncrement(ToEvent(*pending_cut, nullptr));
    ++stats.vezin_increments;
    ++stats.cuts_without_result;
    pending_cut = nullptr;
  };
  for (const DecodedMessage& m : messages) {
    if (const auto* result = std::get_if<lcmt::increment_result_t>(&m.message)) {
      if (pending_cut != nullptr && pending_cut->cycle == result->cycle &&
          pending_cut->index == result->index) {
        observer->OnVezinIncrement(ToEvent(*pending_cut, result));
        ++stats.vezin_increments;
        pending_cut = nullptr;
      } else {
        flush_cut();
        ++stats.results_without_cut;
      }
      continue;
    }
    flush_cut();
    std::visit(
        [&](const auto& msg) {
          using T = std::decay_t<decltype(msg)>;
          if constexpr (std::is_same_v<T, lcmt::primary_cut_t>) {
            observer->OnPrimaryCut(ToEvent(msg));
            ++stats.primary_cuts;
          } else if constexpr (std::is_same_v<T, lcmt::vezin_phase_t>) {
            const kernel::SimTime time = kernel::SimTime::FromMicros(msg.utime);
            ++stats.vezin_phases;
            switch (msg.phase) {
              case lcmt::vezin_phase_t::PHASE_START:
                observer->OnVezinStart(time, msg.cycle);
                break;
              case lcmt::vezin_phase_t::PHASE_STOP:
                observer->OnVezinStop(time, msg.cycle);
                break;
              case lcmt::vezin_phase_t::PHASE_PARK:
                observer->OnVezinPark(time, msg.cycle, msg.park_angle_rad);
                break;
              default:
                --stats.vezin_phases;  // an unknown phase from a newer publisher: skip
                break;
            }
          } else if constexpr (std::is_same_v<T, lcmt::vezin_cut_t>) {
            pending_cut = &msg;
          } else if constexpr (std::is_same_v<T, lcmt::cycle_summary_t>) {
            observer->OnCycleSummary(ToEvent(msg));
            ++stats.cycle_summaries;
          } else if constexpr (std::is_same_v<T, lcmt::station_state_t>) {
            observer->OnStationState(ToEvent(msg));
            ++stats.station_states;
          } else if constexpr (std::is_same_v<T, lcmt::pile_profile_t>) {
            observer->OnPileProfile(ToEvent(msg));
            ++stats.pile_profiles;
          } else if constexpr (std::is_same_v<T, lcmt::alarm_t>) {
            observer->OnAlarm(ToEvent(msg));
            ++stats.alarms;
          }
          // twin_status_t: not a line event.
        },
        m.message);
  }
  flush_cut();
  return stats;
}

}  // namespace sampleline::messaging
