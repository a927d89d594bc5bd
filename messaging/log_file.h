#pragma once

// LCM log files (the eventlog format lcm-logger writes and lcm-logplayer replays), written
// and read by our own code. A log is untrusted input: LogReader bounds every length it reads
// against a cap and against what is left of the file before it allocates, and says where a
// log is damaged or cut short. liblcm's reader is never used (its calloc(datalen + 1)
// overflows on a crafted length, issue #17).

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "messaging/log_window.h"

namespace sampleline::messaging {

/// LCM's eventlog sync word, at the start of every record.
inline constexpr std::uint32_t kEventlogMagic = 0xEDA1DA01;
/// Bytes of a record header: magic, event number, timestamp, channel and data lengths.
inline constexpr std::size_t kEventlogHeaderBytes = 4 + 8 + 8 + 4 + 4;

/// One event of a log: a message and when it was logged.
struct LogRecord {
  std::int64_t event_number = 0;
  /// Microseconds. lcm-logger writes the wall clock (since the Unix epoch); the twin's
  /// own log writes simulated time, so that lcm-logplayer replays it at the plant's pace.
  std::int64_t timestamp_us = 0;
  std::string channel;
  std::vector<std::uint8_t> data;
  /// Where the record starts in the file (bytes) and its number in file order (from 0).
  std::uint64_t offset = 0;
  std::uint64_t index = 0;
};

namespace internal {
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
}  // namespace internal

/// Thrown by LogWriter::Write at the size cap: the event is not written, every event
/// before it stays in the file.
class LogFullError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes a log. Events are numbered from 0 in the order written.
///
/// Writes the eventlog format itself (each event: magic 0xEDA1DA01, event number,
/// timestamp, channel length, data length, channel, data; big-endian) into its own buffer,
/// written out a megabyte at a time: lcm_eventlog_write_event makes several stdio calls
/// per event, which made the log most of the twin's publishing cost. Write() makes the
/// event visible to readers after Flush() or destruction. LogReader, lcm-logplayer and
/// lcm-spy read these files (tested).
class LogWriter {
 public:
  /// Creates (truncates) `path`. @throws std::invalid_argument if it cannot be opened.
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// @throws std::system_error with the write's errno if it fails (ENOSPC, disk full: the
  /// log would be silently incomplete otherwise).
  void Write(const std::string& channel, std::span<const std::uint8_t> data,
             std::int64_t timestamp_us);
  /// Pushes buffered events to the file, so that a reader sees them (end of a run).
  /// @throws std::system_error if this or any earlier write failed (with its errno).
  void Flush();

  const std::string& path() const { return path_; }
  std::int64_t events_written() const { return events_written_; }
  /// Bytes of every event written so far (buffered or in the file).
  std::uint64_t bytes_written() const { return bytes_written_; }
  /// Caps the file at `max_bytes` (0: no cap): Write throws LogFullError, once, for the
  /// first event that would pass it (which stops a run: --max-log-mb, docs/reliability.md)
  /// and drops every later event (what the line publishes as it finishes), counted.
  void set_max_bytes(std::uint64_t max_bytes) { max_bytes_ = max_bytes; }
  std::int64_t events_dropped() const { return events_dropped_; }

 private:
  std::string path_;
  bool WriteOut();  // the buffer to the file; false on a write error

  std::unique_ptr<std::FILE, internal::FileCloser> file_;
  std::vector<std::uint8_t> buffer_;  // whole events, written out about 1 MB at a time
  std::int64_t events_written_ = 0;
  std::uint64_t bytes_written_ = 0;
  std::uint64_t max_bytes_ = 0;
  bool full_ = false;
  std::int64_t events_dropped_ = 0;
  int write_errno_ = 0;  // of the first failed write (0: none)
};

/// Caps on what one record may claim (messaging/README.md lists them with the reasons).
struct LogReadLimits {
  /// LCM's own limit for a channel name is 63 bytes; logs of other tools may be longer.
  std::size_t max_channel_bytes = 255;
  /// Our largest message is a few kB; other systems' logs (images) can reach MBs.
  std::size_t max_data_bytes = std::size_t{16} << 20;
};

/// What was wrong with a log, as the reader met it. Nothing set: a clean log.
struct LogDamage {
  std::uint64_t skipped_bytes = 0;     // bytes between records that are no record
  std::uint64_t bad_headers = 0;       // a sync word followed by impossible lengths
  std::uint64_t oversize_records = 0;  // a record over a cap: skipped
  bool truncated = false;              // the file ends inside a record
  /// The first problem and the truncation, located: "record 3 at byte 120: ...".
  std::string first_problem;
  std::string truncation;

  bool damaged() const {
    return skipped_bytes != 0 || bad_headers != 0 || oversize_records != 0 || truncated;
  }
  /// One line for a report ("" if clean).
  std::string Report() const;
};

/// Reads a log from the start, record by record, bounded: memory per record is at most
/// the caps, never more than what is left of the file. Garbage between records is skipped
/// up to the next sync word (as LCM's reader does) and counted. Time is linear in the file:
/// it is read through one window (log_window.h), each byte fetched about once.
class LogReader {
 public:
  /// @throws std::invalid_argument if `path` cannot be opened or is not a regular file.
  explicit LogReader(const std::string& path, LogReadLimits limits = {});

  /// The next record, or nullopt at the end of the file or where it is cut short
  /// (damage() says which). @throws std::runtime_error on a read error of the disk.
  std::optional<LogRecord> Next();
  /// The same, but gives up (nullopt, finished() false) once it has moved `scan_bytes`
  /// past garbage without finding a record, so that a caller that must stay responsive
  /// (the dashboard's file source) never spends longer than that in one call.
  std::optional<LogRecord> Next(std::uint64_t scan_bytes);
  /// Nothing more to read (the end, or a cut-short end).
  bool finished() const { return position_ >= file_bytes_; }
  /// Bytes fetched from the file so far (LogWindow::bytes_fetched).
  std::uint64_t bytes_fetched() const { return window_->bytes_fetched(); }

  const std::string& path() const { return path_; }
  std::uint64_t file_bytes() const { return file_bytes_; }
  /// False if the first bytes of the file are not a record's sync word.
  bool starts_with_record() const { return starts_with_record_; }
  const LogDamage& damage() const { return damage_; }

 private:
  bool ReadAt(std::uint64_t offset, std::uint8_t* out, std::size_t n) {
    return window_->Read(offset, out, n);
  }
  /// The offset of the next sync word at or after `from`, or file_bytes_ if none.
  std::uint64_t FindMagic(std::uint64_t from);
  void Problem(std::string text);
  /// Whether a problem would still be recorded (only the first is: a flood of bad
  /// records must not build a text for each).
  bool WantsProblem() const { return damage_.first_problem.empty(); }
  /// The file is cut short: `why` recorded as the truncation, nothing more is read.
  void EndTruncated(std::string why);
  /// Skips from `at` (no record there) to the next sync word, counted; returns its offset.
  std::uint64_t SkipToNextMagic(std::uint64_t at);
  /// The record whose header at `at` gave these fields and lengths (within the caps and
  /// the file), read and numbered; position_ moves past it.
  LogRecord ReadRecord(std::uint64_t at, std::int64_t event_number, std::int64_t timestamp_us,
                       std::int32_t channel_bytes, std::int32_t data_bytes);

  std::string path_;
  LogReadLimits limits_;
  std::unique_ptr<std::FILE, internal::FileCloser> file_;
  std::uint64_t file_bytes_ = 0;
  std::unique_ptr<LogWindow> window_;
  std::uint64_t position_ = 0;  // where the next record starts
  std::uint64_t records_ = 0;
  bool starts_with_record_ = false;
  LogDamage damage_;
};

/// Every record of a log, in file order (damage ignored: for tests and tools that wrote
/// the log themselves).
std::vector<LogRecord> ReadAllRecords(const std::string& path);

}  // namespace sampleline::messaging
