#pragma once

// Decoding what arrives on our channels, robustly: a message that fails to decode (wrong
// fingerprint, truncated, malformed) or an unknown channel under our prefix is counted and
// reported, never fatal.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <variant>

#include "messaging/bus.h"
#include "messaging/channels.h"
#include "messaging/codec.h"
#include "messaging/sequence_tracker.h"

namespace sampleline::messaging {

using Message = std::variant<lcmt::primary_cut_t, lcmt::vezin_phase_t, lcmt::vezin_cut_t,
                             lcmt::increment_result_t, lcmt::cycle_summary_t, lcmt::station_state_t,
                             lcmt::pile_profile_t, lcmt::alarm_t, lcmt::twin_status_t>;

/// A message that decoded, with where and when it was received.
struct DecodedMessage {
  std::string channel;
  MessageKind kind = MessageKind::kTwinStatus;
  Message message;
  std::int64_t utime = 0;       // the message's simulated time, us
  std::int64_t seq = 0;         // the message's sequence number
  std::int64_t recv_utime = 0;  // wall clock at reception, or the log timestamp, us
  /// Who sent it (udpm: source address and port, Bus::current_sender); 0 from a log.
  std::uint64_t sender = 0;
  /// Read from a log: the record's number in the file (from 0) and its byte offset, for
  /// located errors; -1 for a message received live.
  std::int64_t record = -1;
  std::int64_t offset = -1;
};

/// Distinct channels a Decoder counts messages of (each station and belt has its own).
inline constexpr std::size_t kMaxCountedChannels = 1024;

struct DecoderCounters {
  std::uint64_t received = 0;  // every message handed to the decoder
  std::uint64_t decoded = 0;
  std::uint64_t foreign = 0;  // channel under our prefix but not in the catalogue
  std::uint64_t too_short = 0;
  std::uint64_t wrong_fingerprint = 0;
  std::uint64_t malformed = 0;  // truncated or impossible lengths
  std::uint64_t trailing_bytes = 0;
  /// Sequence numbers skipped (a subscriber to all our channels sees every seq once, in
  /// order: a gap is a lost message), seen going backwards (reordered or duplicated), and
  /// forward steps too large to be losses; per sender, summed, saturating
  /// (sequence_tracker.h).
  std::uint64_t seq_missing = 0;
  std::uint64_t seq_backwards = 0;
  std::uint64_t seq_jumps = 0;
  /// Sequence number of the first decoded message (every run starts at 0), -1 before.
  std::int64_t first_seq = -1;
  std::array<std::uint64_t, kMessageKindCount> per_kind{};
  /// Decoded messages per channel, for at most kMaxCountedChannels distinct channels;
  /// messages on further channels are counted in uncounted_channel_messages.
  std::map<std::string, std::uint64_t> per_channel;
  std::uint64_t uncounted_channel_messages = 0;
  std::string last_problem;  // the latest failure, for a report

  std::uint64_t rejected() const {
    return foreign + too_short + wrong_fingerprint + malformed + trailing_bytes;
  }
};

/// Classifies and decodes raw messages of one channel prefix.
class Decoder {
 public:
  explicit Decoder(std::string_view prefix = kDefaultChannelPrefix);

  /// The decoded message, or nullopt (counted) if it is foreign or does not decode.
  /// `sender` keys the sequence accounting. Never throws on any input bytes.
  std::optional<DecodedMessage> Decode(const std::string& channel,
                                       std::span<const std::uint8_t> data, std::int64_t recv_utime,
                                       std::uint64_t sender = 0);

  const DecoderCounters& counters() const { return counters_; }
  const Channels& channels() const { return channels_; }
  const SequenceTracker& sequence() const { return sequence_; }
  /// One line: "received R, decoded D, rejected X (foreign F, fingerprint P, ...)".
  std::string Report() const;

 private:
  Channels channels_;
  DecoderCounters counters_;
  SequenceTracker sequence_;
};

/// Subscribes to every channel under a prefix on a bus and hands decoded messages to a
/// callback. Bad traffic is counted (counters()) and otherwise ignored.
class Subscriber {
 public:
  using Callback = std::function<void(const DecodedMessage&)>;

  /// `bus` must outlive the Subscriber. The callback may be empty (count only).
  Subscriber(Bus* bus, std::string_view prefix, Callback callback);
  ~Subscriber();
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  const DecoderCounters& counters() const { return decoder_.counters(); }
  std::string Report() const { return decoder_.Report(); }

 private:
  Bus* bus_;
  Decoder decoder_;
  Callback callback_;
  SubscriptionId subscription_ = 0;
};

/// Simulated time and sequence number of any message.
std::int64_t UtimeOf(const Message& message);
std::int64_t SeqOf(const Message& message);

}  // namespace sampleline::messaging
