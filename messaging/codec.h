#pragma once

// Line events <-> LCM messages, and safe encoding and decoding of the messages.
//
// ToMessage leaves `seq` at 0: the publisher numbers messages as it sends them. ToEvent is
// the inverse (up to what a message carries), used to turn a recorded log back into the
// plant's event sequence (replay.h).

#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/sim_time.h"
#include "messaging/lcm_types.h"
#include "messaging/wire_check.h"
#include "plant_models/line_events.h"

namespace sampleline::messaging {

enum class VezinPhase : std::int8_t {
  kStart = lcmt::vezin_phase_t::PHASE_START,
  kStop = lcmt::vezin_phase_t::PHASE_STOP,
  kPark = lcmt::vezin_phase_t::PHASE_PARK,
};
const char* ToString(VezinPhase phase);

// ---- Event -> message. @throws std::logic_error on an event that breaks its own
// invariants (per-class arrays of different lengths, more than 127 classes or 32767
// figures, cells, checks): that is a bug upstream and must not be sent half-encoded.
lcmt::primary_cut_t ToMessage(const plant::PrimaryCutEvent& event);
lcmt::vezin_cut_t ToVezinCutMessage(const plant::VezinIncrementEvent& event);
lcmt::increment_result_t ToIncrementMessage(const plant::VezinIncrementEvent& event);
lcmt::vezin_phase_t ToVezinPhaseMessage(kernel::SimTime time, int cycle, VezinPhase phase,
                                        double park_angle_rad = 0.0);
lcmt::cycle_summary_t ToMessage(const plant::CycleSummaryEvent& event);
lcmt::station_state_t ToMessage(const plant::StationStateEvent& event);
/// Merges adjacent cells (mass summed) so that at most `max_cells` remain.
/// @throws std::invalid_argument if max_cells < 1.
lcmt::pile_profile_t ToMessage(const plant::PileProfileEvent& event, int max_cells);
lcmt::alarm_t ToMessage(const plant::AlarmEvent& event);

// ---- Message -> event (what a recorded log tells about the run).
plant::PrimaryCutEvent ToEvent(const lcmt::primary_cut_t& message);
/// A vezin pass is two messages; `result` may be null (then the masses are empty).
plant::VezinIncrementEvent ToEvent(const lcmt::vezin_cut_t& cut,
                                   const lcmt::increment_result_t* result);
plant::CycleSummaryEvent ToEvent(const lcmt::cycle_summary_t& message);
plant::StationStateEvent ToEvent(const lcmt::station_state_t& message);
plant::PileProfileEvent ToEvent(const lcmt::pile_profile_t& message);
plant::AlarmEvent ToEvent(const lcmt::alarm_t& message);

// ---- Counts must match array lengths, or the generated encoder reads out of bounds.
void CheckCounts(const lcmt::primary_cut_t& m);
void CheckCounts(const lcmt::vezin_cut_t& m);
void CheckCounts(const lcmt::increment_result_t& m);
void CheckCounts(const lcmt::vezin_phase_t& m);
void CheckCounts(const lcmt::cycle_summary_t& m);
void CheckCounts(const lcmt::station_state_t& m);
void CheckCounts(const lcmt::pile_profile_t& m);
void CheckCounts(const lcmt::alarm_t& m);
void CheckCounts(const lcmt::twin_status_t& m);

/// Encodes into `out` (resized). @throws std::logic_error if the counts are inconsistent.
template <class Message>
void EncodeInto(const Message& message, std::vector<std::uint8_t>* out) {
  CheckCounts(message);
  const int size = message.getEncodedSize();
  out->resize(static_cast<std::size_t>(size));
  if (message.encode(out->data(), 0, size) != size) {
    throw std::logic_error(std::string("LCM encoding of ") + Message::getTypeName() + " failed");
  }
}

template <class Message>
std::vector<std::uint8_t> Encode(const Message& message) {
  std::vector<std::uint8_t> out;
  EncodeInto(message, &out);
  return out;
}

enum class DecodeError {
  kNone,
  kTooShort,       // fewer than the 8 fingerprint bytes
  kFingerprint,    // another type (or garbage) on this channel
  kMalformed,      // right fingerprint, but truncated or with impossible lengths
  kTrailingBytes,  // decoded, but the message was longer than its content
};
const char* ToString(DecodeError error);

/// The fingerprint (type hash) a message starts with, big-endian; 0 if data is too short.
std::int64_t Fingerprint(std::span<const std::uint8_t> data);

/// Decodes `data` as `Message`. Never throws and never lets the generated decoder see a
/// bad length, whatever the bytes: CheckWire (wire_check.h) walks the message first; a
/// failure is kMalformed and `problem` (if given) says which field and value.
template <class Message>
DecodeError Decode(std::span<const std::uint8_t> data, Message* out,
                   std::string* problem = nullptr) noexcept {
  if (data.size() < sizeof(std::int64_t)) return DecodeError::kTooShort;
  if (Fingerprint(data) != Message::getHash()) return DecodeError::kFingerprint;
  if (data.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    return DecodeError::kMalformed;
  }
  try {
    const WireCheck wire = CheckWire<Message>(data);
    if (!wire.ok) {
      if (problem != nullptr) *problem = wire.problem;
      return DecodeError::kMalformed;
    }
    if (wire.bytes != data.size()) {
      if (problem != nullptr) {
        *problem = std::to_string(data.size() - wire.bytes) + " byte(s) after the message";
      }
      return DecodeError::kTrailingBytes;
    }
    const int size = static_cast<int>(data.size());
    // The walk accepted every length; a failure here would be a walk out of step with the
    // .lcm file (the round-trip tests catch that), still reported, never undefined.
    if (out->decode(data.data(), 0, size) != size) return DecodeError::kMalformed;
  } catch (...) {  // std::bad_alloc while building strings of an accepted message
    return DecodeError::kMalformed;
  }
  return DecodeError::kNone;
}

}  // namespace sampleline::messaging
