// Crafted logs read in bounded time (issue 33 finding 5): timestamps INT64_MIN then
// INT64_MAX (a signed overflow in replay and in the file source: UBSan aborted), a
// silence of 1e12 us (replay slept 11.6 days), a file of repeated sync words (each fake
// sync re-read 64 KiB: 2.6 s per MB). Bounds are asserted as counts and bytes.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"
#include "messaging/log_pacer.h"
#include "messaging/replay.h"
#include "test_utilities/temp_path.h"

namespace sampleline::messaging {
namespace {

constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

std::filesystem::path LogWithTimestamps(const std::string& name,
                                        const std::vector<std::int64_t>& stamps_us) {
  const auto path = testing::TempLogPath(name);
  LogWriter log(path.string());
  for (std::int64_t t : stamps_us) log.Write("SAMPLELINE_X", std::vector<std::uint8_t>{1, 2}, t);
  return path;
}

// `bytes` of repeated sync words: every 4 bytes a fake record whose header's lengths (the
// next sync words, read as int32: negative) are impossible.
std::filesystem::path SyncFlood(const std::string& name, std::size_t bytes) {
  const auto path = testing::TempLogPath(name);
  std::vector<std::uint8_t> flood(bytes);
  for (std::size_t i = 0; i < bytes; ++i) {
    flood[i] = std::vector<std::uint8_t>{0xED, 0xA1, 0xDA, 0x01}[i % 4];
  }
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(flood.data()), static_cast<std::streamsize>(bytes));
  return path;
}

std::uint64_t BytesFetchedReading(const std::filesystem::path& path) {
  LogReader reader(path.string());
  while (reader.Next()) {
  }
  EXPECT_TRUE(reader.finished());
  EXPECT_GT(reader.damage().bad_headers, 0u);
  return reader.bytes_fetched();
}

TEST(LogHostile, TimestampExtremesReplayWithoutOverflow) {
  const auto path = LogWithTimestamps("ts_extremes", {kMin, kMax, kMin, 0});
  LcmBus bus("memq://");
  ReplayPacing pacing;
  pacing.max_gap_s = 0.001;
  std::vector<double> said;
  pacing.on_gap_capped = [&said](double asked_s) { said.push_back(asked_s); };
  const ReplayStats stats = ReplayLog(path.string(), 1.0, &bus, pacing);
  EXPECT_EQ(stats.messages, 4u);
  // INT64_MIN to INT64_MAX is 2^64 - 1 us = 1.8447e13 s, cut to 1 ms and said; the steps
  // back wait nothing and INT64_MIN to 0 is 9.2e12 s, also cut.
  EXPECT_EQ(stats.gaps_capped, 2u);
  ASSERT_EQ(said.size(), 2u);
  EXPECT_DOUBLE_EQ(said[0], 18446744073709.551615);
  EXPECT_DOUBLE_EQ(stats.log_span_s, 9223372036854.775808);  // INT64_MIN to 0
  std::filesystem::remove(path);
}

TEST(LogHostile, TheFileSourceCapsGapsAndSurvivesExtremes) {
  const auto path = LogWithTimestamps("ts_source", {kMin, kMax, 0, 1'000'000'000'000});
  LcmBus bus("file://" + path.string() + "?speed=1&max_gap=0.001");
  int got = 0;
  bus.Subscribe(".*",
                [&](const std::string&, std::span<const std::uint8_t>, std::int64_t) { ++got; });
  // Bounded: 4 records, each due at most 1 ms after the one before; 100 ms per Handle.
  int calls = 0;
  while (bus.Handle(100) >= 0 && calls < 100) ++calls;
  EXPECT_EQ(got, 4);
  // MIN to MAX and 0 to 1e12 us (11.6 days) cut to 1 ms; MAX to 0 goes back: no wait.
  EXPECT_EQ(bus.log_gaps_capped(), 2u);
  std::filesystem::remove(path);
}

TEST(LogPacer, WaitsAreTheRecordedSpacingOverTheSpeedCappedAtTheGap) {
  LogPacer pacer(2.0, 5.0);
  EXPECT_EQ(pacer.DueSeconds(1'000'000), 0.0);
  EXPECT_DOUBLE_EQ(pacer.DueSeconds(3'000'000), 1.0);          // 2 s recorded at 2x
  EXPECT_DOUBLE_EQ(pacer.DueSeconds(2'000'000), 1.0);          // back: no wait
  EXPECT_DOUBLE_EQ(pacer.DueSeconds(1'000'002'000'000), 6.0);  // 1e6 s: cut to 5 s
  EXPECT_EQ(pacer.gaps_capped(), 1u);
  EXPECT_DOUBLE_EQ(pacer.longest_gap_s(), 500000.0);  // 1e12 us / 2
  EXPECT_THROW(LogPacer(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(LogPacer(1.0, 0.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(MicrosBetween(kMin, kMax), 18446744073709551615.0);
  EXPECT_DOUBLE_EQ(MicrosBetween(kMax, kMin), -18446744073709551615.0);
}

TEST(LogHostile, ASyncFloodIsReadInOnePass) {
  // 256 KiB and 512 KiB of sync words (65 536 and 131 072 fake records). Before the
  // window each fake sync fetched a 64 KiB block: 256 KiB cost ~4 GiB of reads.
  constexpr std::size_t kBytes = 256 * 1024;
  const auto small = SyncFlood("flood_small", kBytes);
  const auto large = SyncFlood("flood_large", 2 * kBytes);
  const std::uint64_t fetched_small = BytesFetchedReading(small);
  const std::uint64_t fetched_large = BytesFetchedReading(large);
  // Each byte about once: at most the file, plus a 3-byte overlap and a re-read header
  // (28 bytes) per window refill, plus one window (64 KiB) of slack.
  EXPECT_LE(fetched_small, kBytes + LogWindow::kDefaultWindowBytes);
  EXPECT_GE(fetched_small, kBytes);
  // Twice the file, twice the reads (not four times), within 5 %.
  const double ratio = static_cast<double>(fetched_large) / static_cast<double>(fetched_small);
  EXPECT_NEAR(ratio, 2.0, 0.1);
  std::filesystem::remove(small);
  std::filesystem::remove(large);
}

TEST(LogHostile, TheFileSourceReturnsWithinOneStretchOfGarbage) {
  // The dashboard stops between two Handle() calls: on 4 MiB of sync words each call
  // moves at most 1 MiB (kFileScanBytesPerHandle) before it returns, so there are at
  // least 4 calls, not one 4 MiB call (40 s for 15 MB before the window).
  constexpr std::size_t kBytes = 4u << 20;
  const auto path = SyncFlood("flood_source", kBytes);
  LcmBus bus("file://" + path.string() + "?speed=0");
  bus.Subscribe(".*", [](const std::string&, std::span<const std::uint8_t>, std::int64_t) {});
  int idle_calls = 0;
  std::uint64_t most_per_call = 0;
  std::uint64_t before = 0;
  int status = 0;
  while ((status = bus.Handle(100)) == 0 && idle_calls < 100) {
    ++idle_calls;
    const std::uint64_t fetched = bus.log_reader()->bytes_fetched();
    most_per_call = std::max(most_per_call, fetched - before);
    before = fetched;
  }
  EXPECT_EQ(status, -1);  // then the end
  EXPECT_GE(idle_calls, 3);
  // 1 MiB of scanning plus at most one window fetched ahead.
  EXPECT_LE(most_per_call, (1u << 20) + 2 * LogWindow::kDefaultWindowBytes);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sampleline::messaging
