#pragma once

// When to send each record of a log that is replayed at its recorded pace (sampleline
// replay, the dashboard's file:// source). A log's timestamps are untrusted (issue 33):
// INT64_MIN then INT64_MAX must not overflow a subtraction, and a record stamped 1e12 us
// after the one before must not make the replay sleep 11.6 days. So the time between two
// records is computed without overflow, a step back waits nothing, and no wait is longer
// than the maximum gap (counted, so that the caller can say it).

#include <cstdint>
#include <optional>

namespace sampleline::messaging {

/// The default of `sampleline replay --max-gap` and of the file source's max_gap: the
/// twin's own logs have a status every simulated second, so a longer silence is a pause
/// of the recording (or a forged timestamp), not something to wait through.
inline constexpr double kDefaultMaxGapS = 5.0;

/// `to - from` in microseconds, exact for any two int64 (as a double: the result may not
/// fit in an int64).
double MicrosBetween(std::int64_t from, std::int64_t to);

class LogPacer {
 public:
  /// `speed` > 0: the recorded spacing divided by it; `max_gap_s` > 0: the longest wait
  /// between two records, wall seconds. @throws std::invalid_argument otherwise.
  LogPacer(double speed, double max_gap_s);

  /// Wall seconds after the first record at which the record stamped `timestamp_us` is
  /// due (records in file order).
  double DueSeconds(std::int64_t timestamp_us);

  /// Waits that were longer than max_gap_s and cut to it; the longest of them, wall s.
  std::uint64_t gaps_capped() const { return gaps_capped_; }
  double longest_gap_s() const { return longest_gap_s_; }
  double max_gap_s() const { return max_gap_s_; }
  /// The wait the last record asked for before any cut, wall s (0 for the first).
  double last_wait_asked_s() const { return last_wait_asked_s_; }

 private:
  double speed_;
  double max_gap_s_;
  std::optional<std::int64_t> last_us_;
  double due_s_ = 0.0;
  std::uint64_t gaps_capped_ = 0;
  double longest_gap_s_ = 0.0;
  double last_wait_asked_s_ = 0.0;
};

}  // namespace sampleline::messaging
