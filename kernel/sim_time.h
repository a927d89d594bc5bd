#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace sampleline::kernel {

/// Simulated time (or a duration) as a signed 64-bit count of microseconds.
///
/// Fixed point, like OMNeT++'s simtime_t: a 120 s delay is exactly 120'000'000 us, sums of
/// durations never drift, and ties compare equal. The range is about +-292'000 years.
class SimTime {
 public:
  constexpr SimTime() = default;

  static constexpr SimTime FromMicros(std::int64_t us) { return SimTime(us); }
  static constexpr SimTime FromMillis(std::int64_t ms) { return SimTime(ms * 1000); }
  static constexpr SimTime FromSeconds(std::int64_t s) { return SimTime(s * 1'000'000); }

  /// The nearest microsecond to `seconds`.
  /// @throws std::invalid_argument if `seconds` is not finite or out of range.
  static SimTime FromSecondsRounded(double seconds) {
    constexpr double kLimit = 9.0e12;  // s, well inside int64 microseconds (9.2e12 s)
    if (!std::isfinite(seconds) || std::fabs(seconds) > kLimit) {
      throw std::invalid_argument("simulated time out of range: " + std::to_string(seconds) + " s");
    }
    return SimTime(std::llround(seconds * 1e6));
  }

  /// The nearest microsecond to `seconds`, at least one: the length of a scheduled step
  /// or period, which must move time on (a zero step would repeat at the same instant).
  /// @throws std::invalid_argument as FromSecondsRounded.
  static SimTime StepFromSeconds(double seconds) {
    const SimTime t = FromSecondsRounded(seconds);
    return t.us_ < 1 ? SimTime(1) : t;
  }

  static constexpr SimTime Zero() { return SimTime(0); }
  static constexpr SimTime Max() { return SimTime(std::numeric_limits<std::int64_t>::max()); }

  constexpr std::int64_t micros() const { return us_; }
  constexpr double seconds() const { return static_cast<double>(us_) * 1e-6; }

  constexpr SimTime operator+(SimTime o) const { return SimTime(us_ + o.us_); }
  constexpr SimTime operator-(SimTime o) const { return SimTime(us_ - o.us_); }
  constexpr SimTime operator*(std::int64_t k) const { return SimTime(us_ * k); }
  constexpr SimTime& operator+=(SimTime o) {
    us_ += o.us_;
    return *this;
  }
  constexpr SimTime& operator-=(SimTime o) {
    us_ -= o.us_;
    return *this;
  }
  constexpr auto operator<=>(const SimTime&) const = default;

 private:
  constexpr explicit SimTime(std::int64_t us) : us_(us) {}
  std::int64_t us_ = 0;
};

constexpr SimTime Micros(std::int64_t us) { return SimTime::FromMicros(us); }
constexpr SimTime Millis(std::int64_t ms) { return SimTime::FromMillis(ms); }
constexpr SimTime Seconds(std::int64_t s) { return SimTime::FromSeconds(s); }
constexpr SimTime Minutes(std::int64_t m) { return SimTime::FromSeconds(m * 60); }

/// "123.456789 s", exact to the microsecond (for messages and logs).
std::string ToString(SimTime t);

}  // namespace sampleline::kernel
