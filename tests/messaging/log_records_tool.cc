// The C++ side of python/test_lcm_eventlog.py: lists every record messaging::LogReader
// accepts in a log, what the Decoder makes of it, and the log's damage, one line each, so
// that the Python reader's records can be compared with them.
//
//   messaging_log_records LOG
//   record INDEX OFFSET EVENT TIMESTAMP_US CHANNEL_HEX DATA_HEX STATUS
//   damage SKIPPED_BYTES BAD_HEADERS OVERSIZE_RECORDS TRUNCATED
//
// STATUS: decoded, unreadable (under the prefix, does not decode), foreign (under the
// prefix, not a catalogue channel) or other (not under the prefix SAMPLELINE_).
// Exit status 2 if the log cannot be opened, else 0.

#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <span>
#include <string>

#include "messaging/decoder.h"
#include "messaging/log_file.h"

namespace {

using sampleline::messaging::Decoder;
using sampleline::messaging::LogReader;
using sampleline::messaging::LogRecord;

std::string Hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * bytes.size() + 1);
  for (const std::uint8_t b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out.empty() ? "-" : out;  // one word per field
}

const char* StatusOf(Decoder& decoder, const LogRecord& record) {
  const std::string& prefix = decoder.channels().prefix();
  if (record.channel.compare(0, prefix.size(), prefix) != 0) return "other";
  const std::uint64_t foreign = decoder.counters().foreign;
  if (decoder.Decode(record.channel, record.data, record.timestamp_us)) return "decoded";
  return decoder.counters().foreign != foreign ? "foreign" : "unreadable";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s LOG\n", argv[0]);
    return 2;
  }
  try {
    LogReader reader(argv[1]);
    Decoder decoder;
    while (const std::optional<LogRecord> record = reader.Next()) {
      const auto* channel = reinterpret_cast<const std::uint8_t*>(record->channel.data());
      std::printf("record %llu %llu %lld %lld %s %s %s\n",
                  static_cast<unsigned long long>(record->index),
                  static_cast<unsigned long long>(record->offset),
                  static_cast<long long>(record->event_number),
                  static_cast<long long>(record->timestamp_us),
                  Hex({channel, record->channel.size()}).c_str(), Hex(record->data).c_str(),
                  StatusOf(decoder, *record));
    }
    const auto& damage = reader.damage();
    std::printf("damage %llu %llu %llu %d\n", static_cast<unsigned long long>(damage.skipped_bytes),
                static_cast<unsigned long long>(damage.bad_headers),
                static_cast<unsigned long long>(damage.oversize_records), damage.truncated ? 1 : 0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
