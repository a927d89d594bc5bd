#include "kernel/event_queue.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace sampleline::kernel {
namespace {

std::vector<std::string> Drain(EventQueue& q) {
  std::vector<std::string> order;
  DueEvent e;
  while (q.PopNext(&e))
    order.push_back(q.type(e.type).name + "@" + std::to_string(e.time.micros()));
  return order;
}

TEST(EventQueue, OrdersByTimeThenPriorityThenInsertion) {
  EventQueue q;
  const auto late = q.RegisterType({"late", 5});
  const auto early = q.RegisterType({"early", -5});
  const auto mid = q.RegisterType({"mid", 0});
  // Inserted deliberately out of order; ties at t = 10 us must come out by priority, and
  // equal priorities by insertion order (mid first inserted before mid second).
  q.Schedule(Micros(20), early, nullptr);
  q.Schedule(Micros(10), late, nullptr);
  q.Schedule(Micros(10), mid, nullptr);
  q.Schedule(Micros(10), early, nullptr);
  q.Schedule(Micros(10), mid, nullptr);
  q.Schedule(Micros(5), late, nullptr);
  EXPECT_EQ(Drain(q), (std::vector<std::string>{"late@5", "early@10", "mid@10", "mid@10", "late@10",
                                                "early@20"}));
}

TEST(EventQueue, InsertionOrderBreaksFullTies) {
  EventQueue q;
  const auto t = q.RegisterType({"tick", 0});
  std::vector<int> order;
  for (int i = 0; i < 100; ++i) q.Schedule(Seconds(1), t, [&order, i] { order.push_back(i); });
  DueEvent e;
  while (q.PopNext(&e)) e.handler();
  for (int i = 0; i < 100; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
}

TEST(EventQueue, CancelledEventsNeverFire) {
  EventQueue q;
  const auto t = q.RegisterType({"e", 0});
  int fired = 0;
  const EventId a = q.Schedule(Micros(1), t, [&] { fired += 1; });
  const EventId b = q.Schedule(Micros(2), t, [&] { fired += 10; });
  EXPECT_TRUE(q.Cancel(a));
  EXPECT_FALSE(q.Cancel(a));  // already cancelled
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(q.NextTime(), Micros(2));
  DueEvent e;
  while (q.PopNext(&e)) e.handler();
  EXPECT_EQ(fired, 10);
  EXPECT_FALSE(q.Cancel(b));  // already dispatched
}

TEST(EventQueue, StaleHandleDoesNotCancelAReusedSlot) {
  EventQueue q;
  const auto t = q.RegisterType({"e", 0});
  const EventId a = q.Schedule(Micros(1), t, nullptr);
  ASSERT_TRUE(q.Cancel(a));
  const EventId b = q.Schedule(Micros(3), t, nullptr);  // reuses a's slot
  EXPECT_EQ(a.slot, b.slot);
  EXPECT_FALSE(q.Cancel(a));
  EXPECT_TRUE(q.IsPending(b));
}

TEST(EventQueue, RescheduleMovesAnEventBothWays) {
  EventQueue q;
  const auto t = q.RegisterType({"e", 0});
  std::vector<int> order;
  const EventId a = q.Schedule(Micros(10), t, [&] { order.push_back(1); });
  q.Schedule(Micros(20), t, [&] { order.push_back(2); });
  const EventId c = q.Schedule(Micros(30), t, [&] { order.push_back(3); });
  EXPECT_TRUE(q.Reschedule(a, Micros(40)));  // later: a cut interval lengthened mid-run
  EXPECT_TRUE(q.Reschedule(c, Micros(5)));   // earlier
  EXPECT_EQ(q.TimeOf(a), Micros(40));
  EXPECT_EQ(q.size(), 3u);
  DueEvent e;
  while (q.PopNext(&e)) e.handler();
  EXPECT_EQ(order, (std::vector<int>{3, 2, 1}));
}

TEST(EventQueue, RescheduleToSameTimeGoesBehindEqualEvents) {
  // Documented: a rescheduled event is ordered as if inserted now.
  EventQueue q;
  const auto t = q.RegisterType({"e", 0});
  std::vector<int> order;
  const EventId a = q.Schedule(Micros(10), t, [&] { order.push_back(1); });
  q.Schedule(Micros(10), t, [&] { order.push_back(2); });
  q.Reschedule(a, Micros(10));
  DueEvent e;
  while (q.PopNext(&e)) e.handler();
  EXPECT_EQ(order, (std::vector<int>{2, 1}));
}

TEST(EventQueue, UnknownTypeIsAnError) {
  EventQueue q;
  EXPECT_THROW(q.Schedule(Micros(1), 7, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::kernel

namespace sampleline::kernel {
namespace {

TEST(EventQueue, MatchesASortedReferenceUnderRandomCancelAndReschedule) {
  // 20 000 events with random times (many ties), priorities and insertion order, a third
  // cancelled and a third rescheduled: the dispatch order must be exactly the sort by
  // (time, priority, sequence of the last (re)insertion) of the survivors.
  EventQueue q;
  std::vector<EventTypeId> types;
  for (int p = -2; p <= 2; ++p) {
    std::string name = "priority ";  // appended: GCC 12 gives a false -Wrestrict on "p" + s
    name.append(std::to_string(p));
    types.push_back(q.RegisterType({name, p}));
  }
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> time(0, 500), type(0, 4), action(0, 2);
  struct Ref {
    std::int64_t time;
    int priority;
    std::uint64_t order;
    int id;
    bool live;
  };
  std::vector<Ref> ref;
  std::vector<EventId> ids;
  std::uint64_t order = 0;
  for (int i = 0; i < 20000; ++i) {
    const int t = type(rng);
    const std::int64_t at = time(rng);
    ids.push_back(q.Schedule(Micros(at), types[static_cast<std::size_t>(t)], nullptr));
    ref.push_back({at, t - 2, order++, i, true});
  }
  for (int i = 0; i < 20000; ++i) {
    const int a = action(rng);
    auto& r = ref[static_cast<std::size_t>(i)];
    if (a == 0) {
      ASSERT_TRUE(q.Cancel(ids[static_cast<std::size_t>(i)]));
      r.live = false;
    } else if (a == 1) {
      r.time = time(rng);
      r.order = order++;  // a reschedule counts as a new insertion
      ASSERT_TRUE(q.Reschedule(ids[static_cast<std::size_t>(i)], Micros(r.time)));
    }
  }
  std::vector<Ref> live;
  for (const auto& r : ref) {
    if (r.live) live.push_back(r);
  }
  std::sort(live.begin(), live.end(), [](const Ref& a, const Ref& b) {
    return std::tie(a.time, a.priority, a.order) < std::tie(b.time, b.priority, b.order);
  });
  ASSERT_EQ(q.size(), live.size());
  DueEvent e;
  for (const auto& r : live) {
    ASSERT_TRUE(q.PopNext(&e));
    ASSERT_EQ(e.time.micros(), r.time);
    ASSERT_EQ(q.type(e.type).priority, r.priority);
  }
  EXPECT_FALSE(q.PopNext(&e));
}

}  // namespace
}  // namespace sampleline::kernel
