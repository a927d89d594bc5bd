// Replaying a log: every event republished, on its channel, in order, at the asked pace.

#include "messaging/replay.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"
#include "messaging/publisher.h"
#include "tests/messaging/test_utilities/bus_helpers.h"
#include "tests/messaging/test_utilities/fake_run.h"
#include "tests/messaging/test_utilities/temp_path.h"

namespace sampleline::messaging {
namespace {

using kernel::SimTime;

std::filesystem::path TempPath(const std::string& name) { return testing::TempLogPath(name); }

TEST(ReplayTest, ReplayIntoASubscriberReproducesTheLog) {
  const auto path = TempPath("replay_test_log");
  {
    LogWriter log(path.string());
    BusPublisherOptions po;
    po.status_period_s = 0.0;
    BusPublisher publisher(nullptr, &log, po);
    for (const auto& s : testing::MakeFakeRun({})) s.deliver(&publisher);
  }
  const std::vector<LogRecord> records = ReadAllRecords(path.string());
  ASSERT_EQ(records.size(), 73u);  // ExpectedCounts(FakeRunOptions{}).total(), no status

  LcmBus bus("memq://");
  std::vector<DecodedMessage> got;
  Subscriber subscriber(&bus, kDefaultChannelPrefix,
                        [&](const DecodedMessage& m) { got.push_back(m); });
  // Speed <= 0: as fast as possible (the log spans 1236 simulated seconds).
  const ReplayStats stats = ReplayLog(path.string(), 0.0, &bus);
  testing::Drain(&bus);
  EXPECT_EQ(stats.messages, records.size());
  EXPECT_EQ(stats.bus_failures, 0u);
  // Last event: cycle 1 park + summary at 610 + 1.522 + 240 + 3 = 854.522 s; first: the
  // primary cutter state at 10 s.
  EXPECT_NEAR(stats.log_span_s, 844.522, 1e-9);
  ASSERT_EQ(got.size(), records.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].channel, records[i].channel);
    EXPECT_EQ(got[i].seq, static_cast<std::int64_t>(i));
  }
  std::filesystem::remove(path);
}

TEST(ReplayTest, SpeedScalesTheRecordedSpacing) {
  const auto path = TempPath("replay_test_speed");
  {
    LogWriter log(path.string());
    const std::vector<std::uint8_t> payload = {1};
    // Three events 0.1 s apart: 0.2 s of log.
    for (int i = 0; i < 3; ++i) log.Write("X", payload, 1'000'000 + 100'000 * i);
  }
  LcmBus bus("memq://");
  const ReplayStats at1 = ReplayLog(path.string(), 1.0, &bus);
  const ReplayStats at4 = ReplayLog(path.string(), 4.0, &bus);
  EXPECT_DOUBLE_EQ(at1.log_span_s, 0.2);
  // Sleep-until never wakes early: at least 0.2 s at speed 1 and 0.05 s at speed 4. The
  // upper bounds only catch a replay that ignores the speed (generous for a loaded CI).
  EXPECT_GE(at1.wall_s, 0.2);
  EXPECT_LT(at1.wall_s, 1.0);
  EXPECT_GE(at4.wall_s, 0.05);
  EXPECT_LT(at4.wall_s, 0.2);
  std::filesystem::remove(path);
}

TEST(ReplayTest, CutTimesOnlyFromPlantInstrumentation) {
  // Real instrumentation may publish cut messages without increment results: the reader
  // still delivers each vezin pass (with empty masses) for the timing check.
  const auto path = TempPath("replay_test_cuts_only");
  {
    LogWriter log(path.string());
    for (int i = 0; i < 3; ++i) {
      plant::VezinIncrementEvent e;
      e.cycle = 0;
      e.index = i;
      e.enter_s = 130.0 + 16.0 * i;
      e.leave_s = e.enter_s + 0.09;
      e.time = SimTime::FromSecondsRounded(e.leave_s);
      lcmt::vezin_cut_t m = ToVezinCutMessage(e);
      m.seq = i;
      log.Write("SAMPLELINE_VEZIN_CUT", Encode(m), m.utime);
    }
    log.Write("SOMEONE_ELSE", std::vector<std::uint8_t>{1, 2}, 0);  // not ours: skipped
  }
  const RecordedLog log = ReadRecordedLog(path.string());
  EXPECT_EQ(log.records, 4u);
  EXPECT_EQ(log.other_channels, 1u);
  struct Count : plant::LineObserver {
    std::vector<double> enter_s;
    void OnVezinIncrement(const plant::VezinIncrementEvent& e) override {
      enter_s.push_back(e.enter_s);
      EXPECT_TRUE(e.sample_kg.empty());
    }
  } count;
  const FeedStats fed = FeedToObserver(log.messages, &count);
  EXPECT_EQ(fed.cuts_without_result, 3u);
  EXPECT_EQ(count.enter_s, (std::vector<double>{130.0, 146.0, 162.0}));
  EXPECT_THROW(ReadRecordedLog("/nonexistent/x.lcm"), std::invalid_argument);
  std::filesystem::remove(path);
}

TEST(ReplayTest, CycleFieldsOutOfRangeAreRefusedWithALocation) {
  // issue #17 item 4: cycle 50 000 000 made TimelineRecorder::At allocate without bound.
  DecodedMessage m;
  m.channel = "SAMPLELINE_VEZIN_CUT";
  m.record = 16;
  m.offset = 4711;
  lcmt::vezin_cut_t cut{};
  cut.cycle = 50000000;
  m.message = cut;
  try {
    CheckCycleFields({m});
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "record 17 at byte 4711, channel SAMPLELINE_VEZIN_CUT: cycle 50000000 out of "
                 "range (a 0-based index, 0 to 99999)");
  }
  plant::TimelineRecorder recorder;
  EXPECT_THROW(FeedToObserver({m}, &recorder), std::invalid_argument);
  // The recorder bounds itself too, for any other caller.
  EXPECT_THROW(recorder.OnVezinStart(kernel::SimTime::FromSeconds(1), 50000000),
               std::invalid_argument);
  EXPECT_THROW(recorder.OnVezinStart(kernel::SimTime::FromSeconds(1), -1), std::invalid_argument);
  recorder.OnVezinStart(kernel::SimTime::FromSeconds(1), plant::TimelineRecorder::kMaxCycles - 1);
  EXPECT_EQ(recorder.timelines().size(), 1u);
}

}  // namespace
}  // namespace sampleline::messaging
