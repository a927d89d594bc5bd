// The walk before every generated decode (issue #17 item 3): lcm-gen 1.3.1's decoders
// overflow on a string length of INT32_MIN; no bad length may reach them.

#include "messaging/wire_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "messaging/codec.h"

namespace sampleline::messaging {
namespace {

using Bytes = std::vector<std::uint8_t>;

void PutInt32(Bytes* bytes, std::size_t at, std::uint32_t u) {
  for (std::size_t i = 0; i < 4; ++i)
    (*bytes)[at + i] = static_cast<std::uint8_t>(u >> (24 - 8 * i));
}

// Offsets below: 8 fingerprint bytes, int64 utime and seq (24 bytes), then the fields of
// the .lcm file in order.

TEST(WireCheckTest, Issue17Reproducer3StringLengthInt32MinIsRefused) {
  plant::AlarmEvent alarm;
  alarm.rule = "belt_stop";
  alarm.text = "belt 1 stopped";
  Bytes a = Encode(ToMessage(alarm));
  PutInt32(&a, 24, 0x80000000U);  // alarm_t.rule's length
  lcmt::alarm_t decoded;
  std::string problem;
  EXPECT_EQ(Decode(a, &decoded, &problem), DecodeError::kMalformed);
  EXPECT_NE(problem.find("alarm_t.rule"), std::string::npos) << problem;
  EXPECT_NE(problem.find("-2147483648"), std::string::npos) << problem;

  Bytes v = Encode(ToVezinPhaseMessage(kernel::SimTime::FromSeconds(2), 0, VezinPhase::kStart));
  PutInt32(&v, 24 + 4 + 1, 0x80000000U);  // after cycle (int32) and phase (int8)
  lcmt::vezin_phase_t phase;
  EXPECT_EQ(Decode(v, &phase, &problem), DecodeError::kMalformed);
  EXPECT_NE(problem.find("vezin_phase_t.phase_name"), std::string::npos) << problem;
  // Length 0 (no room for the NUL) makes `len - 1` wrap as well.
  PutInt32(&v, 24 + 4 + 1, 0);
  EXPECT_EQ(Decode(v, &phase), DecodeError::kMalformed);
}

TEST(WireCheckTest, NegativeAndOversizeCountsAreRefusedBeforeAnyResize) {
  plant::PrimaryCutEvent cut;
  cut.increment_kg = {1.0, 2.0};
  Bytes p = Encode(ToMessage(cut));
  // n_classes after cycle, direction, 6 doubles and 2 booleans: 24 + 4 + 1 + 48 + 2.
  const std::size_t n_classes_at = 24 + 4 + 1 + 48 + 2;
  ASSERT_EQ(p[n_classes_at], 2);
  p[n_classes_at] = 0x80;  // -128
  lcmt::primary_cut_t m;
  std::string problem;
  EXPECT_EQ(Decode(p, &m, &problem), DecodeError::kMalformed);
  EXPECT_NE(problem.find("negative"), std::string::npos) << problem;
  p[n_classes_at] = 100;  // 100 doubles promised, 2 there
  EXPECT_EQ(Decode(p, &m, &problem), DecodeError::kMalformed);
  EXPECT_NE(problem.find("increment_kg"), std::string::npos) << problem;
}

/// Every valid message is accepted with exactly its encoded size: the walk and the .lcm
/// files agree (a field added to one and not the other fails here).
template <class M>
void ExpectExactSize(const M& message) {
  const Bytes bytes = Encode(message);
  const WireCheck check = CheckWire<M>(bytes);
  EXPECT_TRUE(check.ok) << M::getTypeName() << ": " << check.problem;
  EXPECT_EQ(check.bytes, bytes.size()) << M::getTypeName();
}

TEST(WireCheckTest, EveryTypeIsWalkedToItsExactEncodedSize) {
  plant::PrimaryCutEvent cut;
  cut.increment_kg = {1.0, 2.0, 3.0};
  ExpectExactSize(ToMessage(cut));
  plant::VezinIncrementEvent inc;
  inc.fed_kg = inc.sample_kg = inc.reject_kg = inc.extraction_pct = {1.0, 2.0};
  ExpectExactSize(ToVezinCutMessage(inc));
  ExpectExactSize(ToIncrementMessage(inc));
  ExpectExactSize(ToVezinPhaseMessage(kernel::SimTime::FromSeconds(1), 2, VezinPhase::kPark, 1.0));
  plant::CycleSummaryEvent summary;
  summary.lot_kg = summary.sample_kg = summary.reject_kg = summary.lost_kg = {1.0};
  summary.extraction_pct = {50.0};
  plant::CheckResult check;
  check.rule = "r";
  check.text = "t";
  check.figures = {{"a", 1.0}, {"b", 2.0}};
  summary.checks = {check, check};
  ExpectExactSize(ToMessage(summary));
  plant::StationStateEvent state;
  state.station = "vezin";
  ExpectExactSize(ToMessage(state));
  plant::PileProfileEvent pile;
  pile.belt = "sample_belt_1";
  pile.cell_length_m = 0.1;
  pile.cells_kg = {{1.0, 2.0}, {3.0, 4.0}, {5.0, 6.0}};
  ExpectExactSize(ToMessage(pile, 40));
  plant::AlarmEvent alarm;
  alarm.figures = {{"x", 3.0}};
  ExpectExactSize(ToMessage(alarm));
  lcmt::twin_status_t status{};
  status.state_name = "ended";
  ExpectExactSize(status);
}

TEST(WireCheckTest, RandomByteFlipsNeverReachTheDecoderWithABadLength) {
  // Whatever the walk accepts, the generated decoder decodes to the same size; whatever it
  // refuses is never decoded. 20 000 mutations of a cycle summary (strings, nested arrays).
  plant::CycleSummaryEvent summary;
  summary.lot_kg = summary.sample_kg = summary.reject_kg = summary.lost_kg = {1.0, 2.0};
  summary.extraction_pct = {1.0, 2.0};
  plant::CheckResult check;
  check.rule = "rule";
  check.text = "text";
  check.figures = {{"f", 1.0}};
  summary.checks = {check};
  const Bytes clean = Encode(ToMessage(summary));
  std::mt19937 rng(17);  // fixed seed: the same mutations every run
  for (int i = 0; i < 20000; ++i) {
    Bytes b = clean;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      b[8 + rng() % (b.size() - 8)] = static_cast<std::uint8_t>(rng());  // keep the fingerprint
    }
    lcmt::cycle_summary_t m;
    const DecodeError e = Decode(b, &m);
    if (e == DecodeError::kNone) {
      EXPECT_EQ(m.getEncodedSize(), static_cast<int>(b.size()));
    }
  }
}

}  // namespace
}  // namespace sampleline::messaging
