#include "messaging/lcm_bus.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "messaging/lcm_url.h"

namespace sampleline::messaging {
namespace {

bool StartsWith(const std::string& s, std::string_view head) { return s.rfind(head, 0) == 0; }

std::int64_t SteadyMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct FileUrl {
  std::string path;
  std::string mode = "r";
  double speed = 1.0;
  double max_gap_s = kDefaultMaxGapS;
};

/// A Handle() on a file moves at most this far through garbage before it returns, so that
/// a file of fake records keeps the caller responsive (the dashboard stops within one).
constexpr std::uint64_t kFileScanBytesPerHandle = std::uint64_t{1} << 20;

/// file://PATH?mode=r|w|a&speed=S&max_gap=G, liblcm's file provider syntax (and max_gap,
/// ours: the longest wait between two records, s).
FileUrl ParseFileUrl(const std::string& url) {
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("LCM URL \"" + url + "\": " + why +
                                 " (expected file://PATH?mode=r&speed=S&max_gap=G to read a log, "
                                 "S >= 0, 0 as fast as possible, G > 0 s; file://PATH?mode=w to "
                                 "write one)");
  };
  FileUrl out;
  const LcmUrlParts parts = SplitLcmUrl(url, "file://");
  if (parts.address.empty()) throw bad("no file name");
  out.path = parts.address;
  for (const auto& [key, value] : parts.options) {
    if (key == "mode") {
      if (value != "r" && value != "w" && value != "a") throw bad("mode=" + value);
      out.mode = value;
    } else if (key == "speed") {
      char* end = nullptr;
      out.speed = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(out.speed >= 0.0) || out.speed > 1e12) {
        throw bad("speed=" + value);
      }
    } else if (key == "max_gap") {
      char* end = nullptr;
      out.max_gap_s = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(out.max_gap_s > 0.0) || out.max_gap_s > 1e9) {
        throw bad("max_gap=" + value);
      }
    } else {
      throw bad("unknown option \"" + key + "\" (allowed: mode, speed, max_gap)");
    }
  }
  return out;
}

/// POSIX extended regex over the whole channel name, as LCM matches subscriptions.
struct Regex {
  regex_t compiled{};
  explicit Regex(const std::string& pattern) {
    const std::string whole = "^(" + pattern + ")$";
    if (::regcomp(&compiled, whole.c_str(), REG_EXTENDED | REG_NOSUB) != 0) {
      throw std::invalid_argument("bad channel regex \"" + pattern + "\"");
    }
  }
  ~Regex() { ::regfree(&compiled); }
  Regex(const Regex&) = delete;
  Regex& operator=(const Regex&) = delete;
  bool Matches(const std::string& channel) const {
    return ::regexec(&compiled, channel.c_str(), 0, nullptr, 0) == 0;
  }
};

}  // namespace

struct LcmBus::Subscription {
  LcmBus* bus = nullptr;
  MessageHandler handler;
  lcm_subscription_t* lcm_subscription = nullptr;  // owned by lcm_; freed by lcm_unsubscribe
};

struct LcmBus::OwnSubscription {
  SubscriptionId id = 0;
  std::unique_ptr<Regex> regex;
  MessageHandler handler;
};

LcmBus::LcmBus(const std::string& url) : url_(url) {
  effective_url_ = url_;
  if (effective_url_.empty()) {
    const char* env = std::getenv("LCM_DEFAULT_URL");
    effective_url_ = env != nullptr && *env != '\0' ? env : kDefaultLcmUrl;
  }
  if (StartsWith(effective_url_, "file://")) {
    const FileUrl file = ParseFileUrl(effective_url_);
    if (file.mode == "r") {
      kind_ = Kind::kFileRead;
      reader_ = std::make_unique<LogReader>(file.path);
      if (file.speed > 0.0) pacer_.emplace(file.speed, file.max_gap_s);
      return;
    }
    // Written by the first Publish only: a subscriber given this URL must not truncate it.
    kind_ = Kind::kFileWrite;
    const std::filesystem::path path(file.path);
    const std::filesystem::path dir =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    const bool writable = std::filesystem::exists(path) ? ::access(file.path.c_str(), W_OK) == 0
                                                        : ::access(dir.c_str(), W_OK) == 0;
    if (!writable) {
      throw std::invalid_argument("cannot write LCM log \"" + file.path + "\" (URL \"" +
                                  effective_url_ + "\")");
    }
    return;
  }
  if (StartsWith(effective_url_, "udpm://")) {
    kind_ = Kind::kUdpm;
    udpm_url_ = ParseUdpmUrl(effective_url_);
  } else if (StartsWith(effective_url_, "memq://")) {
    kind_ = Kind::kMemq;
  }
  // liblcm publishes (and, on memq, receives). On udpm it sets up its receive side only on
  // a subscription or lcm_get_fileno, which this class never makes.
  lcm_.reset(lcm_create(effective_url_.c_str()));
  if (!lcm_) {
    throw std::invalid_argument("cannot open LCM URL \"" + effective_url_ +
                                "\" (expected udpm://GROUP:PORT?..., memq://, "
                                "file://PATH?mode=r|w, tcpq://HOST:PORT)");
  }
}

LcmBus::~LcmBus() {
  // Unsubscribe before lcm_destroy so that no callback can see a freed Subscription.
  for (auto& [id, subscription] : subscriptions_) {
    lcm_unsubscribe(lcm_.get(), subscription->lcm_subscription);
  }
  subscriptions_.clear();
}

lcm_t* LcmBus::Lcm() {
  if (!lcm_ && kind_ == Kind::kFileWrite) lcm_.reset(lcm_create(effective_url_.c_str()));
  return lcm_.get();
}

bool LcmBus::Publish(const std::string& channel, std::span<const std::uint8_t> data) {
  // lcm_publish takes an unsigned int length; a message that large could not be sent anyway.
  if (data.size() > 0x7fffffffU || kind_ == Kind::kFileRead) return false;
  lcm_t* lcm = Lcm();
  return lcm != nullptr && lcm_publish(lcm, channel.c_str(), data.data(),
                                       static_cast<unsigned int>(data.size())) == 0;
}

void LcmBus::Dispatch(const lcm_recv_buf_t* rbuf, const char* channel, void* user_data) {
  auto* subscription = static_cast<Subscription*>(user_data);
  LcmBus* bus = subscription->bus;
  if (bus->pending_exception_) return;  // already failing: deliver nothing more
  try {
    subscription->handler(channel,
                          std::span<const std::uint8_t>(
                              static_cast<const std::uint8_t*>(rbuf->data), rbuf->data_size),
                          rbuf->recv_utime);
  } catch (...) {
    bus->pending_exception_ = std::current_exception();
  }
}

SubscriptionId LcmBus::Subscribe(const std::string& channel_regex, MessageHandler handler) {
  if (!handler) throw std::invalid_argument("LcmBus::Subscribe: empty handler");
  switch (kind_) {
    case Kind::kFileWrite:
      throw std::invalid_argument(
          "LCM URL \"" + effective_url_ +
          "\" writes a log (mode=w): a subscriber reads one with mode=r; refused, so that the "
          "log is not truncated");
    case Kind::kPublishOnly:
      throw std::invalid_argument(
          "cannot receive on \"" + effective_url_ +
          "\": liblcm's receive path is not safe on untrusted input; receive on udpm://, "
          "file://PATH?mode=r or memq://");
    case Kind::kUdpm:
    case Kind::kFileRead: {
      if (kind_ == Kind::kUdpm && !udpm_) udpm_ = std::make_unique<UdpmReceiver>(udpm_url_);
      auto own = std::make_unique<OwnSubscription>();
      own->id = next_id_++;
      own->regex = std::make_unique<Regex>(channel_regex);
      own->handler = std::move(handler);
      own_.push_back(std::move(own));
      return own_.back()->id;
    }
    case Kind::kMemq:
      break;
  }
  auto subscription = std::make_unique<Subscription>();
  subscription->bus = this;
  subscription->handler = std::move(handler);
  subscription->lcm_subscription =
      lcm_subscribe(lcm_.get(), channel_regex.c_str(), &LcmBus::Dispatch, subscription.get());
  if (subscription->lcm_subscription == nullptr) {
    throw std::invalid_argument("LCM refused the subscription to \"" + channel_regex + "\"");
  }
  if (queue_capacity_ > 0) {
    lcm_subscription_set_queue_capacity(subscription->lcm_subscription, queue_capacity_);
  }
  const SubscriptionId id = next_id_++;
  subscriptions_.emplace(id, std::move(subscription));
  return id;
}

void LcmBus::Unsubscribe(SubscriptionId id) {
  for (auto it = own_.begin(); it != own_.end(); ++it) {
    if ((*it)->id == id) {
      own_.erase(it);
      return;
    }
  }
  auto it = subscriptions_.find(id);
  if (it == subscriptions_.end()) return;
  lcm_unsubscribe(lcm_.get(), it->second->lcm_subscription);
  subscriptions_.erase(it);
}

void LcmBus::DeliverOwn(const std::string& channel, std::span<const std::uint8_t> data,
                        std::int64_t recv_utime) {
  // By id, not by pointer: a handler may unsubscribe (itself or another) while we deliver.
  std::vector<SubscriptionId> ids;
  for (const auto& s : own_) {
    if (s->regex->Matches(channel)) ids.push_back(s->id);
  }
  for (SubscriptionId id : ids) {
    for (const auto& s : own_) {
      if (s->id == id) {
        s->handler(channel, data, recv_utime);
        break;
      }
    }
  }
}

int LcmBus::HandleFile(int timeout_ms) {
  if (!next_record_ && !log_ended_) {
    next_record_ = reader_->Next(kFileScanBytesPerHandle);
    if (!next_record_) {
      log_ended_ = reader_->finished();
      if (!log_ended_) return 0;  // garbage so far: the caller may stop before the rest
    } else if (pacer_) {
      next_due_s_ = pacer_->DueSeconds(next_record_->timestamp_us);
    }
  }
  if (!next_record_) return -1;  // as liblcm's file provider at the end of a log
  if (pacer_) {
    const std::int64_t now = SteadyMicros();
    if (!start_wall_us_) start_wall_us_ = now;
    const double wait_us =
        static_cast<double>(*start_wall_us_) + next_due_s_ * 1e6 - static_cast<double>(now);
    if (wait_us > 0.0) {
      if (timeout_ms >= 0 && wait_us > 1000.0 * timeout_ms) {
        std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
        return 0;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(static_cast<std::int64_t>(wait_us)));
    }
  }
  const LogRecord record = std::move(*next_record_);
  next_record_.reset();
  DeliverOwn(record.channel, record.data, record.timestamp_us);
  return 1;
}

int LcmBus::Handle(int timeout_ms) {
  switch (kind_) {
    case Kind::kFileRead:
      return HandleFile(timeout_ms);
    case Kind::kUdpm: {
      if (!udpm_) {  // nothing subscribed: nothing to receive
        if (timeout_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
        return 0;
      }
      std::optional<UdpmMessage> message = udpm_->Receive(timeout_ms);
      if (!message) return 0;
      current_sender_ = message->sender;
      DeliverOwn(message->channel, message->data, message->recv_utime);
      current_sender_ = 0;
      return 1;
    }
    case Kind::kFileWrite:
    case Kind::kPublishOnly:
      if (timeout_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return 0;
    case Kind::kMemq:
      break;
  }
  const int status = lcm_handle_timeout(lcm_.get(), timeout_ms);
  if (pending_exception_) std::rethrow_exception(std::exchange(pending_exception_, nullptr));
  return status;
}

void LcmBus::set_queue_capacity(int messages) {
  if (messages < 1) {
    throw std::invalid_argument("LCM queue capacity must be >= 1, got " + std::to_string(messages));
  }
  queue_capacity_ = messages;
}

int LcmBus::fileno() const {
  switch (kind_) {
    case Kind::kUdpm:
      return udpm_ ? udpm_->fd() : -1;
    case Kind::kMemq:
      return lcm_get_fileno(lcm_.get());
    default:
      return -1;
  }
}

std::string LcmBus::ReceiveReport() const {
  if (udpm_ && udpm_->counters().dropped() + udpm_->counters().evicted_sets > 0) {
    return "udpm receive: " + udpm_->counters().Report();
  }
  if (reader_ && reader_->damage().damaged()) return "log: " + reader_->damage().Report();
  return "";
}

}  // namespace sampleline::messaging
