// Bad traffic on our channels: every message that does not decode is counted by reason,
// nothing crashes, and the subscriber goes on decoding good messages afterwards.

#include "messaging/decoder.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "messaging/lcm_bus.h"
#include "tests/messaging/test_utilities/bus_helpers.h"

namespace sampleline::messaging {
namespace {

using testing::Drain;

std::vector<std::uint8_t> StationStateBytes() {
  plant::StationStateEvent e;
  e.time = kernel::SimTime::FromSeconds(1);
  e.station = "vezin";
  e.position = 1.0;
  return Encode(ToMessage(e));
}

std::vector<std::uint8_t> StateWithSeq(std::int64_t seq) {
  lcmt::station_state_t m = ToMessage(plant::StationStateEvent{});
  m.seq = seq;
  return Encode(m);
}

void PutInt32(std::vector<std::uint8_t>* bytes, std::size_t at, std::int32_t value) {
  const auto u = static_cast<std::uint32_t>(value);
  for (int i = 0; i < 4; ++i) {
    (*bytes)[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(u >> (24 - 8 * i));
  }
}

TEST(DecoderTest, CorruptAndForeignMessagesAreCountedAndTheSubscriberKeepsRunning) {
  LcmBus bus("memq://");
  std::vector<DecodedMessage> good;
  Subscriber subscriber(&bus, kDefaultChannelPrefix,
                        [&](const DecodedMessage& m) { good.push_back(m); });

  const std::vector<std::uint8_t> state = StationStateBytes();
  const std::vector<std::uint8_t> alarm = Encode(ToMessage(plant::AlarmEvent{}));

  // 1. Too short to hold a fingerprint.
  bus.Publish("SAMPLELINE_STATE_VEZIN", std::vector<std::uint8_t>{1, 2, 3});
  // 2. Another type on this channel: its fingerprint is not station_state_t's.
  bus.Publish("SAMPLELINE_STATE_VEZIN", alarm);
  // 3. Truncated: the last 5 bytes (part of mode_name) missing.
  bus.Publish("SAMPLELINE_STATE_VEZIN", std::vector<std::uint8_t>(state.begin(), state.end() - 5));
  // 4, 5. The station string's length field (after fingerprint, utime and seq: byte 24)
  // set to 0 and to -5: the generated decoder would assign (size_t)-1 or worse bytes.
  auto zero_length = state;
  PutInt32(&zero_length, 24, 0);
  bus.Publish("SAMPLELINE_STATE_VEZIN", zero_length);
  auto negative_length = state;
  PutInt32(&negative_length, 24, -5);
  bus.Publish("SAMPLELINE_STATE_VEZIN", negative_length);
  // 6. A good message with 3 bytes of garbage after it.
  auto trailing = state;
  trailing.insert(trailing.end(), {9, 9, 9});
  bus.Publish("SAMPLELINE_STATE_VEZIN", trailing);
  // 7. Under our prefix, but not in the catalogue.
  bus.Publish("SAMPLELINE_BOGUS", state);
  // 8. Another twin's prefix: not even delivered to us.
  bus.Publish("OTHERTWIN_STATE_VEZIN", state);
  // 9. And then a good one.
  bus.Publish("SAMPLELINE_STATE_VEZIN", state);
  Drain(&bus);

  const DecoderCounters& c = subscriber.counters();
  EXPECT_EQ(c.received, 8u);  // messages 1-7 and 9; 8 has another prefix
  EXPECT_EQ(c.too_short, 1u);
  EXPECT_EQ(c.wrong_fingerprint, 1u);
  EXPECT_EQ(c.malformed, 3u);  // 3, 4, 5
  EXPECT_EQ(c.trailing_bytes, 1u);
  EXPECT_EQ(c.foreign, 1u);
  EXPECT_EQ(c.rejected(), 7u);
  EXPECT_EQ(c.decoded, 1u);
  ASSERT_EQ(good.size(), 1u);
  EXPECT_EQ(good[0].kind, MessageKind::kStationState);
  EXPECT_EQ(std::get<lcmt::station_state_t>(good[0].message).station, "vezin");
  EXPECT_NE(subscriber.Report().find("rejected 7"), std::string::npos) << subscriber.Report();
}

TEST(DecoderTest, HugeCountsInACorruptMessageAreRejected) {
  // A pile profile claiming 32767 x 127 cells (the largest int16/int8 counts) in a
  // 100-byte message: decoding must fail on the missing data, not allocate without bound.
  plant::PileProfileEvent e;
  e.belt = "b";
  e.cell_length_m = 0.1;
  e.cells_kg = {{1.0}};
  std::vector<std::uint8_t> bytes = Encode(ToMessage(e, 40));
  // Layout after the fingerprint: utime, seq (16), belt (4 + 2), first_cell_m,
  // cell_length_m (16), model_cells, cells_merged, n_cells (3 x int16), n_classes (int8).
  const std::size_t n_cells_at = 8 + 16 + 6 + 16 + 4;
  bytes[n_cells_at] = 0x7f;
  bytes[n_cells_at + 1] = 0xff;
  bytes[n_cells_at + 2] = 0x7f;
  Decoder decoder;
  EXPECT_FALSE(decoder.Decode("SAMPLELINE_PILE_B", bytes, 0).has_value());
  EXPECT_EQ(decoder.counters().malformed, 1u);
}

TEST(DecoderTest, RandomBytesNeverCrashTheDecoder) {
  // Fuzz: random tails after each type's real fingerprint (so the field decoders run),
  // fixed seed so that a failure reproduces. Every message is accounted for.
  std::mt19937_64 rng(20261213);
  Decoder decoder;
  const std::vector<std::pair<std::string, std::int64_t>> channels = {
      {"SAMPLELINE_PRIMARY_CUT", lcmt::primary_cut_t::getHash()},
      {"SAMPLELINE_CYCLE", lcmt::cycle_summary_t::getHash()},
      {"SAMPLELINE_PILE_X", lcmt::pile_profile_t::getHash()},
      {"SAMPLELINE_ALARM", lcmt::alarm_t::getHash()},
      {"SAMPLELINE_STATUS", lcmt::twin_status_t::getHash()}};
  constexpr int kMessages = 5000;
  for (int i = 0; i < kMessages; ++i) {
    const auto& [channel, hash] = channels[static_cast<std::size_t>(i) % channels.size()];
    std::vector<std::uint8_t> bytes(8 + rng() % 300);
    for (int b = 0; b < 8; ++b) {
      bytes[static_cast<std::size_t>(b)] =
          static_cast<std::uint8_t>(static_cast<std::uint64_t>(hash) >> (56 - 8 * b));
    }
    for (std::size_t b = 8; b < bytes.size(); ++b) bytes[b] = static_cast<std::uint8_t>(rng());
    decoder.Decode(channel, bytes, 0);
  }
  const DecoderCounters& c = decoder.counters();
  EXPECT_EQ(c.received, static_cast<std::uint64_t>(kMessages));
  EXPECT_EQ(c.decoded + c.rejected(), c.received);
  EXPECT_EQ(c.wrong_fingerprint, 0u);  // every message had the right fingerprint
}

TEST(DecoderTest, SequenceGapsAreCounted) {
  Decoder decoder;
  for (std::int64_t seq : {0, 1, 2, 5, 6, 4, 7})
    decoder.Decode("SAMPLELINE_STATE_X", StateWithSeq(seq), 0);
  // 2 -> 5 skips 3 and 4 (2 missing); 6 -> 4 goes backwards once; 4 -> 7 skips 5, 6 again
  // (counted: the decoder only knows the last sequence number).
  EXPECT_EQ(decoder.counters().first_seq, 0);
  EXPECT_EQ(decoder.counters().seq_missing, 4u);
  EXPECT_EQ(decoder.counters().seq_backwards, 1u);
  EXPECT_EQ(decoder.counters().decoded, 7u);
}

TEST(DecoderTest, ExtremeSequenceNumbersDoNotOverflow) {
  // Found by the lcm_log_reader fuzz target: 2 then -(2^63 - 1) overflowed seq - last - 1.
  Decoder decoder;
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  for (std::int64_t seq : {std::int64_t{2}, -kMax, kMax, std::int64_t{0}}) {
    decoder.Decode("SAMPLELINE_STATE_X", StateWithSeq(seq), 0);
  }
  // -(2^63 - 1) is behind 2; then up to 2^63 - 1: 2^64 - 2 apart, a jump (over
  // SequenceTracker::kMaxGap), not 2^64 - 3 lost messages (issue 33); then back.
  EXPECT_EQ(decoder.counters().seq_backwards, 2u);
  EXPECT_EQ(decoder.counters().seq_jumps, 1u);
  EXPECT_EQ(decoder.counters().seq_missing, 0u);
}

TEST(DecoderTest, DistinctChannelsCountedAreCapped) {
  // issue #17 item 6: 200k made-up STATE_* channels grew the per-channel counters.
  Decoder decoder;
  const std::vector<std::uint8_t> bytes = Encode(ToMessage(plant::StationStateEvent{}));
  for (std::size_t i = 0; i < kMaxCountedChannels + 500; ++i) {
    decoder.Decode("SAMPLELINE_STATE_" + std::to_string(i), bytes, 0);
  }
  EXPECT_EQ(decoder.counters().per_channel.size(), kMaxCountedChannels);
  EXPECT_EQ(decoder.counters().uncounted_channel_messages, 500u);
  EXPECT_EQ(decoder.counters().decoded, kMaxCountedChannels + 500);
}

TEST(ChannelsTest, CatalogueAndPrefix) {
  const Channels channels("TWIN2.");
  EXPECT_EQ(channels.StationState("sample_belt-1"), "TWIN2.STATE_SAMPLE_BELT_1");
  EXPECT_EQ(channels.PileProfile("sample_belt_2"), "TWIN2.PILE_SAMPLE_BELT_2");
  EXPECT_EQ(channels.Classify("TWIN2.STATE_VEZIN"), MessageKind::kStationState);
  EXPECT_EQ(channels.Classify("TWIN2.STATUS"), MessageKind::kTwinStatus);
  EXPECT_EQ(channels.Classify("TWIN2.STATE_"), std::nullopt);  // no station name
  EXPECT_EQ(channels.Classify("SAMPLELINE_STATUS"), std::nullopt);
  // The '.' is escaped: "TWIN2X..." must not match another twin's channels.
  EXPECT_EQ(channels.AllChannelsRegex(), "TWIN2\\..*");
  EXPECT_THROW(Channels("A B"), std::invalid_argument);
  EXPECT_THROW(Channels("A*"), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::messaging
