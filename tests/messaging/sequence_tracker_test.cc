// Sequence accounting under forged numbers (issue 33 finding 4: forged sequence numbers
// pushed seq_missing to 8.8e18).

#include "messaging/sequence_tracker.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "messaging/codec.h"
#include "messaging/decoder.h"

namespace sampleline::messaging {
namespace {

constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

TEST(SequenceTracker, AForgersNumbersLeaveTheTwinsCountsExact) {
  SequenceTracker tracker;
  constexpr std::uint64_t kTwin = 1, kForger = 2;
  // The twin sends 0..9999 and loses 10 and 20 (2 missing); between every two of its
  // messages the forger sends an extreme number.
  const std::int64_t forged[] = {kMax, kMin, 8'800'000'000'000'000'000, 0,
                                 5'000'000'000'000'000'000};
  int k = 0;
  for (std::int64_t seq = 0; seq < 10000; ++seq) {
    if (seq != 10 && seq != 20) tracker.Observe(kTwin, seq);
    tracker.Observe(kForger, forged[k++ % 5]);
  }
  const SequenceCounts* twin = tracker.ForSender(kTwin);
  ASSERT_NE(twin, nullptr);
  EXPECT_EQ(twin->missing, 2u);
  EXPECT_EQ(twin->backwards, 0u);
  EXPECT_EQ(twin->jumps, 0u);
  // The forger's steps are all jumps (over kMaxGap) or backwards: none is counted as lost
  // messages, so the total is the twin's 2, where the old count reached 8.8e18 and more.
  EXPECT_EQ(tracker.totals().missing, 2u);
  const SequenceCounts* forger = tracker.ForSender(kForger);
  ASSERT_NE(forger, nullptr);
  EXPECT_EQ(forger->jumps + forger->backwards, 10000u - 1u);  // every step but the first
}

TEST(SequenceTracker, GapsUpToTheLimitAreLossesAndTotalsSaturate) {
  SequenceTracker tracker;
  tracker.Observe(0, 0);
  tracker.Observe(0, static_cast<std::int64_t>(SequenceTracker::kMaxGap) + 1);  // gap of kMaxGap
  EXPECT_EQ(tracker.totals().missing, SequenceTracker::kMaxGap);
  EXPECT_EQ(tracker.totals().jumps, 0u);
  tracker.Observe(0, kMin);  // back
  tracker.Observe(0, kMax);  // INT64_MIN to INT64_MAX: 2^64 - 2 skipped, a jump, no overflow
  EXPECT_EQ(tracker.totals().backwards, 1u);
  EXPECT_EQ(tracker.totals().jumps, 1u);
  EXPECT_EQ(tracker.totals().missing, SequenceTracker::kMaxGap);
}

TEST(SequenceTracker, SendersBeyondTheCapDisplaceTheLeastRecent) {
  SequenceTracker tracker;
  for (std::uint64_t s = 0; s < SequenceTracker::kMaxSenders + 10; ++s) tracker.Observe(s, 0);
  EXPECT_EQ(tracker.displaced_senders(), 10u);
  EXPECT_EQ(tracker.ForSender(0), nullptr);
  EXPECT_NE(tracker.ForSender(SequenceTracker::kMaxSenders + 9), nullptr);
}

TEST(SequenceTracker, TheDecoderCountsPerSender) {
  Decoder decoder;
  std::vector<std::uint8_t> bytes;
  auto send = [&](std::int64_t seq, std::uint64_t sender) {
    lcmt::twin_status_t m{};
    m.seq = seq;
    m.state_name = "running";
    EncodeInto(m, &bytes);
    ASSERT_TRUE(decoder.Decode("SAMPLELINE_STATUS", bytes, 0, sender));
  };
  send(0, 7);
  send(8'800'000'000'000'000'000, 9);  // a forger's first number
  send(1, 7);
  send(kMax, 9);
  send(2, 7);
  EXPECT_EQ(decoder.counters().seq_missing, 0u);
  EXPECT_EQ(decoder.counters().seq_backwards, 0u);
  EXPECT_EQ(decoder.counters().seq_jumps, 1u);  // the forger's 8.8e18 to INT64_MAX
}

}  // namespace
}  // namespace sampleline::messaging
