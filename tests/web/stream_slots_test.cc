// Whom a new event stream displaces (messaging/dashboard/stream_slots.h), on a clock of
// the test's own.

#include "messaging/dashboard/stream_slots.h"

#include <gtest/gtest.h>

#include <string>

namespace sampleline::messaging::dashboard {
namespace {

using namespace std::chrono_literals;
using Clock = StreamSlots::Clock;

// The defaults of ServerLimits: 16 streams (stream_threads), 8 per address, 2 s.
constexpr std::size_t kCapacity = 16, kPerClient = 8;
constexpr auto kMinLife = 2s;

TEST(StreamSlots, ALocalHogHoldingEightStreamsYieldsItsOldestToANewBrowser) {
  // Issue 33: every local browser connects from 127.0.0.1; a process holding 8 streams
  // from it made every browser's stream a 503.
  StreamSlots slots(kCapacity, kPerClient, kMinLife);
  const Clock::time_point t0{};
  for (std::uint64_t id = 1; id <= kPerClient; ++id) {
    ASSERT_TRUE(slots.Admit(id, "127.0.0.1", t0 + id * 1ms).admitted);
  }
  const StreamSlots::Admission browser = slots.Admit(100, "127.0.0.1", t0 + 3s);
  EXPECT_TRUE(browser.admitted);
  ASSERT_TRUE(browser.evicted.has_value());
  EXPECT_EQ(*browser.evicted, 1u);  // the oldest
  EXPECT_EQ(slots.OpenFor("127.0.0.1"), kPerClient);
}

TEST(StreamSlots, StreamsYoungerThanTheMinimumLifeAreNotEvicted) {
  StreamSlots slots(kCapacity, kPerClient, kMinLife);
  const Clock::time_point t0{};
  for (std::uint64_t id = 1; id <= kPerClient; ++id) slots.Admit(id, "127.0.0.1", t0);
  // 1 s later every stream is younger than 2 s: the newcomer is refused, none closed.
  const StreamSlots::Admission early = slots.Admit(100, "127.0.0.1", t0 + 1s);
  EXPECT_FALSE(early.admitted);
  EXPECT_TRUE(early.client_full);
  EXPECT_FALSE(early.evicted.has_value());
  // A process that reopens every stream it loses: once all its streams are new, it waits
  // for them to age, and the browser admitted among them keeps its stream that long.
  EXPECT_TRUE(slots.Admit(101, "127.0.0.1", t0 + 2s).admitted);  // evicts 1
  for (std::uint64_t id = 102; id < 102 + kPerClient - 1; ++id) {
    EXPECT_TRUE(slots.Admit(id, "127.0.0.1", t0 + 2s).admitted) << id;  // evicts 2..8
  }
  EXPECT_FALSE(slots.Admit(200, "127.0.0.1", t0 + 3s).admitted);  // all younger than 2 s
}

TEST(StreamSlots, WhenEverySlotIsTakenTheLargestHolderYields) {
  StreamSlots slots(kCapacity, kPerClient, kMinLife);
  const Clock::time_point t0{};
  // Two other loopback addresses hold all 16 slots.
  for (std::uint64_t id = 1; id <= 16; ++id) {
    ASSERT_TRUE(slots.Admit(id, id <= 8 ? "127.0.0.2" : "127.0.0.3", t0).admitted);
  }
  const StreamSlots::Admission browser = slots.Admit(100, "127.0.0.1", t0 + 3s);
  EXPECT_TRUE(browser.admitted);
  ASSERT_TRUE(browser.evicted.has_value());
  EXPECT_EQ(slots.open(), kCapacity);
}

TEST(StreamSlots, AFloodOfOneStreamPerAddressEvictsNobody) {
  // 16 addresses with one stream each (dashboard_flood_test's 500 clients): a newcomer
  // would leave its holder with fewer than itself, so it is refused, as before.
  StreamSlots slots(kCapacity, kPerClient, kMinLife);
  const Clock::time_point t0{};
  for (std::uint64_t id = 1; id <= kCapacity; ++id) {
    slots.Admit(id, "127.0.1." + std::to_string(id), t0);
  }
  const StreamSlots::Admission next = slots.Admit(100, "127.0.2.1", t0 + 10s);
  EXPECT_FALSE(next.admitted);
  EXPECT_FALSE(next.client_full);
  EXPECT_FALSE(next.evicted.has_value());
}

TEST(StreamSlots, ReleaseFreesTheSlotOnceAndIgnoresTheEvicted) {
  StreamSlots slots(2, 2, kMinLife);
  const Clock::time_point t0{};
  slots.Admit(1, "a", t0);
  slots.Admit(2, "a", t0);
  const StreamSlots::Admission third = slots.Admit(3, "a", t0 + 5s);
  ASSERT_EQ(third.evicted, std::optional<std::uint64_t>(1));
  slots.Release(1);  // the evicted stream's connection closes later: nothing to release
  EXPECT_EQ(slots.open(), 2u);
  slots.Release(2);
  slots.Release(2);
  EXPECT_EQ(slots.open(), 1u);
  EXPECT_TRUE(slots.Admit(4, "b", t0 + 5s).admitted);
}

}  // namespace
}  // namespace sampleline::messaging::dashboard
