#pragma once

// The bus the twin publishes on, behind an interface so that the publisher, the tools and
// the tests do not depend on a transport. LcmBus (lcm_bus.h) is the real one.

#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace sampleline::messaging {

/// Called for each received message: channel, payload, receive time (wall clock, us since
/// the Unix epoch, or the log's timestamp for file:// reads).
using MessageHandler = std::function<void(
    const std::string& channel, std::span<const std::uint8_t> data, std::int64_t recv_utime)>;

using SubscriptionId = int;

class Bus {
 public:
  virtual ~Bus() = default;

  /// Sends one message on `channel` (an exact name). Returns false if the transport
  /// refused it (the caller counts it; publishing never throws on a transport failure).
  virtual bool Publish(const std::string& channel, std::span<const std::uint8_t> data) = 0;

  /// Calls `handler` for every message on a channel that matches `channel_regex` (POSIX
  /// extended regex over the whole name, as in LCM), from inside Handle().
  virtual SubscriptionId Subscribe(const std::string& channel_regex, MessageHandler handler) = 0;
  virtual void Unsubscribe(SubscriptionId id) = 0;

  /// Waits up to `timeout_ms` for messages and dispatches them to the handlers. Returns
  /// >0 when a message was handled, 0 on timeout, <0 at the end of a log (file://) or on a
  /// transport error. An exception thrown by a handler is rethrown here.
  virtual int Handle(int timeout_ms) = 0;

  /// Inside a handler: who sent the message being delivered (udpm: its source address and
  /// port), so that a subscriber can tell senders apart (sequence_tracker.h); 0 where the
  /// transport has one source (a log, memq) or outside a delivery.
  virtual std::uint64_t current_sender() const { return 0; }
};

}  // namespace sampleline::messaging
