// The real sampling line (fast mode, geometric pass model) publishing through BusPublisher:
// the log holds every event the run's results report, in order, and the timing checks
// computed from the log alone agree with the run's own.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"
#include "messaging/publisher.h"
#include "messaging/replay.h"
#include "messaging/timeline.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "tests/messaging/test_utilities/temp_path.h"

namespace sampleline::messaging {
namespace {

TEST(LineBusTest, LogHoldsTheRunAndGivesTheSameTimingVerdicts) {
  const auto path = testing::TempLogPath("line_bus_test");
  plant::LineConfig config;  // cds_original (the study)
  config.cycles = 2;         // two cycles: the overlap check needs the next cut
  plant::GeometricPassModel model;
  plant::LineResults results;
  PublisherStats stats;
  {
    LogWriter log(path.string());
    BusPublisher publisher(nullptr, &log);
    results = plant::RunLine(config, model, {&publisher});
    stats = publisher.stats();
  }
  const RecordedLog recorded = ReadRecordedLog(path.string());
  const DecoderCounters& c = recorded.counters;
  ASSERT_EQ(c.rejected(), 0u);
  EXPECT_EQ(c.seq_missing, 0u);
  EXPECT_EQ(c.seq_backwards, 0u);
  EXPECT_EQ(recorded.messages.size(), stats.messages);

  // Counts against the results: one summary per cycle, a cut per cycle that was cut, one
  // VEZIN_CUT and one INCREMENT per recorded increment, one ALARM per alarm.
  auto kind = [&](MessageKind k) { return c.per_kind[static_cast<std::size_t>(k)]; };
  std::uint64_t cuts = 0, increments = 0;
  for (const plant::CycleRecord& cycle : results.cycles) {
    cuts += cycle.cut ? 1 : 0;
    increments += cycle.increments.size();
  }
  ASSERT_EQ(results.cycles.size(), 2u);
  EXPECT_EQ(kind(MessageKind::kCycleSummary), results.cycles.size());
  EXPECT_EQ(kind(MessageKind::kPrimaryCut), cuts);
  EXPECT_EQ(kind(MessageKind::kVezinCut), increments);
  EXPECT_EQ(kind(MessageKind::kIncrementResult), increments);
  EXPECT_EQ(kind(MessageKind::kAlarm), results.alarms.size());
  EXPECT_GE(increments, 2u * 7u);  // the original plant takes >= 7 per cycle (the study)

  // The line publishes its samples on the channels a receiver reserves for it (issue 33:
  // the dashboard keeps them whatever channels are invented), and on no other.
  const std::vector<std::string> reserved = Channels().PlantSampleChannels();
  std::set<std::string> sample_channels;
  for (const DecodedMessage& m : recorded.messages) {
    if (m.kind == MessageKind::kStationState || m.kind == MessageKind::kPileProfile) {
      sample_channels.insert(m.channel);
    }
  }
  EXPECT_EQ(sample_channels, std::set<std::string>(reserved.begin(), reserved.end()));

  // In simulated-time order.
  for (std::size_t i = 1; i < recorded.messages.size(); ++i) {
    ASSERT_GE(recorded.messages[i].utime, recorded.messages[i - 1].utime) << "message " << i;
  }

  // Per-cycle figures the log carries equal the run's (bit for bit: LCM keeps doubles).
  const auto timelines = TimelinesFromMessages(recorded.messages);
  ASSERT_EQ(timelines.size(), results.cycles.size());
  for (std::size_t k = 0; k < timelines.size(); ++k) {
    const plant::CycleTimeline expected = results.cycles[k].Timeline();
    const plant::CycleTimeline& got = timelines[k];
    EXPECT_EQ(got.cycle, expected.cycle);
    ASSERT_EQ(got.primary.has_value(), expected.primary.has_value());
    if (got.primary) {
      EXPECT_EQ(got.primary->command_s, expected.primary->command_s);
      EXPECT_EQ(got.primary->enter_s, expected.primary->enter_s);
      EXPECT_EQ(got.primary->leave_s, expected.primary->leave_s);
      EXPECT_EQ(got.primary->park_s, expected.primary->park_s);
    }
    EXPECT_EQ(got.vezin_start_s, expected.vezin_start_s);
    EXPECT_EQ(got.vezin_stop_s, expected.vezin_stop_s);
    EXPECT_EQ(got.vezin_park_s, expected.vezin_park_s);
    EXPECT_EQ(got.park_angle_rad, expected.park_angle_rad);
    EXPECT_EQ(got.pile_head_s, expected.pile_head_s);
    EXPECT_EQ(got.pile_tail_s, expected.pile_tail_s);
    ASSERT_EQ(got.increments.size(), expected.increments.size());
    for (std::size_t i = 0; i < got.increments.size(); ++i) {
      EXPECT_EQ(got.increments[i].enter_s, expected.increments[i].enter_s);
      EXPECT_EQ(got.increments[i].speed_m_per_s, expected.increments[i].speed_m_per_s);
    }
  }

  // check-timing on the log = the run's timing verdicts.
  const auto verdicts = plant::CheckTiming(timelines, plant::TimingGeometry::FromConfig(config));
  ASSERT_EQ(verdicts.size(), results.timing_checks.size());
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    EXPECT_EQ(verdicts[i].rule, results.timing_checks[i].rule);
    EXPECT_EQ(verdicts[i].verdict, results.timing_checks[i].verdict) << verdicts[i].rule;
    EXPECT_EQ(verdicts[i].cycle, results.timing_checks[i].cycle);
    EXPECT_EQ(verdicts[i].figures, results.timing_checks[i].figures) << verdicts[i].rule;
  }

  // The cost of publishing (issue #6: <= 5 % of a fast run) is measured by
  // messaging_bench (BM_FastRun_*): timing assertions do not belong in a unit test on a
  // shared machine.
  std::cout << "[ figures  ] fast run (2 cycles): " << stats.messages << " messages, "
            << stats.bytes << " bytes in the log\n";
  if (std::getenv("SAMPLELINE_KEEP_LOG") == nullptr) std::filesystem::remove(path);
}

}  // namespace
}  // namespace sampleline::messaging
