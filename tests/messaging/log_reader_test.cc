// Our LCM log reader on damaged and hostile files (issue #17 item 2): every length is
// bounded before anything is allocated, damage is counted and located, nothing crashes.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"
#include "tests/messaging/test_utilities/temp_path.h"

namespace sampleline::messaging {
namespace {

using Bytes = std::vector<std::uint8_t>;

void Put(Bytes* out, std::uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

/// One record as the eventlog format lays it out (log_file.h).
Bytes Record(std::int64_t event, std::int64_t timestamp, const std::string& channel,
             std::int64_t channel_bytes, std::int64_t data_bytes, const Bytes& tail) {
  Bytes out;
  Put(&out, kEventlogMagic, 4);
  Put(&out, static_cast<std::uint64_t>(event), 8);
  Put(&out, static_cast<std::uint64_t>(timestamp), 8);
  Put(&out, static_cast<std::uint64_t>(channel_bytes), 4);
  Put(&out, static_cast<std::uint64_t>(data_bytes), 4);
  out.insert(out.end(), channel.begin(), channel.end());
  out.insert(out.end(), tail.begin(), tail.end());
  return out;
}

Bytes Good(std::int64_t event, const std::string& channel, const Bytes& data) {
  return Record(event, 1000 * event, channel, static_cast<std::int64_t>(channel.size()),
                static_cast<std::int64_t>(data.size()), data);
}

std::filesystem::path WriteFile(const std::string& name, const Bytes& bytes) {
  const auto path = testing::TempLogPath(name);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return path;
}

TEST(LogReaderTest, Issue17Reproducer2A45ByteLogIsCutShortNotACrash) {
  // struct.pack('>Iqqii', 0xEDA1DA01, 0, 0, 16, 0x7fffffff) + b'SAMPLELINE_CYCLEx': liblcm's
  // reader did calloc(datalen + 1) with datalen 0x7fffffff and crashed.
  const std::string channel = "SAMPLELINE_CYCLE";
  const auto path = WriteFile("repro2", Record(0, 0, channel, 16, 0x7fffffff, {'x'}));
  ASSERT_EQ(std::filesystem::file_size(path), 45u);
  LogReader reader(path.string());
  EXPECT_TRUE(reader.starts_with_record());
  EXPECT_FALSE(reader.Next().has_value());
  EXPECT_TRUE(reader.damage().truncated);
  // The record claims 16 + 2^31 - 1 bytes after its 28-byte header; 17 are there.
  EXPECT_NE(reader.damage().truncation.find("record 1 at byte 0"), std::string::npos);
  EXPECT_NE(reader.damage().truncation.find("2147483663"), std::string::npos);
  EXPECT_NE(reader.damage().truncation.find("17"), std::string::npos);
  // The same file through a file:// bus (the dashboard's path): ends, never crashes.
  LcmBus bus("file://" + path.string() + "?speed=0");
  int got = 0;
  bus.Subscribe(".*",
                [&](const std::string&, std::span<const std::uint8_t>, std::int64_t) { ++got; });
  EXPECT_LT(bus.Handle(100), 0);
  EXPECT_EQ(got, 0);
  const LogDamage* damage = bus.log_damage();
  EXPECT_TRUE(damage != nullptr && damage->truncated);
  EXPECT_NE(bus.ReceiveReport().find("cut short"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(LogReaderTest, GarbageBetweenRecordsIsSkippedAndCounted) {
  Bytes file = Good(0, "A", {1, 2});
  const Bytes garbage = {'n', 'o', 'i', 's', 'e', 0xED, 0xA1};  // half a sync word too
  file.insert(file.end(), garbage.begin(), garbage.end());
  const Bytes second = Good(1, "B", {3});
  file.insert(file.end(), second.begin(), second.end());
  const auto path = WriteFile("garbage", file);
  LogReader reader(path.string());
  const auto a = reader.Next();
  const auto b = reader.Next();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->channel, "A");
  EXPECT_EQ(b->channel, "B");
  EXPECT_EQ(b->data, Bytes({3}));
  // Record A is 28 + 1 + 2 = 31 bytes; B starts after the 7 garbage bytes.
  EXPECT_EQ(b->offset, 31u + 7u);
  EXPECT_FALSE(reader.Next().has_value());
  EXPECT_EQ(reader.damage().skipped_bytes, 7u);
  EXPECT_FALSE(reader.damage().truncated);
  std::filesystem::remove(path);
}

TEST(LogReaderTest, ImpossibleLengthsAndOversizeRecordsAreSkipped) {
  Bytes file = Record(0, 0, "", -5, 3, {});  // negative channel length: a bad header
  const Bytes big(64, 0xAB);
  const Bytes over = Good(1, "BIG", big);  // over a 32-byte data cap, but whole in the file
  const Bytes fine = Good(2, "OK", {9});
  file.insert(file.end(), over.begin(), over.end());
  file.insert(file.end(), fine.begin(), fine.end());
  const auto path = WriteFile("lengths", file);
  LogReadLimits limits;
  limits.max_data_bytes = 32;
  LogReader reader(path.string(), limits);
  const auto r = reader.Next();
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->channel, "OK");
  EXPECT_EQ(reader.damage().bad_headers, 1u);
  EXPECT_EQ(reader.damage().oversize_records, 1u);
  // The bad header (28 bytes) is skipped up to the next sync word.
  EXPECT_EQ(reader.damage().skipped_bytes, 28u);
  EXPECT_FALSE(reader.Next().has_value());
  std::filesystem::remove(path);
}

TEST(LogReaderTest, CutInsideAHeaderOrASyncWordIsTruncation) {
  const Bytes whole = Good(0, "A", {1});
  for (std::size_t keep : {std::size_t{2}, std::size_t{10}}) {
    Bytes file = whole;
    file.insert(file.end(), whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(keep));
    const auto path = WriteFile("cut", file);
    LogReader reader(path.string());
    EXPECT_TRUE(reader.Next().has_value());
    EXPECT_FALSE(reader.Next().has_value());
    EXPECT_TRUE(reader.damage().truncated) << keep;
    EXPECT_NE(reader.damage().truncation.find("record 2"), std::string::npos) << keep;
    std::filesystem::remove(path);
  }
}

TEST(LogReaderTest, TextAndEmptyFilesHaveNoRecords) {
  const std::string text = "a text file, not a log\n";
  const auto path = WriteFile("text", Bytes(text.begin(), text.end()));
  LogReader reader(path.string());
  EXPECT_FALSE(reader.starts_with_record());
  EXPECT_FALSE(reader.Next().has_value());
  EXPECT_EQ(reader.damage().skipped_bytes, text.size());
  const auto empty = WriteFile("empty", {});
  LogReader none(empty.string());
  EXPECT_FALSE(none.starts_with_record());
  EXPECT_FALSE(none.Next().has_value());
  EXPECT_FALSE(none.damage().damaged());
  EXPECT_THROW(LogReader(std::filesystem::temp_directory_path().string()), std::invalid_argument);
  std::filesystem::remove(path);
  std::filesystem::remove(empty);
}

TEST(LogReaderTest, SubscribingOnAWriteUrlIsRefusedAndTheLogKept) {
  // issue #17 item 6: `dashboard --lcm-url 'file://LOG?mode=w'` truncated LOG to 0 bytes.
  const auto path = WriteFile("keep", Good(0, "A", {1, 2, 3}));
  const auto size = std::filesystem::file_size(path);
  {
    LcmBus bus("file://" + path.string() + "?mode=w");
    EXPECT_THROW(
        bus.Subscribe(".*", [](const std::string&, std::span<const std::uint8_t>, std::int64_t) {}),
        std::invalid_argument);
  }
  EXPECT_EQ(std::filesystem::file_size(path), size);
  EXPECT_THROW(LcmBus("file://" + path.string() + "?mode=x"), std::invalid_argument);
  EXPECT_THROW(LcmBus("file://" + path.string() + "?speed=-1"), std::invalid_argument);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sampleline::messaging
