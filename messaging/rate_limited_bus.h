#pragma once

#include <chrono>
#include <utility>

#include "messaging/bus.h"

namespace sampleline::messaging {

/// Limits the rate at which messages reach another bus (a token bucket): at most `burst`
/// messages back to back, then `rate_hz` on average; Publish sleeps when over the rate.
///
/// Why: a fast-mode run publishes faster than a listener can take. lcm-logger 1.3.1 keeps
/// LCM's default 30-message queue per subscription and loses the newest messages of a
/// longer burst (measured in the network namespace: a 124-message burst in 23 ms kept only
/// 31; sustained, it records ~1e4 msg/s). A run whose live udpm traffic must be recorded
/// completely publishes through this, e.g. 5000 msg/s with bursts of 20.
class RateLimitedBus final : public Bus {
 public:
  /// `inner` must outlive this. @throws std::invalid_argument unless rate_hz > 0 and
  /// burst >= 1.
  RateLimitedBus(Bus* inner, double rate_hz, int burst);

  bool Publish(const std::string& channel, std::span<const std::uint8_t> data) override;
  SubscriptionId Subscribe(const std::string& channel_regex, MessageHandler handler) override {
    return inner_->Subscribe(channel_regex, std::move(handler));
  }
  void Unsubscribe(SubscriptionId id) override { inner_->Unsubscribe(id); }
  int Handle(int timeout_ms) override { return inner_->Handle(timeout_ms); }
  std::uint64_t current_sender() const override { return inner_->current_sender(); }

  /// Wall time spent waiting for the rate, s.
  double waited_s() const { return waited_s_; }

 private:
  Bus* inner_;
  double rate_hz_;
  double burst_;
  double tokens_;
  std::chrono::steady_clock::time_point last_;
  double waited_s_ = 0.0;
};

}  // namespace sampleline::messaging
