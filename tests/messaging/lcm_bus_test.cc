// The LCM bus on the in-process provider, and LCM log files.

#include "messaging/lcm_bus.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "messaging/log_file.h"
#include "messaging/rate_limited_bus.h"
#include "tests/messaging/test_utilities/bus_helpers.h"
#include "tests/messaging/test_utilities/temp_path.h"

namespace sampleline::messaging {
namespace {

using testing::Drain;

std::vector<std::uint8_t> Bytes(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (int v : values) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

std::filesystem::path TempPath(const std::string& name) { return testing::TempLogPath(name); }

TEST(LcmBusTest, MemqDeliversInPublishOrderToMatchingSubscriptions) {
  LcmBus bus("memq://");
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> got;
  bus.Subscribe("A_.*",
                [&](const std::string& channel, std::span<const std::uint8_t> data, std::int64_t) {
                  got.emplace_back(channel, std::vector(data.begin(), data.end()));
                });
  bus.Publish("A_X", Bytes({1}));
  bus.Publish("B_X", Bytes({2}));  // no subscription matches
  bus.Publish("A_Y", Bytes({3, 4}));
  Drain(&bus);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].first, "A_X");
  EXPECT_EQ(got[0].second, Bytes({1}));
  EXPECT_EQ(got[1].first, "A_Y");
  EXPECT_EQ(got[1].second, Bytes({3, 4}));
}

TEST(LcmBusTest, HandlerExceptionIsRethrownFromHandleAndTheBusGoesOn) {
  // LCM's C dispatcher must never be unwound through (the Cantera rule: a C callback is never
  // unwound by a C++ exception): the exception is held and rethrown once lcm_handle has returned.
  LcmBus bus("memq://");
  int calls = 0;
  const SubscriptionId id =
      bus.Subscribe("C", [&](const std::string&, std::span<const std::uint8_t>, std::int64_t) {
        ++calls;
        if (calls == 1) throw std::runtime_error("handler failed");
      });
  bus.Publish("C", Bytes({1}));
  EXPECT_THROW(Drain(&bus), std::runtime_error);
  bus.Publish("C", Bytes({2}));
  Drain(&bus);
  EXPECT_EQ(calls, 2);
  bus.Unsubscribe(id);
  bus.Publish("C", Bytes({3}));
  Drain(&bus);
  EXPECT_EQ(calls, 2);  // unsubscribed: not called again
}

TEST(LcmBusTest, BadUrlIsAUserError) {
  EXPECT_THROW(LcmBus("nosuchprovider://x"), std::invalid_argument);
  EXPECT_THROW(LogReader("/nonexistent/dir/log.lcm"), std::invalid_argument);
}

TEST(RateLimitedBusTest, BurstThenRate) {
  LcmBus bus("memq://");
  int got = 0;
  bus.Subscribe(".*",
                [&](const std::string&, std::span<const std::uint8_t>, std::int64_t) { ++got; });
  RateLimitedBus limited(&bus, 2000.0, 20);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 120; ++i) EXPECT_TRUE(limited.Publish("X", Bytes({i})));
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Drain(&bus);
  EXPECT_EQ(got, 120);  // slowed down, nothing dropped
  // 20 go at once, the other 100 at 2000/s: at least 0.05 s (sleeps never end early); the
  // upper bound only catches a limiter far slower than asked (loaded CI: generous).
  EXPECT_GE(wall_s, 0.05);
  EXPECT_LT(wall_s, 0.5);
  EXPECT_GT(limited.waited_s(), 0.04);
  EXPECT_THROW(RateLimitedBus(&bus, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(RateLimitedBus(&bus, 10.0, 0), std::invalid_argument);
}

TEST(LogFileTest, WrittenEventsReadBackInOrder) {
  const auto path = TempPath("log_file_test");
  {
    LogWriter writer(path.string());
    writer.Write("CH_A", Bytes({1, 2, 3}), 10);
    writer.Write("CH_B", Bytes({}), 20);
    writer.Write("CH_A", Bytes({4}), 20);
    EXPECT_EQ(writer.events_written(), 3);
  }
  const std::vector<LogRecord> records = ReadAllRecords(path.string());
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].channel, "CH_A");
  EXPECT_EQ(records[0].timestamp_us, 10);
  EXPECT_EQ(records[0].data, Bytes({1, 2, 3}));
  EXPECT_EQ(records[1].channel, "CH_B");
  EXPECT_TRUE(records[1].data.empty());
  EXPECT_EQ(records[2].timestamp_us, 20);
  EXPECT_EQ(records[2].event_number, 2);
  std::filesystem::remove(path);
}

TEST(LogFileTest, FileProviderWritesALogDirectly) {
  // file://PATH?mode=w is LCM's own log writer: publishing on it is recording.
  const auto path = TempPath("file_provider_test");
  {
    LcmBus bus("file://" + path.string() + "?mode=w");
    EXPECT_TRUE(bus.Publish("X", Bytes({7, 8})));
    EXPECT_TRUE(bus.Publish("Y", Bytes({9})));
  }
  const std::vector<LogRecord> records = ReadAllRecords(path.string());
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].channel, "X");
  EXPECT_EQ(records[1].data, Bytes({9}));
  // And file://PATH?mode=r plays it back through Handle, ending with -1 (platform-notes).
  LcmBus reader("file://" + path.string() + "?mode=r&speed=0");
  int got = 0;
  reader.Subscribe(".*",
                   [&](const std::string&, std::span<const std::uint8_t>, std::int64_t) { ++got; });
  int status = 0;
  for (int i = 0; i < 10 && status >= 0; ++i) status = reader.Handle(1000);
  EXPECT_EQ(got, 2);
  EXPECT_LT(status, 0);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sampleline::messaging
