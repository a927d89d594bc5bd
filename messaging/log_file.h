#pragma once

// LCM log files (the eventlog format lcm-logger writes and lcm-logplayer replays).

#include <lcm/eventlog.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace sampleline::messaging {

/// One event of a log: a message and when it was logged.
struct LogRecord {
  std::int64_t event_number = 0;
  /// Microseconds. lcm-logger writes the wall clock (since the Unix epoch); the twin's
  /// own log writes simulated time, so that lcm-logplayer replays it at the plant's pace.
  std::int64_t timestamp_us = 0;
  std::string channel;
  std::vector<std::uint8_t> data;
};

namespace internal {
struct EventlogCloser {
  void operator()(lcm_eventlog_t* log) const { lcm_eventlog_destroy(log); }
};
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
/// event visible to readers after Flush() or destruction. LogReader (LCM's own reader),
/// lcm-logplayer and lcm-spy read these files (tested).
class LogWriter {
 public:
  /// Creates (truncates) `path`. @throws std::invalid_argument if it cannot be opened.
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// @throws std::runtime_error if the write fails (disk full: the log would be silently
  /// incomplete otherwise).
  void Write(const std::string& channel, std::span<const std::uint8_t> data,
             std::int64_t timestamp_us);
  /// Pushes buffered events to the file, so that a reader sees them (end of a run).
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
};

/// Reads a log from the start.
class LogReader {
 public:
  /// @throws std::invalid_argument if `path` cannot be opened.
  explicit LogReader(const std::string& path);

  /// The next event, or nullopt at the end of the file (a truncated last event, as left by
  /// a killed logger, also ends the log).
  std::optional<LogRecord> Next();

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<lcm_eventlog_t, internal::EventlogCloser> log_;
};

/// Every event of a log, in file order.
std::vector<LogRecord> ReadAllRecords(const std::string& path);

}  // namespace sampleline::messaging
