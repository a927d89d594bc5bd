// Round trips of every message type: line event -> LCM message -> bytes -> message ->
// event. LCM encodes integers and IEEE doubles bit for bit (big-endian), so every field
// must come back exactly equal; a mismatch is a mapping bug (a field dropped or swapped).

#include "messaging/codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "tests/messaging/test_utilities/fake_run.h"

namespace sampleline::messaging {
namespace {

using kernel::SimTime;
using testing::Split;

template <class Message>
Message RoundTrip(const Message& in) {
  const std::vector<std::uint8_t> bytes = Encode(in);
  // The generated size is what is on the wire (a fingerprint plus the fields).
  EXPECT_EQ(bytes.size(), static_cast<std::size_t>(in.getEncodedSize()));
  Message out{};
  EXPECT_EQ(Decode(bytes, &out), DecodeError::kNone);
  return out;
}

TEST(CodecTest, PrimaryCutRoundTrip) {
  plant::PrimaryCutEvent e;
  e.time = SimTime::FromMicros(12'500'001);
  e.cycle = 3;
  e.direction = -1;
  e.start_s = 10.0;
  e.enter_s = 10.744123456789;
  e.leave_s = 11.5221;
  e.end_s = 12.500001;
  e.speed_enter_m_per_s = 0.449;
  e.speed_leave_m_per_s = 0.451;
  e.constant_speed = false;
  e.stalled = true;
  e.increment_kg = {1.0, 2.0, 3.0, 4.0, 5.5};
  lcmt::primary_cut_t m = ToMessage(e);
  m.seq = 42;
  const lcmt::primary_cut_t back = RoundTrip(m);
  EXPECT_EQ(back.seq, 42);
  EXPECT_EQ(back.utime, 12'500'001);
  // 1 + 2 + 3 + 4 + 5.5: the total the message carries for lcm-spy readers.
  EXPECT_DOUBLE_EQ(back.increment_total_kg, 15.5);
  const plant::PrimaryCutEvent r = ToEvent(back);
  EXPECT_EQ(r.time, e.time);
  EXPECT_EQ(r.cycle, 3);
  EXPECT_EQ(r.direction, -1);
  EXPECT_EQ(r.start_s, e.start_s);
  EXPECT_EQ(r.enter_s, e.enter_s);
  EXPECT_EQ(r.leave_s, e.leave_s);
  EXPECT_EQ(r.end_s, e.end_s);
  EXPECT_EQ(r.speed_enter_m_per_s, e.speed_enter_m_per_s);
  EXPECT_EQ(r.speed_leave_m_per_s, e.speed_leave_m_per_s);
  EXPECT_FALSE(r.constant_speed);
  EXPECT_TRUE(r.stalled);
  EXPECT_EQ(r.increment_kg, e.increment_kg);
}

TEST(CodecTest, VezinIncrementRoundTripsThroughTwoMessages) {
  plant::VezinIncrementEvent e;
  e.time = SimTime::FromMicros(250'000'000);
  e.cycle = 1;
  e.index = 6;
  e.enter_s = 249.911;
  e.leave_s = 250.0;
  e.speed_m_per_s = 0.45;
  e.fed_kg = Split(0.5, 5);
  e.sample_kg = Split(0.05, 5);
  e.reject_kg = Split(0.45, 5);
  e.extraction_pct = {100.0, 99.0, std::numeric_limits<double>::quiet_NaN(), 101.0, 98.0};
  e.has_extraction = true;
  const lcmt::vezin_cut_t cut = RoundTrip(ToVezinCutMessage(e));
  const lcmt::increment_result_t result = RoundTrip(ToIncrementMessage(e));
  EXPECT_EQ(cut.cycle, 1);
  EXPECT_EQ(result.index, 6);
  EXPECT_EQ(result.n_classes, 5);
  const plant::VezinIncrementEvent r = ToEvent(cut, &result);
  EXPECT_EQ(r.time, e.time);
  EXPECT_EQ(r.cycle, e.cycle);
  EXPECT_EQ(r.index, e.index);
  EXPECT_EQ(r.enter_s, e.enter_s);
  EXPECT_EQ(r.leave_s, e.leave_s);
  EXPECT_EQ(r.speed_m_per_s, e.speed_m_per_s);
  EXPECT_EQ(r.fed_kg, e.fed_kg);
  EXPECT_EQ(r.sample_kg, e.sample_kg);
  EXPECT_EQ(r.reject_kg, e.reject_kg);
  ASSERT_EQ(r.extraction_pct.size(), 5u);
  EXPECT_TRUE(std::isnan(r.extraction_pct[2]));  // an absent class stays "no extraction"
  EXPECT_EQ(r.extraction_pct[3], 101.0);
  EXPECT_TRUE(r.has_extraction);
}

TEST(CodecTest, EmptyIncrementHasNoExtraction) {
  plant::VezinIncrementEvent e;
  e.fed_kg = {0.0, 0.0};
  e.has_extraction = false;  // extraction_pct left empty by the model
  const lcmt::increment_result_t m = RoundTrip(ToIncrementMessage(e));
  ASSERT_EQ(m.n_classes, 2);
  // Masses not given are zero mass; an extraction not given is undefined (NaN).
  EXPECT_EQ(m.sample_kg, (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(std::isnan(m.extraction_pct[0]) && std::isnan(m.extraction_pct[1]));
  EXPECT_EQ(m.has_extraction, 0);
}

TEST(CodecTest, MismatchedPerClassArraysFailLoudly) {
  plant::VezinIncrementEvent e;
  e.fed_kg = {1.0, 2.0, 3.0};
  e.sample_kg = {1.0, 2.0};
  EXPECT_THROW(ToIncrementMessage(e), std::logic_error);
  lcmt::primary_cut_t m = ToMessage(plant::PrimaryCutEvent{});
  m.n_classes = 3;  // claims 3 classes, carries 0: the encoder would read out of bounds
  EXPECT_THROW(Encode(m), std::logic_error);
}

TEST(CodecTest, VezinPhasesRoundTrip) {
  for (VezinPhase phase : {VezinPhase::kStart, VezinPhase::kStop, VezinPhase::kPark}) {
    const lcmt::vezin_phase_t m =
        RoundTrip(ToVezinPhaseMessage(SimTime::FromSeconds(131), 2, phase, std::numbers::pi));
    EXPECT_EQ(m.utime, 131'000'000);
    EXPECT_EQ(m.cycle, 2);
    EXPECT_EQ(m.phase, static_cast<std::int8_t>(phase));
    EXPECT_EQ(m.phase_name, ToString(phase));
    // Only a park has an angle; the others carry 0 rather than a meaningless value.
    EXPECT_EQ(m.park_angle_rad, phase == VezinPhase::kPark ? std::numbers::pi : 0.0);
  }
}

TEST(CodecTest, CycleSummaryRoundTripWithVerdicts) {
  const auto steps = testing::MakeFakeRun({});
  // Take the scripted summary of cycle 0 through a recording observer.
  struct Grab : plant::LineObserver {
    std::vector<plant::CycleSummaryEvent> cycles;
    void OnCycleSummary(const plant::CycleSummaryEvent& e) override { cycles.push_back(e); }
  } grab;
  for (const auto& s : steps) s.deliver(&grab);
  ASSERT_EQ(grab.cycles.size(), 2u);  // FakeRunOptions::cycles
  const plant::CycleSummaryEvent& e = grab.cycles[0];
  const lcmt::cycle_summary_t m = RoundTrip(ToMessage(e));
  EXPECT_EQ(m.n_checks, 2);
  EXPECT_EQ(m.checks[1].verdict, lcmt::check_result_t::VERDICT_WARN);
  EXPECT_EQ(m.checks[1].verdict_name, "warn");
  EXPECT_EQ(m.checks[1].n_figures, 2);
  const plant::CycleSummaryEvent r = ToEvent(m);
  EXPECT_EQ(r.time, e.time);
  EXPECT_EQ(r.cycle, e.cycle);
  EXPECT_EQ(r.primary_cut_s, e.primary_cut_s);
  EXPECT_EQ(r.vezin_start_s, e.vezin_start_s);
  EXPECT_EQ(r.vezin_stop_s, e.vezin_stop_s);
  EXPECT_EQ(r.vezin_park_s, e.vezin_park_s);
  EXPECT_EQ(r.park_angle_rad, e.park_angle_rad);
  EXPECT_EQ(r.pile_head_s, e.pile_head_s);
  EXPECT_EQ(r.pile_tail_s, e.pile_tail_s);
  EXPECT_EQ(r.increments, e.increments);
  EXPECT_EQ(r.lot_kg, e.lot_kg);
  EXPECT_EQ(r.sample_kg, e.sample_kg);
  EXPECT_EQ(r.reject_kg, e.reject_kg);
  EXPECT_EQ(r.lost_kg, e.lost_kg);
  EXPECT_EQ(r.extraction_pct, e.extraction_pct);
  ASSERT_EQ(r.checks.size(), e.checks.size());
  for (std::size_t i = 0; i < r.checks.size(); ++i) {
    EXPECT_EQ(r.checks[i].rule, e.checks[i].rule);
    EXPECT_EQ(r.checks[i].verdict, e.checks[i].verdict);
    EXPECT_EQ(r.checks[i].text, e.checks[i].text);
    EXPECT_EQ(r.checks[i].figures, e.checks[i].figures);
    EXPECT_EQ(r.checks[i].cycle, e.checks[i].cycle);
  }
}

TEST(CodecTest, StationStateRoundTripAllModes) {
  for (int mode = 0; mode <= 5; ++mode) {
    plant::StationStateEvent e;
    e.time = SimTime::FromMicros(1000 * mode + 7);
    e.station = "vezin";
    e.position = 1.25 * mode;
    e.speed = -0.5 * mode;
    e.mode = static_cast<plant::StationMode>(mode);
    const lcmt::station_state_t m = RoundTrip(ToMessage(e));
    EXPECT_EQ(m.mode_name, plant::ToString(e.mode));
    const plant::StationStateEvent r = ToEvent(m);
    EXPECT_EQ(r.time, e.time);
    EXPECT_EQ(r.station, e.station);
    EXPECT_EQ(r.position, e.position);
    EXPECT_EQ(r.speed, e.speed);
    EXPECT_EQ(r.mode, e.mode);
  }
}

TEST(CodecTest, PileProfileIsMergedWithoutLosingMass) {
  plant::PileProfileEvent e;
  e.time = SimTime::FromSeconds(13);
  e.belt = "sample_belt_2";
  e.first_cell_m = 0.25;
  e.cell_length_m = 0.1;
  for (int i = 0; i < 101; ++i) e.cells_kg.push_back({0.001 * i, 0.002, 0.0});
  const lcmt::pile_profile_t m = RoundTrip(ToMessage(e, 40));
  // 101 cells into at most 40: ceil(101 / 40) = 3 per published cell, ceil(101 / 3) = 34
  // cells, the last holding 101 - 33 * 3 = 2 model cells.
  EXPECT_EQ(m.model_cells, 101);
  EXPECT_EQ(m.cells_merged, 3);
  EXPECT_EQ(m.n_cells, 34);
  EXPECT_EQ(m.n_classes, 3);
  EXPECT_DOUBLE_EQ(m.cell_length_m, 0.3);
  // Class 0: 0.001 * (0 + 1 + ... + 100) = 5.05 kg; class 1: 101 * 0.002 = 0.202 kg.
  double class0 = 0.0, class1 = 0.0;
  for (const auto& cell : m.cells_kg) {
    class0 += cell[0];
    class1 += cell[1];
  }
  EXPECT_NEAR(class0, 5.05, 1e-12);
  EXPECT_NEAR(class1, 0.202, 1e-12);
  EXPECT_NEAR(m.total_kg, 5.05 + 0.202, 1e-12);
  // First published cell = model cells 0, 1, 2: 0.001 * 3 kg of class 0.
  EXPECT_NEAR(m.cells_kg[0][0], 0.003, 1e-15);
  // Last = model cells 99 and 100: 0.001 * 199 kg.
  EXPECT_NEAR(m.cells_kg[33][0], 0.199, 1e-15);

  const plant::PileProfileEvent r = ToEvent(m);
  EXPECT_EQ(r.belt, e.belt);
  EXPECT_EQ(r.first_cell_m, e.first_cell_m);
  EXPECT_EQ(r.cells_kg.size(), 34u);
}

TEST(CodecTest, SmallPileProfileIsSentAsIs) {
  plant::PileProfileEvent e;
  e.belt = "sample_belt_1";
  e.cell_length_m = 0.015;
  e.cells_kg = {{1.0, 2.0}, {3.0, 4.0}};
  const lcmt::pile_profile_t m = RoundTrip(ToMessage(e, 40));
  EXPECT_EQ(m.cells_merged, 1);
  EXPECT_EQ(m.cell_length_m, 0.015);
  EXPECT_EQ(ToEvent(m).cells_kg, e.cells_kg);
  const lcmt::pile_profile_t empty = RoundTrip(ToMessage(plant::PileProfileEvent{}, 40));
  EXPECT_EQ(empty.n_cells, 0);
  EXPECT_THROW(ToMessage(e, 0), std::invalid_argument);
}

TEST(CodecTest, AlarmRoundTrip) {
  plant::AlarmEvent e;
  e.time = SimTime::FromMicros(987'654'321);
  e.rule = "collector_overflow";
  e.severity = plant::Severity::kCritical;
  e.text = "collector above capacity";
  e.figures = {{"mass_kg", 51.2}, {"capacity_kg", 50.0}};
  const lcmt::alarm_t m = RoundTrip(ToMessage(e));
  EXPECT_EQ(m.severity_name, "critical");
  const plant::AlarmEvent r = ToEvent(m);
  EXPECT_EQ(r.time, e.time);
  EXPECT_EQ(r.rule, e.rule);
  EXPECT_EQ(r.severity, e.severity);
  EXPECT_EQ(r.text, e.text);
  EXPECT_EQ(r.figures, e.figures);
}

TEST(CodecTest, TwinStatusRoundTrip) {
  lcmt::twin_status_t m{};
  m.utime = 5'000'000;
  m.seq = 7;
  m.wall_utime = 1'800'000'000'000'000;
  m.sim_elapsed_s = 5.0;
  m.wall_elapsed_s = 2.5;
  m.realtime_factor = 2.0;
  m.target_realtime_factor = 1.0;
  m.lag_s = 0.125;
  m.max_lag_s = 0.25;
  m.events_dispatched = 1234;
  m.messages_published = 7;
  m.state = lcmt::twin_status_t::STATE_LAGGING;
  m.state_name = "lagging";
  const lcmt::twin_status_t r = RoundTrip(m);
  EXPECT_EQ(r.utime, m.utime);
  EXPECT_EQ(r.seq, m.seq);
  EXPECT_EQ(r.wall_utime, m.wall_utime);
  EXPECT_EQ(r.sim_elapsed_s, m.sim_elapsed_s);
  EXPECT_EQ(r.wall_elapsed_s, m.wall_elapsed_s);
  EXPECT_EQ(r.realtime_factor, m.realtime_factor);
  EXPECT_EQ(r.target_realtime_factor, m.target_realtime_factor);
  EXPECT_EQ(r.lag_s, m.lag_s);
  EXPECT_EQ(r.max_lag_s, m.max_lag_s);
  EXPECT_EQ(r.events_dispatched, m.events_dispatched);
  EXPECT_EQ(r.messages_published, m.messages_published);
  EXPECT_EQ(r.state, m.state);
  EXPECT_EQ(r.state_name, m.state_name);
}

TEST(CodecTest, TypesHaveDistinctFingerprints) {
  // One type per channel only helps if a subscriber can tell the types apart.
  const std::vector<std::int64_t> hashes = {
      lcmt::primary_cut_t::getHash(),   lcmt::vezin_phase_t::getHash(),
      lcmt::vezin_cut_t::getHash(),     lcmt::increment_result_t::getHash(),
      lcmt::cycle_summary_t::getHash(), lcmt::station_state_t::getHash(),
      lcmt::pile_profile_t::getHash(),  lcmt::alarm_t::getHash(),
      lcmt::twin_status_t::getHash()};
  for (std::size_t i = 0; i < hashes.size(); ++i) {
    for (std::size_t j = i + 1; j < hashes.size(); ++j) EXPECT_NE(hashes[i], hashes[j]);
  }
  const auto bytes = Encode(ToMessage(plant::AlarmEvent{}));
  EXPECT_EQ(Fingerprint(bytes), lcmt::alarm_t::getHash());
}

}  // namespace
}  // namespace sampleline::messaging
