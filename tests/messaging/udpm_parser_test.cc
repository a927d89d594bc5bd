// Our udpm receive protocol on hostile datagrams (issue #17 item 1), without sockets.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "messaging/udpm_receiver.h"

namespace sampleline::messaging {
namespace {

using Bytes = std::vector<std::uint8_t>;

void Put(Bytes* out, std::uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}
void Append(Bytes* out, const std::string& s) { out->insert(out->end(), s.begin(), s.end()); }

/// pack(">IIIIHH", 0x4C433033, seqno, msg_size, offset, fragment_no, fragments).
Bytes FragmentHeader(std::uint32_t seqno, std::uint32_t size, std::uint32_t offset,
                     std::uint16_t number, std::uint16_t count) {
  Bytes out;
  Put(&out, 0x4C433033, 4);
  Put(&out, seqno, 4);
  Put(&out, size, 4);
  Put(&out, offset, 4);
  Put(&out, number, 2);
  Put(&out, count, 2);
  return out;
}

Bytes Short(std::uint32_t seqno, const std::string& channel, const Bytes& payload) {
  Bytes out;
  Put(&out, 0x4C433032, 4);
  Put(&out, seqno, 4);
  Append(&out, channel);
  out.push_back(0);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

TEST(UdpmParserTest, Issue17Reproducer1WrappingFragmentOffsetIsDropped) {
  UdpmParser parser;
  Bytes first = FragmentHeader(7, 1000, 0, 0, 2);
  Append(&first, std::string("SAMPLELINE_CYCLE") + '\0' + std::string(100, 'A'));
  Bytes second = FragmentHeader(7, 1000, 0xFFFFFFF0, 1, 2);
  Append(&second, std::string(100, 'A'));
  EXPECT_FALSE(parser.Feed(first, 1, 0).has_value());
  // 0xFFFFFFF0 + 100 wraps to 84 in uint32 (liblcm's check passed); in 64 bits it is past
  // the 1000-byte message.
  EXPECT_FALSE(parser.Feed(second, 1, 0).has_value());
  EXPECT_EQ(parser.counters().bad_fragments, 1u);
  EXPECT_NE(parser.counters().last_problem.find("overruns"), std::string::npos);
}

TEST(UdpmParserTest, FragmentsReassembleInAnyOrderAfterTheFirst) {
  UdpmParser parser;
  Bytes payload(2500);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 7);
  Bytes f0 = FragmentHeader(3, 2500, 0, 0, 3);
  Append(&f0, std::string("CH") + '\0');
  f0.insert(f0.end(), payload.begin(), payload.begin() + 1000);
  Bytes f1 = FragmentHeader(3, 2500, 1000, 1, 3);
  f1.insert(f1.end(), payload.begin() + 1000, payload.begin() + 2000);
  Bytes f2 = FragmentHeader(3, 2500, 2000, 2, 3);
  f2.insert(f2.end(), payload.begin() + 2000, payload.end());
  EXPECT_FALSE(parser.Feed(f0, 9, 5).has_value());
  EXPECT_FALSE(parser.Feed(f2, 9, 6).has_value());
  EXPECT_FALSE(parser.Feed(f2, 9, 6).has_value());  // a duplicate counts once
  const auto m = parser.Feed(f1, 9, 7);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->channel, "CH");
  EXPECT_EQ(m->data, payload);
  EXPECT_EQ(m->recv_utime, 5);  // when its first fragment arrived
  EXPECT_EQ(parser.sets_in_progress(), 0u);
  EXPECT_EQ(parser.counters().dropped(), 0u);
}

TEST(UdpmParserTest, ShortMessagesAndBadDatagrams) {
  UdpmParser parser;
  const auto m = parser.Feed(Short(1, "SAMPLELINE_STATUS", {1, 2, 3}), 1, 0);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->channel, "SAMPLELINE_STATUS");
  EXPECT_EQ(m->data, Bytes({1, 2, 3}));
  EXPECT_FALSE(parser.Feed(Short(2, std::string(64, 'C'), {1}), 1, 0));  // channel > 63 bytes
  EXPECT_FALSE(parser.Feed(Short(3, "", {1}), 1, 0));                    // empty channel
  Bytes unterminated;
  Put(&unterminated, 0x4C433032, 4);
  Put(&unterminated, 4, 4);
  Append(&unterminated, "NO_NUL");
  EXPECT_FALSE(parser.Feed(unterminated, 1, 0));
  EXPECT_FALSE(parser.Feed(Bytes{1, 2, 3}, 1, 0));                          // too short
  EXPECT_FALSE(parser.Feed(Bytes{9, 9, 9, 9, 0, 0, 0, 0, 0}, 1, 0));        // unknown magic
  EXPECT_FALSE(parser.Feed(FragmentHeader(5, 10, 0, 1, 2), 1, 0));          // orphan fragment
  EXPECT_FALSE(parser.Feed(FragmentHeader(5, 10, 0, 2, 2), 1, 0));          // number >= count
  EXPECT_FALSE(parser.Feed(FragmentHeader(6, 100u << 20, 0, 0, 2), 1, 0));  // over the cap
  EXPECT_EQ(parser.counters().bad_datagrams, 5u);
  EXPECT_EQ(parser.counters().orphan_fragments, 1u);
  EXPECT_EQ(parser.counters().bad_fragments, 1u);
  EXPECT_EQ(parser.counters().oversize, 1u);
  EXPECT_EQ(parser.counters().messages, 1u);
}

TEST(UdpmParserTest, ConcurrentFragmentSetsAreCapped) {
  // 1000 senders each start a 1 MB message and never finish it: at most max_fragment_sets
  // buffers are held (8 x 1 MB), the oldest evicted.
  UdpmLimits limits;
  UdpmParser parser(limits);
  for (std::uint64_t sender = 0; sender < 1000; ++sender) {
    Bytes f0 = FragmentHeader(1, 1u << 20, 0, 0, 2);
    Append(&f0, std::string("X") + '\0' + "abc");
    parser.Feed(f0, sender, 0);
    EXPECT_LE(parser.sets_in_progress(), limits.max_fragment_sets);
  }
  EXPECT_EQ(parser.counters().evicted_sets, 1000u - limits.max_fragment_sets);
}

TEST(UdpmParserTest, RandomDatagramsNeverCrash) {
  UdpmParser parser;
  std::mt19937 rng(11);  // fixed seed
  for (int i = 0; i < 20000; ++i) {
    Bytes d(rng() % 80);
    for (auto& b : d) b = static_cast<std::uint8_t>(rng());
    if (d.size() >= 4 && rng() % 2 == 0) {  // half of them with a valid magic
      d[0] = 0x4C;
      d[1] = 0x43;
      d[2] = 0x30;
      d[3] = static_cast<std::uint8_t>(0x32 + rng() % 2);
    }
    parser.Feed(d, rng() % 4, 0);
    ASSERT_LE(parser.sets_in_progress(), UdpmLimits{}.max_fragment_sets);
  }
}

TEST(UdpmUrlTest, OptionsAndErrors) {
  const UdpmUrl url = ParseUdpmUrl("udpm://239.255.76.68:7700?ttl=1&recv_buf_size=4000000");
  EXPECT_EQ(url.group, "239.255.76.68");
  EXPECT_EQ(url.port, 7700);
  EXPECT_EQ(url.ttl, 1);
  EXPECT_EQ(url.recv_buf_size, 4000000);
  EXPECT_EQ(ParseUdpmUrl("udpm://").port, 7667);
  EXPECT_THROW(ParseUdpmUrl("udpm://10.0.0.1:7667"), std::invalid_argument);  // not multicast
  EXPECT_THROW(ParseUdpmUrl("udpm://239.255.76.67:99999"), std::invalid_argument);
  EXPECT_THROW(ParseUdpmUrl("udpm://239.255.76.67:7667?nosuch=1"), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::messaging
