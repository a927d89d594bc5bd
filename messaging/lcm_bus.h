#pragma once

#include <lcm/lcm.h>
#include <regex.h>

#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "messaging/bus.h"
#include "messaging/log_file.h"
#include "messaging/log_pacer.h"
#include "messaging/udpm_receiver.h"

namespace sampleline::messaging {

/// Default production URL: multicast on the LCM group, ttl=0 (never leaves the host unless
/// the user raises it), with a receive buffer that holds bursts (docs/platform-notes.md).
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

/// The bus over LCM, for any provider URL: udpm:// (production), memq:// (in-process,
/// unit tests), file://PATH?mode=w (writes a log), file://PATH?mode=r&speed=S (reads one).
///
/// What arrives from the network or a file is untrusted (issue #17), and liblcm 1.3.1's
/// receive paths are not safe on it. So the bus receives with its own code:
/// - udpm://: UdpmReceiver (udpm_receiver.h), bounds-checked reassembly with capped
///   buffers; liblcm only publishes (it never sets up its receive side);
/// - file://: LogReader (log_file.h), paced like liblcm's file provider (speed=S: the
///   recorded spacing divided by S; 0: as fast as possible; default 1; no wait longer than
///   max_gap=G seconds, default kDefaultMaxGapS: log_pacer.h). A file URL with
///   mode=w is write-only: subscribing on it is refused (no subscriber truncates a log),
///   and the file is created by the first Publish only;
/// - memq:// stays on liblcm (in-process: only this process publishes);
/// - any other provider (tcpq://, ...) may publish; subscribing on it is refused.
///
/// Not thread-safe: publish and handle from one thread.
class LcmBus final : public Bus {
 public:
  /// `url` empty: LCM's default (the LCM_DEFAULT_URL environment variable, else udpm).
  /// @throws std::invalid_argument if the URL cannot be opened (with what is allowed).
  explicit LcmBus(const std::string& url = "");
  ~LcmBus() override;
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;

  bool Publish(const std::string& channel, std::span<const std::uint8_t> data) override;
  /// @throws std::invalid_argument on a write-only or publish-only URL, or a bad regex.
  SubscriptionId Subscribe(const std::string& channel_regex, MessageHandler handler) override;
  void Unsubscribe(SubscriptionId id) override;
  int Handle(int timeout_ms) override;
  /// udpm: the datagram's source address and port, while a handler runs.
  std::uint64_t current_sender() const override { return current_sender_; }

  /// memq://: LCM queues this many messages per subscription before it drops the newest
  /// (default 30). udpm:// and file:// read only inside Handle, so the socket's receive
  /// buffer (recv_buf_size) is the queue and this has no effect there.
  /// @throws std::invalid_argument if < 1.
  void set_queue_capacity(int messages);

  /// The URL as given ("" for LCM's default).
  const std::string& url() const { return url_; }
  /// File descriptor that becomes readable when a message is waiting (for poll loops);
  /// -1 for a file:// reader (always ready) or a udpm bus with no subscription yet.
  int fileno() const;

  /// What the receive side refused so far (udpm datagrams, log damage), one line; "" if
  /// nothing was refused.
  std::string ReceiveReport() const;
  /// udpm:// receive counters (nullptr before the first subscription or on another URL).
  const UdpmCounters* udpm_counters() const { return udpm_ ? &udpm_->counters() : nullptr; }
  /// file:// reader's damage so far (nullptr on another URL).
  const LogDamage* log_damage() const { return reader_ ? &reader_->damage() : nullptr; }
  /// file:// reader (nullptr on another URL), for its counters.
  const LogReader* log_reader() const { return reader_.get(); }
  /// file:// waits cut to max_gap (0 without pacing).
  std::uint64_t log_gaps_capped() const { return pacer_ ? pacer_->gaps_capped() : 0; }

 private:
  enum class Kind { kUdpm, kFileRead, kFileWrite, kMemq, kPublishOnly };
  struct Subscription;
  struct OwnSubscription;
  static void Dispatch(const lcm_recv_buf_t* rbuf, const char* channel, void* user_data);
  lcm_t* Lcm();
  void DeliverOwn(const std::string& channel, std::span<const std::uint8_t> data,
                  std::int64_t recv_utime);
  int HandleFile(int timeout_ms);

  struct LcmDeleter {
    void operator()(lcm_t* lcm) const { lcm_destroy(lcm); }
  };
  std::string url_;
  std::string effective_url_;
  Kind kind_ = Kind::kPublishOnly;
  std::unique_ptr<lcm_t, LcmDeleter> lcm_;  // publishing; memq receiving; lazy for file write
  std::map<SubscriptionId, std::unique_ptr<Subscription>> subscriptions_;  // memq
  std::vector<std::unique_ptr<OwnSubscription>> own_;                      // udpm, file
  SubscriptionId next_id_ = 1;
  int queue_capacity_ = 0;  // 0: LCM's default
  // A handler's exception, held while control is inside LCM's C code (it must not unwind
  // through it), rethrown when lcm_handle returns.
  std::exception_ptr pending_exception_;

  UdpmUrl udpm_url_;
  std::unique_ptr<UdpmReceiver> udpm_;  // created by the first subscription
  std::uint64_t current_sender_ = 0;    // of the udpm message being delivered

  std::unique_ptr<LogReader> reader_;  // file:// mode=r
  std::optional<LogPacer> pacer_;      // speed > 0
  std::optional<LogRecord> next_record_;
  double next_due_s_ = 0.0;                    // of next_record_, after the first record
  std::optional<std::int64_t> start_wall_us_;  // when the first record was due
  bool log_ended_ = false;
};

}  // namespace sampleline::messaging
