#include "messaging/log_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <type_traits>

namespace sampleline::messaging {

namespace {

constexpr std::size_t kBufferBytes = 1 << 20;
constexpr std::size_t kHeaderBytes = kEventlogHeaderBytes;

template <class T>
std::uint8_t* PutBigEndian(std::uint8_t* out, T value) {
  const auto u = static_cast<std::make_unsigned_t<T>>(value);
  for (int shift = 8 * (static_cast<int>(sizeof(T)) - 1); shift >= 0; shift -= 8) {
    *out++ = static_cast<std::uint8_t>(u >> shift);
  }
  return out;
}

template <class T>
T GetBigEndian(const std::uint8_t* in) {
  std::make_unsigned_t<T> u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) u = static_cast<decltype(u)>((u << 8) | in[i]);
  return static_cast<T>(u);
}

std::string Where(std::uint64_t index, std::uint64_t offset) {
  // Records are numbered from 1 for people (decisions.md).
  return "record " + std::to_string(index + 1) + " at byte " + std::to_string(offset);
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
  errno = 0;
  const bool ok = std::fwrite(buffer_.data(), 1, buffer_.size(), file_.get()) == buffer_.size();
  if (!ok && write_errno_ == 0) write_errno_ = errno != 0 ? errno : EIO;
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
    throw std::system_error(
        write_errno_, std::generic_category(),
        "writing LCM log \"" + path_ + "\" (before event " + std::to_string(events_written_) + ")");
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
  if (WriteOut() && write_errno_ == 0 && std::fflush(file_.get()) != 0) write_errno_ = errno;
  if (write_errno_ != 0) {
    throw std::system_error(write_errno_, std::generic_category(),
                            "writing LCM log \"" + path_ + "\"");
  }
}

std::string LogDamage::Report() const {
  if (!damaged()) return "";
  std::ostringstream out;
  const char* sep = "";
  if (truncated) {
    out << "cut short (" << truncation << ")";
    sep = "; ";
  }
  if (skipped_bytes != 0) {
    out << sep << skipped_bytes << " byte(s) between records skipped";
    sep = "; ";
  }
  if (bad_headers != 0) {
    out << sep << bad_headers << " record header(s) with impossible lengths";
    sep = "; ";
  }
  if (oversize_records != 0) out << sep << oversize_records << " record(s) over a size cap skipped";
  if (!first_problem.empty() && first_problem != truncation) out << "; first: " << first_problem;
  return out.str();
}

LogReader::LogReader(const std::string& path, LogReadLimits limits)
    : path_(path), limits_(limits), file_(std::fopen(path.c_str(), "rb")) {
  if (!file_) throw std::invalid_argument("cannot open LCM log file \"" + path + "\"");
  struct stat st {};
  if (::fstat(::fileno(file_.get()), &st) != 0 || !S_ISREG(st.st_mode)) {
    throw std::invalid_argument("LCM log \"" + path + "\" is not a regular file");
  }
  file_bytes_ = static_cast<std::uint64_t>(st.st_size);
  window_ = std::make_unique<LogWindow>(file_.get(), file_bytes_, path_);
  std::array<std::uint8_t, 4> head{};
  starts_with_record_ = file_bytes_ >= 4 && ReadAt(0, head.data(), 4) &&
                        GetBigEndian<std::uint32_t>(head.data()) == kEventlogMagic;
}

std::uint64_t LogReader::FindMagic(std::uint64_t from) {
  static constexpr std::array<std::uint8_t, 4> kMagic = {0xED, 0xA1, 0xDA, 0x01};
  return window_->Find(from, kMagic);
}

void LogReader::Problem(std::string text) {
  if (damage_.first_problem.empty()) damage_.first_problem = std::move(text);
}

void LogReader::EndTruncated(std::string why) {
  damage_.truncated = true;
  damage_.truncation = std::move(why);
  Problem(damage_.truncation);
  position_ = file_bytes_;
}

std::uint64_t LogReader::SkipToNextMagic(std::uint64_t at) {
  const std::uint64_t next = FindMagic(at + 1);
  damage_.skipped_bytes += next - at;
  position_ = next;
  return next;
}

LogRecord LogReader::ReadRecord(std::uint64_t at, std::int64_t event_number,
                                std::int64_t timestamp_us, std::int32_t channel_bytes,
                                std::int32_t data_bytes) {
  LogRecord record;
  record.event_number = event_number;
  record.timestamp_us = timestamp_us;
  record.offset = at;
  record.index = records_++;
  record.channel.resize(static_cast<std::size_t>(channel_bytes));
  ReadAt(at + kHeaderBytes, reinterpret_cast<std::uint8_t*>(record.channel.data()),
         record.channel.size());
  record.data.resize(static_cast<std::size_t>(data_bytes));
  ReadAt(at + kHeaderBytes + static_cast<std::uint64_t>(channel_bytes), record.data.data(),
         record.data.size());
  position_ = at + kHeaderBytes + static_cast<std::uint64_t>(channel_bytes) +
              static_cast<std::uint64_t>(data_bytes);
  return record;
}

std::optional<LogRecord> LogReader::Next() { return Next(~std::uint64_t{0}); }

std::optional<LogRecord> LogReader::Next(std::uint64_t scan_bytes) {
  const std::uint64_t start = position_;
  while (position_ < file_bytes_) {
    if (position_ - start > scan_bytes) return std::nullopt;  // finished() stays false
    const std::uint64_t at = position_;
    const std::uint64_t left = file_bytes_ - at;
    std::array<std::uint8_t, kHeaderBytes> header{};
    if (left < 4) {
      ReadAt(at, header.data(), static_cast<std::size_t>(left));
      constexpr std::array<std::uint8_t, 3> kMagicHead = {0xED, 0xA1, 0xDA};
      if (std::equal(header.begin(), header.begin() + static_cast<std::ptrdiff_t>(left),
                     kMagicHead.begin())) {
        EndTruncated(Where(records_, at) + ": the file ends inside its sync word");
        return std::nullopt;
      }
    }
    if (left < 4 || !ReadAt(at, header.data(), 4) ||
        GetBigEndian<std::uint32_t>(header.data()) != kEventlogMagic) {
      // Not a record here: skip to the next sync word (or the end), as LCM's reader does.
      const std::uint64_t next = SkipToNextMagic(at);
      if (WantsProblem()) {
        Problem(std::to_string(next - at) + " byte(s) that are no record at byte " +
                std::to_string(at));
      }
      continue;
    }
    if (left < kHeaderBytes) {
      EndTruncated(Where(records_, at) + ": the file ends inside its header (" +
                   std::to_string(left) + " of " + std::to_string(kHeaderBytes) + " bytes)");
      return std::nullopt;
    }
    ReadAt(at, header.data(), kHeaderBytes);
    const auto event_number = GetBigEndian<std::int64_t>(header.data() + 4);
    const auto timestamp = GetBigEndian<std::int64_t>(header.data() + 12);
    const auto channel_bytes = GetBigEndian<std::int32_t>(header.data() + 20);
    const auto data_bytes = GetBigEndian<std::int32_t>(header.data() + 24);
    if (channel_bytes <= 0 || data_bytes < 0) {
      ++damage_.bad_headers;
      if (WantsProblem()) {
        Problem(Where(records_, at) + ": impossible lengths (channel " +
                std::to_string(channel_bytes) + ", data " + std::to_string(data_bytes) + " bytes)");
      }
      SkipToNextMagic(at);
      continue;
    }
    const std::uint64_t body =
        static_cast<std::uint64_t>(channel_bytes) + static_cast<std::uint64_t>(data_bytes);
    const bool over_cap = static_cast<std::uint64_t>(channel_bytes) > limits_.max_channel_bytes ||
                          static_cast<std::uint64_t>(data_bytes) > limits_.max_data_bytes;
    if (body > left - kHeaderBytes) {
      EndTruncated(Where(records_, at) + ": its header promises " + std::to_string(body) +
                   " bytes of channel and data, the file has " +
                   std::to_string(left - kHeaderBytes) +
                   (over_cap ? " (and it is over the size caps)" : ""));
      return std::nullopt;
    }
    if (over_cap) {
      // The record is complete in the file: skip it whole, the next one follows.
      ++damage_.oversize_records;
      if (WantsProblem()) {
        Problem(Where(records_, at) + ": " + std::to_string(channel_bytes) + " channel and " +
                std::to_string(data_bytes) + " data bytes, over the caps (" +
                std::to_string(limits_.max_channel_bytes) + ", " +
                std::to_string(limits_.max_data_bytes) + ")");
      }
      position_ = at + kHeaderBytes + body;
      ++records_;
      continue;
    }
    return ReadRecord(at, event_number, timestamp, channel_bytes, data_bytes);
  }
  return std::nullopt;
}

std::vector<LogRecord> ReadAllRecords(const std::string& path) {
  LogReader reader(path);
  std::vector<LogRecord> records;
  while (auto record = reader.Next()) records.push_back(std::move(*record));
  return records;
}

}  // namespace sampleline::messaging
