#pragma once

// Sequence accounting of received messages, per sender (issue 33). A publisher numbers its
// messages 0, 1, 2, ...: a gap is messages lost, a step back a reordering, a duplicate or a
// restart. What arrives is untrusted: anyone on the group may send any number, so
//  - each sender (udpm: source address and port) is followed on its own: a forger's
//    numbers never make the twin's messages look lost or reordered;
//  - a step forward larger than kMaxGap is a jump (a restart or a forged number), counted
//    as one, not as that many lost messages;
//  - every total saturates at UINT64_MAX instead of wrapping;
//  - at most kMaxSenders are followed; a new one beyond them displaces the one heard from
//    least recently.

#include <cstddef>
#include <cstdint>
#include <list>

namespace sampleline::messaging {

struct SequenceCounts {
  std::uint64_t missing = 0;    // messages skipped (gaps up to kMaxGap)
  std::uint64_t backwards = 0;  // steps back or repeats
  std::uint64_t jumps = 0;      // steps forward over kMaxGap
};

class SequenceTracker {
 public:
  /// Senders followed at once (the twin is one; lcm-logplayer another).
  static constexpr std::size_t kMaxSenders = 64;
  /// The longest gap counted as lost messages: 2^20 is about 100 s of the twin's fastest
  /// publishing (1e4 messages/s, messaging/README.md) lost in one stretch.
  static constexpr std::uint64_t kMaxGap = std::uint64_t{1} << 20;

  void Observe(std::uint64_t sender, std::int64_t seq);

  /// Over every sender, saturating.
  const SequenceCounts& totals() const { return totals_; }
  /// One sender's counts; nullptr if it was never heard from or was displaced.
  const SequenceCounts* ForSender(std::uint64_t sender) const;
  std::uint64_t displaced_senders() const { return displaced_; }

 private:
  struct Sender {
    std::uint64_t key = 0;
    std::int64_t last_seq = 0;
    SequenceCounts counts;
  };
  std::list<Sender> senders_;  // most recently heard first
  SequenceCounts totals_;
  std::uint64_t displaced_ = 0;
};

}  // namespace sampleline::messaging
