#include "messaging/decoder.h"

#include <sstream>
#include <utility>

namespace sampleline::messaging {
namespace {

template <class T>
DecodeError DecodeAs(std::span<const std::uint8_t> data, Message* out, std::string* problem) {
  T message{};
  const DecodeError error = Decode(data, &message, problem);
  if (error == DecodeError::kNone) *out = std::move(message);
  return error;
}

DecodeError DecodeKind(MessageKind kind, std::span<const std::uint8_t> data, Message* out,
                       std::string* problem) {
  switch (kind) {
    case MessageKind::kPrimaryCut:
      return DecodeAs<lcmt::primary_cut_t>(data, out, problem);
    case MessageKind::kVezinPhase:
      return DecodeAs<lcmt::vezin_phase_t>(data, out, problem);
    case MessageKind::kVezinCut:
      return DecodeAs<lcmt::vezin_cut_t>(data, out, problem);
    case MessageKind::kIncrementResult:
      return DecodeAs<lcmt::increment_result_t>(data, out, problem);
    case MessageKind::kCycleSummary:
      return DecodeAs<lcmt::cycle_summary_t>(data, out, problem);
    case MessageKind::kStationState:
      return DecodeAs<lcmt::station_state_t>(data, out, problem);
    case MessageKind::kPileProfile:
      return DecodeAs<lcmt::pile_profile_t>(data, out, problem);
    case MessageKind::kAlarm:
      return DecodeAs<lcmt::alarm_t>(data, out, problem);
    case MessageKind::kTwinStatus:
      return DecodeAs<lcmt::twin_status_t>(data, out, problem);
  }
  return DecodeError::kMalformed;
}

}  // namespace

std::int64_t UtimeOf(const Message& message) {
  return std::visit([](const auto& m) { return m.utime; }, message);
}

std::int64_t SeqOf(const Message& message) {
  return std::visit([](const auto& m) { return m.seq; }, message);
}

Decoder::Decoder(std::string_view prefix) : channels_(prefix) {}

std::optional<DecodedMessage> Decoder::Decode(const std::string& channel,
                                              std::span<const std::uint8_t> data,
                                              std::int64_t recv_utime, std::uint64_t sender) {
  ++counters_.received;
  const std::optional<MessageKind> kind = channels_.Classify(channel);
  if (!kind) {
    ++counters_.foreign;
    counters_.last_problem = "foreign channel " + channel;
    return std::nullopt;
  }
  DecodedMessage out;
  std::string problem;
  const DecodeError error = DecodeKind(*kind, data, &out.message, &problem);
  switch (error) {
    case DecodeError::kNone:
      break;
    case DecodeError::kTooShort:
      ++counters_.too_short;
      break;
    case DecodeError::kFingerprint:
      ++counters_.wrong_fingerprint;
      break;
    case DecodeError::kMalformed:
      ++counters_.malformed;
      break;
    case DecodeError::kTrailingBytes:
      ++counters_.trailing_bytes;
      break;
  }
  if (error != DecodeError::kNone) {
    counters_.last_problem = std::string(ToString(error)) + " message (" +
                             std::to_string(data.size()) + " bytes) on " + channel +
                             (problem.empty() ? "" : ": " + problem);
    return std::nullopt;
  }
  out.channel = channel;
  out.kind = *kind;
  out.utime = UtimeOf(out.message);
  out.seq = SeqOf(out.message);
  out.recv_utime = recv_utime;
  out.sender = sender;

  ++counters_.decoded;
  ++counters_.per_kind[static_cast<std::size_t>(*kind)];
  // Distinct channels are bounded: a flood of made-up STATE_* names must not grow the map.
  if (auto it = counters_.per_channel.find(channel); it != counters_.per_channel.end()) {
    ++it->second;
  } else if (counters_.per_channel.size() < kMaxCountedChannels) {
    counters_.per_channel.emplace(channel, 1);
  } else {
    ++counters_.uncounted_channel_messages;
  }
  // > 0: joined a running twin late, or lost the first.
  if (counters_.decoded == 1) counters_.first_seq = out.seq;
  sequence_.Observe(sender, out.seq);
  counters_.seq_missing = sequence_.totals().missing;
  counters_.seq_backwards = sequence_.totals().backwards;
  counters_.seq_jumps = sequence_.totals().jumps;
  return out;
}

std::string Decoder::Report() const {
  const DecoderCounters& c = counters_;
  std::ostringstream s;
  s << "received " << c.received << ", decoded " << c.decoded << ", rejected " << c.rejected()
    << " (foreign " << c.foreign << ", too short " << c.too_short << ", wrong fingerprint "
    << c.wrong_fingerprint << ", malformed " << c.malformed << ", trailing bytes "
    << c.trailing_bytes << "), sequence gaps " << c.seq_missing << ", backwards " << c.seq_backwards
    << ", jumps " << c.seq_jumps;
  if (!c.last_problem.empty()) s << "; last problem: " << c.last_problem;
  return s.str();
}

Subscriber::Subscriber(Bus* bus, std::string_view prefix, Callback callback)
    : bus_(bus), decoder_(prefix), callback_(std::move(callback)) {
  subscription_ =
      bus_->Subscribe(decoder_.channels().AllChannelsRegex(),
                      [this](const std::string& channel, std::span<const std::uint8_t> data,
                             std::int64_t recv_utime) {
                        std::optional<DecodedMessage> message =
                            decoder_.Decode(channel, data, recv_utime, bus_->current_sender());
                        if (message && callback_) callback_(*message);
                      });
}

Subscriber::~Subscriber() { bus_->Unsubscribe(subscription_); }

}  // namespace sampleline::messaging
