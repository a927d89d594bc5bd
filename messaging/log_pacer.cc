#include "messaging/log_pacer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sampleline::messaging {

double MicrosBetween(std::int64_t from, std::int64_t to) {
  // In unsigned arithmetic the distance of any two int64 fits (at most 2^64 - 1).
  if (to >= from) {
    return static_cast<double>(static_cast<std::uint64_t>(to) - static_cast<std::uint64_t>(from));
  }
  return -static_cast<double>(static_cast<std::uint64_t>(from) - static_cast<std::uint64_t>(to));
}

LogPacer::LogPacer(double speed, double max_gap_s) : speed_(speed), max_gap_s_(max_gap_s) {
  if (!(speed_ > 0.0) || !(max_gap_s_ > 0.0)) {
    throw std::invalid_argument("log pacing needs a speed > 0 and a maximum gap > 0 s, got " +
                                std::to_string(speed_) + " and " + std::to_string(max_gap_s_));
  }
}

double LogPacer::DueSeconds(std::int64_t timestamp_us) {
  if (last_us_) {
    const double wait_s = std::max(0.0, MicrosBetween(*last_us_, timestamp_us)) * 1e-6 / speed_;
    last_wait_asked_s_ = wait_s;
    if (wait_s > max_gap_s_) {
      ++gaps_capped_;
      longest_gap_s_ = std::max(longest_gap_s_, wait_s);
    }
    due_s_ += std::min(wait_s, max_gap_s_);
  }
  last_us_ = timestamp_us;
  return due_s_;
}

}  // namespace sampleline::messaging
