#pragma once

// Our own receiver of LCM's UDP multicast protocol (udpm://), used whenever a sampleline
// process subscribes on udpm. Datagrams come from anyone on the group and are untrusted:
// liblcm 1.3.1's receive thread crashes on two crafted fragments (it adds a fragment's
// offset to its size in uint32 before the bounds check, issue #17). Publishing stays on
// liblcm (its sender is not exposed to what arrives).
//
// Wire protocol (LCM 1.3.1, big-endian):
//   short message:  "LC02" magic 0x4C433032, uint32 seqno, channel, NUL, payload
//   fragment:       "LC03" magic 0x4C433033, uint32 seqno, uint32 msg_size,
//                   uint32 fragment_offset, uint16 fragment_no, uint16 fragments_in_msg,
//                   then (fragment 0 only) channel, NUL; then the fragment's bytes.
// A fragmented message starts with fragment 0 (LCM's sender sends them in order); its
// fragments share the sender, seqno, msg_size and fragment count.

#include <cstdint>
#include <list>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sampleline::messaging {

/// udpm://GROUP:PORT?ttl=N&recv_buf_size=BYTES (LCM's options; others are refused).
struct UdpmUrl {
  std::string group = "239.255.76.67";
  int port = 7667;
  int ttl = 0;
  int recv_buf_size = 0;  // 0: the kernel's default
};
/// @throws std::invalid_argument with what is wrong and what is allowed.
UdpmUrl ParseUdpmUrl(const std::string& url);

/// Caps of the receiver (messaging/README.md).
struct UdpmLimits {
  /// LCM's limit for a channel name.
  std::size_t max_channel_bytes = 63;
  /// A reassembled message; ours are at most a few kB (a 40-cell pile profile of 127
  /// classes is 41 kB).
  std::size_t max_message_bytes = std::size_t{1} << 20;
  /// Messages being reassembled at once (one per sender); the least recently fed is
  /// dropped for a new one. Bounds reassembly memory to sets x max_message_bytes.
  std::size_t max_fragment_sets = 8;
};

struct UdpmCounters {
  std::uint64_t datagrams = 0;
  std::uint64_t messages = 0;          // complete messages out
  std::uint64_t bad_datagrams = 0;     // unknown magic, too short, bad channel
  std::uint64_t bad_fragments = 0;     // inconsistent or out-of-bounds fragment
  std::uint64_t oversize = 0;          // message over max_message_bytes
  std::uint64_t orphan_fragments = 0;  // a fragment of no message being reassembled
  std::uint64_t evicted_sets = 0;      // incomplete messages dropped for newer ones
  std::string last_problem;

  std::uint64_t dropped() const {
    return bad_datagrams + bad_fragments + oversize + orphan_fragments;
  }
  std::string Report() const;
};

struct UdpmMessage {
  std::string channel;
  std::vector<std::uint8_t> data;
  std::int64_t recv_utime = 0;
  std::uint64_t sender = 0;  // the `sender` key it was fed with
};

/// Datagrams in, messages out: the protocol without the socket (fuzzed on its own).
class UdpmParser {
 public:
  explicit UdpmParser(UdpmLimits limits = {}) : limits_(limits) {}

  /// One datagram from `sender` (any stable key of the source address and port). Returns
  /// the message it completes, if any. Never throws on any bytes.
  std::optional<UdpmMessage> Feed(std::span<const std::uint8_t> datagram, std::uint64_t sender,
                                  std::int64_t recv_utime);

  const UdpmCounters& counters() const { return counters_; }
  std::size_t sets_in_progress() const { return sets_.size(); }

 private:
  struct FragmentSet {
    std::uint64_t sender = 0;
    std::uint32_t seqno = 0;
    std::uint16_t fragments = 0;
    std::uint16_t received = 0;
    std::string channel;
    std::vector<std::uint8_t> data;
    std::vector<bool> have;
    std::int64_t recv_utime = 0;
  };
  /// A fragment datagram's header fields.
  struct FragmentHeader {
    std::uint32_t seqno = 0;
    std::uint32_t msg_size = 0;
    std::uint32_t offset = 0;
    std::uint16_t fragment_no = 0;
    std::uint16_t fragments = 0;
  };
  using SetIterator = std::list<FragmentSet>::iterator;
  std::optional<UdpmMessage> Short(std::span<const std::uint8_t> d, std::int64_t recv_utime);
  std::optional<UdpmMessage> Fragment(std::span<const std::uint8_t> d, std::uint64_t sender,
                                      std::int64_t recv_utime);
  /// The set fragment `h` from `sender` goes into, most recently fed first: `set` (the
  /// sender's, or sets_.end()) moved to the front, else a new one from fragment 0 (taking
  /// `channel`). sets_.end() when the fragment is dropped (counted).
  SetIterator AdmitFragment(SetIterator set, const FragmentHeader& h, std::uint64_t sender,
                            std::optional<std::string>& channel, std::int64_t recv_utime);
  /// The channel name starting at `d[0]` (NUL-terminated), or nullopt (counted).
  std::optional<std::string> Channel(std::span<const std::uint8_t> d);
  void Drop(std::uint64_t* counter, std::string why);

  UdpmLimits limits_;
  UdpmCounters counters_;
  std::list<FragmentSet> sets_;  // most recently fed first
};

/// A socket joined to the group, reading datagrams into a UdpmParser.
class UdpmReceiver {
 public:
  /// @throws std::invalid_argument if the socket cannot be set up (bad group, port busy
  /// without address reuse, no multicast route).
  explicit UdpmReceiver(const UdpmUrl& url, UdpmLimits limits = {});
  ~UdpmReceiver();
  UdpmReceiver(const UdpmReceiver&) = delete;
  UdpmReceiver& operator=(const UdpmReceiver&) = delete;

  /// Waits up to `timeout_ms` (< 0: without limit) for the next complete message.
  std::optional<UdpmMessage> Receive(int timeout_ms);

  int fd() const { return fd_; }
  const UdpmCounters& counters() const { return parser_.counters(); }

 private:
  int fd_ = -1;
  UdpmParser parser_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace sampleline::messaging
