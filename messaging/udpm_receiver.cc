#include "messaging/udpm_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "messaging/lcm_url.h"

namespace sampleline::messaging {
namespace {

constexpr std::uint32_t kShortMagic = 0x4C433032;     // "LC02"
constexpr std::uint32_t kFragmentMagic = 0x4C433033;  // "LC03"
constexpr std::size_t kShortHeader = 8;
constexpr std::size_t kFragmentHeader = 20;
constexpr std::size_t kMaxDatagram = 65536;

std::uint32_t U32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}
std::uint16_t U16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }

[[noreturn]] void BadUrl(const std::string& url, const std::string& why) {
  throw std::invalid_argument("LCM URL \"" + url + "\": " + why +
                              " (expected udpm://GROUP:PORT?ttl=N&recv_buf_size=BYTES, GROUP a "
                              "multicast IPv4 address 224.0.0.0-239.255.255.255)");
}

int ParseInt(const std::string& url, const std::string& key, const std::string& text, long lo,
             long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi) {
    BadUrl(url, key + "=" + text + " is not a whole number from " + std::to_string(lo) + " to " +
                    std::to_string(hi));
  }
  return static_cast<int>(v);
}

std::int64_t NowMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

UdpmUrl ParseUdpmUrl(const std::string& url) {
  constexpr std::string_view kScheme = "udpm://";
  if (url.compare(0, kScheme.size(), kScheme) != 0) BadUrl(url, "not a udpm:// URL");
  UdpmUrl out;
  const LcmUrlParts parts = SplitLcmUrl(url, std::string(kScheme));
  const std::string& rest = parts.address;
  if (!rest.empty()) {
    const auto colon = rest.find(':');
    out.group = rest.substr(0, colon);
    if (colon != std::string::npos) {
      out.port = ParseInt(url, "port", rest.substr(colon + 1), 1, 65535);
    }
  }
  in_addr addr{};
  if (::inet_pton(AF_INET, out.group.c_str(), &addr) != 1) {
    BadUrl(url, "\"" + out.group + "\" is not an IPv4 address");
  }
  if ((ntohl(addr.s_addr) >> 28) != 0xE) BadUrl(url, out.group + " is not a multicast address");
  for (const auto& [key, value] : parts.options) {
    if (key == "ttl") {
      out.ttl = ParseInt(url, key, value, 0, 255);
    } else if (key == "recv_buf_size") {
      out.recv_buf_size = ParseInt(url, key, value, 0, 1 << 30);
    } else if (key == "transmit_only") {
      // A publisher's option; a subscriber receives regardless.
    } else {
      BadUrl(url, "unknown option \"" + key + "\" (allowed: ttl, recv_buf_size, transmit_only)");
    }
  }
  return out;
}

std::string UdpmCounters::Report() const {
  std::ostringstream s;
  s << "datagrams " << datagrams << ", messages " << messages << ", dropped " << dropped()
    << " (bad datagrams " << bad_datagrams << ", bad fragments " << bad_fragments << ", oversize "
    << oversize << ", orphan fragments " << orphan_fragments << "), incomplete messages evicted "
    << evicted_sets;
  if (!last_problem.empty()) s << "; last problem: " << last_problem;
  return s.str();
}

void UdpmParser::Drop(std::uint64_t* counter, std::string why) {
  ++*counter;
  counters_.last_problem = std::move(why);
}

std::optional<std::string> UdpmParser::Channel(std::span<const std::uint8_t> d) {
  const std::size_t limit = std::min(d.size(), limits_.max_channel_bytes + 1);
  const auto nul = std::find(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(limit), 0);
  if (nul == d.begin() + static_cast<std::ptrdiff_t>(limit) || nul == d.begin()) {
    Drop(&counters_.bad_datagrams, "channel name empty, unterminated or over " +
                                       std::to_string(limits_.max_channel_bytes) + " bytes");
    return std::nullopt;
  }
  return std::string(d.begin(), nul);
}

std::optional<UdpmMessage> UdpmParser::Feed(std::span<const std::uint8_t> datagram,
                                            std::uint64_t sender, std::int64_t recv_utime) {
  ++counters_.datagrams;
  if (datagram.size() < kShortHeader) {
    Drop(&counters_.bad_datagrams, std::to_string(datagram.size()) + "-byte datagram");
    return std::nullopt;
  }
  const std::uint32_t magic = U32(datagram.data());
  std::optional<UdpmMessage> out;
  if (magic == kShortMagic) {
    out = Short(datagram, recv_utime);
  } else if (magic == kFragmentMagic) {
    out = Fragment(datagram, sender, recv_utime);
  } else {
    Drop(
        &counters_.bad_datagrams, "unknown magic 0x" + [&] {
          std::ostringstream h;
          h << std::hex << magic;
          return h.str();
        }());
  }
  if (out) {
    ++counters_.messages;
    out->sender = sender;
  }
  return out;
}

std::optional<UdpmMessage> UdpmParser::Short(std::span<const std::uint8_t> d,
                                             std::int64_t recv_utime) {
  const std::span<const std::uint8_t> body = d.subspan(kShortHeader);
  std::optional<std::string> channel = Channel(body);
  if (!channel) return std::nullopt;
  const std::span<const std::uint8_t> payload = body.subspan(channel->size() + 1);
  if (payload.size() > limits_.max_message_bytes) {
    Drop(&counters_.oversize, std::to_string(payload.size()) + "-byte message on " + *channel);
    return std::nullopt;
  }
  return UdpmMessage{std::move(*channel), {payload.begin(), payload.end()}, recv_utime, 0};
}

std::optional<UdpmMessage> UdpmParser::Fragment(std::span<const std::uint8_t> d,
                                                std::uint64_t sender, std::int64_t recv_utime) {
  if (d.size() < kFragmentHeader) {
    Drop(&counters_.bad_datagrams, std::to_string(d.size()) + "-byte fragment datagram");
    return std::nullopt;
  }
  FragmentHeader h;
  h.seqno = U32(d.data() + 4);
  h.msg_size = U32(d.data() + 8);
  h.offset = U32(d.data() + 12);
  h.fragment_no = U16(d.data() + 16);
  h.fragments = U16(d.data() + 18);
  std::span<const std::uint8_t> body = d.subspan(kFragmentHeader);

  auto set = std::find_if(sets_.begin(), sets_.end(),
                          [&](const FragmentSet& s) { return s.sender == sender; });
  // A new message from a sender replaces the one it left unfinished (as LCM does).
  if (set != sets_.end() &&
      (set->seqno != h.seqno || set->data.size() != h.msg_size || set->fragments != h.fragments)) {
    sets_.erase(set);
    set = sets_.end();
    ++counters_.evicted_sets;
  }
  if (h.fragments == 0 || h.fragment_no >= h.fragments) {
    Drop(&counters_.bad_fragments,
         "fragment " + std::to_string(h.fragment_no) + " of " + std::to_string(h.fragments));
    return std::nullopt;
  }
  if (h.msg_size > limits_.max_message_bytes) {
    Drop(&counters_.oversize, std::to_string(h.msg_size) + "-byte fragmented message (cap " +
                                  std::to_string(limits_.max_message_bytes) + ")");
    return std::nullopt;
  }
  // Fragment 0 carries the channel before its bytes.
  std::optional<std::string> channel;
  if (h.fragment_no == 0) {
    channel = Channel(body);
    if (!channel) return std::nullopt;
    body = body.subspan(channel->size() + 1);
    if (set != sets_.end() && set->channel != *channel) {
      Drop(&counters_.bad_fragments, "fragment 0 repeated with another channel");
      return std::nullopt;
    }
  }
  set = AdmitFragment(set, h, sender, channel, recv_utime);
  if (set == sets_.end()) return std::nullopt;
  // In 64 bits: liblcm's uint32 sum wrapped here.
  if (std::uint64_t{h.offset} + body.size() > set->data.size()) {
    Drop(&counters_.bad_fragments, "fragment " + std::to_string(h.fragment_no) + " at offset " +
                                       std::to_string(h.offset) + " with " +
                                       std::to_string(body.size()) + " bytes overruns a " +
                                       std::to_string(set->data.size()) + "-byte message");
    return std::nullopt;
  }
  std::copy(body.begin(), body.end(), set->data.begin() + static_cast<std::ptrdiff_t>(h.offset));
  if (!set->have[h.fragment_no]) {
    set->have[h.fragment_no] = true;
    ++set->received;
  }
  if (set->received < set->fragments) return std::nullopt;
  UdpmMessage out{std::move(set->channel), std::move(set->data), set->recv_utime, sender};
  sets_.erase(set);
  return out;
}

UdpmParser::SetIterator UdpmParser::AdmitFragment(SetIterator set, const FragmentHeader& h,
                                                  std::uint64_t sender,
                                                  std::optional<std::string>& channel,
                                                  std::int64_t recv_utime) {
  if (set != sets_.end()) {
    sets_.splice(sets_.begin(), sets_, set);  // most recently fed first
    return sets_.begin();
  }
  if (h.fragment_no != 0) {
    Drop(&counters_.orphan_fragments,
         "fragment " + std::to_string(h.fragment_no) + " of a message whose fragment 0 never came");
    return sets_.end();
  }
  if (h.fragments > std::max<std::uint32_t>(h.msg_size, 1)) {
    Drop(&counters_.bad_fragments,
         std::to_string(h.fragments) + " fragments for " + std::to_string(h.msg_size) + " bytes");
    return sets_.end();
  }
  if (sets_.size() >= limits_.max_fragment_sets) {
    sets_.pop_back();  // the least recently fed
    ++counters_.evicted_sets;
  }
  FragmentSet fresh;
  fresh.sender = sender;
  fresh.seqno = h.seqno;
  fresh.fragments = h.fragments;
  fresh.channel = std::move(*channel);
  fresh.data.assign(h.msg_size, 0);
  fresh.have.assign(h.fragments, false);
  fresh.recv_utime = recv_utime;
  sets_.push_front(std::move(fresh));
  return sets_.begin();
}

UdpmReceiver::UdpmReceiver(const UdpmUrl& url, UdpmLimits limits)
    : parser_(limits), buffer_(kMaxDatagram) {
  auto fail = [&](const char* what) {
    const std::string error = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw std::invalid_argument("udpm receive on " + url.group + ":" + std::to_string(url.port) +
                                ": " + what + ": " + error);
  };
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) fail("socket");
  // Several listeners on one host share the group's port (as liblcm's do).
  const int one = 1;
  if (::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one)) != 0) fail("SO_REUSEADDR");
  if (url.recv_buf_size > 0 && ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &url.recv_buf_size,
                                            sizeof(url.recv_buf_size)) != 0) {
    fail("SO_RCVBUF");
  }
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_ANY);
  local.sin_port = htons(static_cast<std::uint16_t>(url.port));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof(local)) != 0) fail("bind");
  ip_mreq group{};
  ::inet_pton(AF_INET, url.group.c_str(), &group.imr_multiaddr);
  group.imr_interface.s_addr = htonl(INADDR_ANY);
  if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &group, sizeof(group)) != 0) {
    fail("joining the multicast group");
  }
}

UdpmReceiver::~UdpmReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<UdpmMessage> UdpmReceiver::Receive(int timeout_ms) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(std::max(timeout_ms, 0));
  while (true) {
    sockaddr_in from{};
    socklen_t from_len = sizeof(from);
    const ssize_t n = ::recvfrom(fd_, buffer_.data(), buffer_.size(), 0,
                                 reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n >= 0) {
      const std::uint64_t sender =
          (std::uint64_t{ntohl(from.sin_addr.s_addr)} << 16) | ntohs(from.sin_port);
      std::optional<UdpmMessage> message =
          parser_.Feed({buffer_.data(), static_cast<std::size_t>(n)}, sender, NowMicros());
      if (message) return message;
      // Garbage costs one datagram's work; a flood of it must not hold the caller past
      // its deadline.
      if (timeout_ms >= 0 && std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      continue;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      throw std::runtime_error(std::string("udpm receive failed: ") + std::strerror(errno));
    }
    int wait_ms = -1;
    if (timeout_ms >= 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      wait_ms = static_cast<int>(left.count());
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, wait_ms);
    if (ready == 0) return std::nullopt;
    if (ready < 0 && errno != EINTR) {
      throw std::runtime_error(std::string("udpm poll failed: ") + std::strerror(errno));
    }
  }
}

}  // namespace sampleline::messaging
