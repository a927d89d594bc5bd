// Fuzz target: every message decoder (issue #17 item 3). The first byte picks the type;
// the rest follows that type's fingerprint, so the fuzzer works on the fields. A message
// that decodes must re-encode to exactly its bytes' size (the wire walk and the generated
// decoder agree); none may crash or read out of bounds.

#include <cstdint>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "messaging/decoder.h"

namespace {

using namespace sampleline::messaging;  // NOLINT(google-build-using-namespace): a fuzz target

template <class M>
void Check(std::span<const std::uint8_t> body) {
  std::vector<std::uint8_t> bytes(8);
  const auto hash = static_cast<std::uint64_t>(M::getHash());
  for (int i = 0; i < 8; ++i)
    bytes[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(hash >> (56 - 8 * i));
  bytes.insert(bytes.end(), body.begin(), body.end());
  M message;
  std::string problem;
  if (Decode(std::span<const std::uint8_t>(bytes), &message, &problem) == DecodeError::kNone) {
    if (message.getEncodedSize() != static_cast<int>(bytes.size())) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> body(data + 1, size - 1);
  using CheckFn = void (*)(std::span<const std::uint8_t>);
  static constexpr CheckFn kChecks[] = {
      &Check<lcmt::primary_cut_t>,   &Check<lcmt::vezin_phase_t>,
      &Check<lcmt::vezin_cut_t>,     &Check<lcmt::increment_result_t>,
      &Check<lcmt::cycle_summary_t>, &Check<lcmt::station_state_t>,
      &Check<lcmt::pile_profile_t>,  &Check<lcmt::alarm_t>,
      &Check<lcmt::twin_status_t>};
  kChecks[data[0] % std::size(kChecks)](body);
  // The same bytes as they are, on every channel kind, through the subscriber's decoder.
  Decoder decoder;
  for (const char* channel : {"SAMPLELINE_PRIMARY_CUT", "SAMPLELINE_CYCLE", "SAMPLELINE_ALARM",
                              "SAMPLELINE_STATE_VEZIN", "SAMPLELINE_PILE_BELT"}) {
    decoder.Decode(channel, std::span<const std::uint8_t>(data, size), 0);
  }
  return 0;
}
