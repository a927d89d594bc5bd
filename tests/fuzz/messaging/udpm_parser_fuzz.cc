// Fuzz target: datagrams into our udpm receive protocol. The input is a sequence of
// datagrams, each [sender byte][length: 2 bytes big-endian][bytes]. Must never crash; the
// reassembly buffers stay within the caps.

#include <cstdint>
#include <span>

#include "messaging/udpm_receiver.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sampleline::messaging::UdpmLimits limits;
  limits.max_fragment_sets = 4;
  limits.max_message_bytes = 1 << 16;  // small, so the fuzzer reaches the caps
  sampleline::messaging::UdpmParser parser(limits);
  std::size_t at = 0;
  while (at + 3 <= size) {
    const std::uint64_t sender = data[at] % 8;
    const std::size_t length = (std::size_t{data[at + 1]} << 8) | data[at + 2];
    at += 3;
    const std::size_t n = length < size - at ? length : size - at;
    const auto message = parser.Feed(std::span<const std::uint8_t>(data + at, n), sender, 0);
    if (message && (message->data.size() > limits.max_message_bytes || message->channel.empty() ||
                    message->channel.size() > limits.max_channel_bytes)) {
      __builtin_trap();
    }
    if (parser.sets_in_progress() > limits.max_fragment_sets) __builtin_trap();
    at += n;
  }
  return 0;
}
