#pragma once

// Bounds checks of an encoded LCM message before lcm-gen's decoder sees it.
//
// lcm-gen 1.3.1's decoders trust the lengths in the bytes: a string length of INT32_MIN or
// 0 makes `len - 1` overflow (undefined behaviour, then a read of 2 GiB), a negative array
// count makes resize() throw or allocate without bound (issue #17). CheckWire walks the
// message field by field as the generated decode would, without allocating, and accepts it
// only if every string length is in [1, bytes left] and every array count is >= 0 and fits
// in the bytes left. Decode() (codec.h) calls it before every generated decode.
//
// The walk mirrors messaging/types/*.lcm; a change there that is not made here makes the
// round-trip tests fail (every valid message must be accepted with its exact size).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace sampleline::messaging {

struct WireCheck {
  bool ok = false;
  std::size_t bytes = 0;  // the message's encoded size, fingerprint included (when ok)
  std::string problem;    // which field and value, when not ok
};

/// For each type of messaging/types (the top-level ones: fingerprint first).
/// Defined for primary_cut_t, vezin_phase_t, vezin_cut_t, increment_result_t,
/// cycle_summary_t, station_state_t, pile_profile_t, alarm_t, twin_status_t.
template <class Message>
WireCheck CheckWire(std::span<const std::uint8_t> data);

}  // namespace sampleline::messaging
