#include "messaging/log_file.h"

#include <cstdio>
#include <stdexcept>
#include <type_traits>

namespace sampleline::messaging {

namespace {

constexpr std::uint32_t kEventlogMagic = 0xEDA1DA01;  // LCM's eventlog sync word
constexpr std::size_t kBufferBytes = 1 << 20;
constexpr std::size_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;

template <class T>
std::uint8_t* PutBigEndian(std::uint8_t* out, T value) {
  const auto u = static_cast<std::make_unsigned_t<T>>(value);
  for (int shift = 8 * (static_cast<int>(sizeof(T)) - 1); shift >= 0; shift -= 8) {
    *out++ = static_cast<std::uint8_t>(u >> shift);
  }
  return out;
}

}  // namespace

LogWriter::LogWriter(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (!file_) throw std::invalid_argument("cannot create LCM log file \"" + path + "\"");
  // Our own buffer collects the events; stdio would only copy them once more.
  std::setvbuf(file_.get(), nullptr, _IONBF, 0);
  buffer_.reserve(kBufferBytes);
}

LogWriter::~LogWriter() {
  // Also on the way out of a failed run: what was logged stays readable. A destructor
  // cannot throw, so a failure here is reported on stderr.
  if (!WriteOut()) {
    std::fprintf(stderr, "sampleline: writing the end of LCM log \"%s\" failed\n", path_.c_str());
  }
}

bool LogWriter::WriteOut() {
  if (buffer_.empty()) return true;
  const bool ok = std::fwrite(buffer_.data(), 1, buffer_.size(), file_.get()) == buffer_.size();
  buffer_.clear();
  return ok;
}

void LogWriter::Write(const std::string& channel, std::span<const std::uint8_t> data,
                      std::int64_t timestamp_us) {
  if (channel.size() > 0x7fffffffU || data.size() > 0x7fffffffU) {
    throw std::invalid_argument("LCM log event too large on channel " + channel);
  }
  const std::size_t need = kHeaderBytes + channel.size() + data.size();
  if (full_) {
    ++events_dropped_;  // after the cap stopped the run (end-of-run summaries)
    return;
  }
  if (max_bytes_ > 0 && bytes_written_ + need > max_bytes_) {
    full_ = true;
    ++events_dropped_;
    throw LogFullError("LCM log \"" + path_ + "\" reached its cap of " +
                       std::to_string(max_bytes_) + " bytes before event " +
                       std::to_string(events_written_) +
                       " (--max-log-mb); the events before it are kept");
  }
  if (buffer_.size() + need > buffer_.capacity() && !WriteOut()) {
    throw std::runtime_error("writing LCM log \"" + path_ + "\" failed (before event " +
                             std::to_string(events_written_) + ")");
  }
  std::uint8_t header[kHeaderBytes];
  std::uint8_t* p = PutBigEndian(header, kEventlogMagic);
  p = PutBigEndian(p, events_written_);
  p = PutBigEndian(p, timestamp_us);
  p = PutBigEndian(p, static_cast<std::int32_t>(channel.size()));
  PutBigEndian(p, static_cast<std::int32_t>(data.size()));
  buffer_.insert(buffer_.end(), header, header + kHeaderBytes);
  buffer_.insert(buffer_.end(), channel.begin(), channel.end());
  buffer_.insert(buffer_.end(), data.begin(), data.end());
  ++events_written_;
  bytes_written_ += need;
}

void LogWriter::Flush() {
  if (!WriteOut() || std::fflush(file_.get()) != 0) {
    throw std::runtime_error("flushing LCM log \"" + path_ + "\" failed");
  }
}

LogReader::LogReader(const std::string& path)
    : path_(path), log_(lcm_eventlog_create(path.c_str(), "r")) {
  if (!log_) throw std::invalid_argument("cannot open LCM log file \"" + path + "\"");
}

std::optional<LogRecord> LogReader::Next() {
  lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(log_.get());
  if (event == nullptr) return std::nullopt;
  LogRecord record;
  record.event_number = event->eventnum;
  record.timestamp_us = event->timestamp;
  record.channel.assign(event->channel, static_cast<std::size_t>(event->channellen));
  const auto* bytes = static_cast<const std::uint8_t*>(event->data);
  record.data.assign(bytes, bytes + event->datalen);
  lcm_eventlog_free_event(event);
  return record;
}

std::vector<LogRecord> ReadAllRecords(const std::string& path) {
  LogReader reader(path);
  std::vector<LogRecord> records;
  while (auto record = reader.Next()) records.push_back(std::move(*record));
  return records;
}

}  // namespace sampleline::messaging
