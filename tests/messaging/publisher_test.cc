// BusPublisher: a scripted run's events become the expected messages, in event order, on
// the bus and in the log; twin status is periodic in simulated time, on lag and at the end.

#include "messaging/publisher.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "messaging/decoder.h"
#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"
#include "messaging/replay.h"
#include "tests/messaging/test_utilities/bus_helpers.h"
#include "tests/messaging/test_utilities/fake_run.h"
#include "tests/messaging/test_utilities/temp_path.h"

namespace sampleline::messaging {
namespace {

using kernel::SimTime;
using testing::Drain;

std::filesystem::path TempPath(const std::string& name) { return testing::TempLogPath(name); }

/// The channels the script implies, in order: a vezin pass is its cut, then its result.
std::vector<std::string> ExpectedChannels(const std::vector<testing::ScriptedStep>& steps) {
  std::vector<std::string> out;
  for (const auto& s : steps) {
    if (s.what == "VEZIN_CUT+INCREMENT") {
      out.push_back("SAMPLELINE_VEZIN_CUT");
      out.push_back("SAMPLELINE_INCREMENT");
    } else {
      out.push_back("SAMPLELINE_" + s.what);
    }
  }
  return out;
}

/// Plays the script as the Twin would: line events inside a handler, then the kernel's
/// OnEvent for that event, and OnRunEnd at the end.
void Play(const std::vector<testing::ScriptedStep>& steps, BusPublisher* publisher) {
  std::uint64_t n = 0;
  for (const auto& s : steps) {
    s.deliver(publisher);
    kernel::EventRecord record;
    record.time = s.time;
    record.sequence = n++;
    publisher->OnEvent(record);
  }
  kernel::RunStats stats;
  stats.events_dispatched = n;
  stats.end_time = steps.back().time;
  publisher->OnRunEnd(stats);
}

struct FakeClock {
  std::int64_t now_us = 1'800'000'000'000'000;  // some instant in 2027
  std::function<std::int64_t()> fn() {
    return [this] { return now_us; };
  }
};

TEST(PublisherTest, ScriptedRunGivesEveryMessageOnceInEventOrder) {
  const testing::FakeRunOptions options;
  const auto steps = testing::MakeFakeRun(options);
  const testing::FakeRunCounts expected = testing::ExpectedCounts(options);
  const auto log_path = TempPath("publisher_test_run");

  LcmBus bus("memq://");
  std::vector<DecodedMessage> received;
  Subscriber subscriber(&bus, kDefaultChannelPrefix,
                        [&](const DecodedMessage& m) { received.push_back(m); });
  FakeClock clock;
  {
    LogWriter log(log_path.string());
    BusPublisherOptions po;
    po.status_period_s = 0.0;  // status only at the end: the count is exact
    po.wall_clock_us = clock.fn();
    po.time_publishing = true;
    BusPublisher publisher(&bus, &log, po);
    Play(steps, &publisher);
    Drain(&bus);  // memq queues until handled

    const PublisherStats& stats = publisher.stats();
    // Every scripted message plus the one end-of-run status.
    EXPECT_EQ(stats.messages, static_cast<std::uint64_t>(expected.total() + 1));
    EXPECT_EQ(stats.bus_failures, 0u);
    EXPECT_GT(stats.publish_wall_s, 0.0);
  }

  // Counts per kind: FakeRunCounts says how many of each the script makes (2 cycles:
  // 2 cuts, 6 phases, 14 vezin cuts and 14 results, 2 summaries, 32 states, 2 piles,
  // 1 alarm = 73), plus 1 status.
  const DecoderCounters& c = subscriber.counters();
  EXPECT_EQ(c.rejected(), 0u);
  auto kind = [&](MessageKind k) {
    return static_cast<int>(c.per_kind[static_cast<std::size_t>(k)]);
  };
  EXPECT_EQ(expected.total(), 73);
  EXPECT_EQ(kind(MessageKind::kPrimaryCut), expected.primary_cuts);
  EXPECT_EQ(kind(MessageKind::kVezinPhase), expected.vezin_phases);
  EXPECT_EQ(kind(MessageKind::kVezinCut), expected.vezin_cuts);
  EXPECT_EQ(kind(MessageKind::kIncrementResult), expected.increments);
  EXPECT_EQ(kind(MessageKind::kCycleSummary), expected.cycle_summaries);
  EXPECT_EQ(kind(MessageKind::kStationState), expected.station_states);
  EXPECT_EQ(kind(MessageKind::kPileProfile), expected.pile_profiles);
  EXPECT_EQ(kind(MessageKind::kAlarm), expected.alarms);
  EXPECT_EQ(kind(MessageKind::kTwinStatus), 1);

  // Order: the script's order, seq 0, 1, 2, ... with no gap, simulated time never going back.
  std::vector<std::string> channels = ExpectedChannels(steps);
  channels.push_back("SAMPLELINE_STATUS");
  ASSERT_EQ(received.size(), channels.size());
  for (std::size_t i = 0; i < received.size(); ++i) {
    EXPECT_EQ(received[i].channel, channels[i]) << "message " << i;
    EXPECT_EQ(received[i].seq, static_cast<std::int64_t>(i));
    if (i > 0) {
      EXPECT_GE(received[i].utime, received[i - 1].utime) << "message " << i;
    }
  }
  EXPECT_EQ(c.seq_missing, 0u);
  EXPECT_EQ(c.seq_backwards, 0u);

  // The end status: every kernel event seen (one per scripted step) and the messages
  // before it.
  const auto& status = std::get<lcmt::twin_status_t>(received.back().message);
  EXPECT_EQ(status.state, lcmt::twin_status_t::STATE_ENDED);
  EXPECT_EQ(status.events_dispatched, static_cast<std::int64_t>(steps.size()));
  EXPECT_EQ(status.messages_published, expected.total());

  // The log holds the same messages, byte for byte, stamped with simulated time.
  const std::vector<LogRecord> records = ReadAllRecords(log_path.string());
  ASSERT_EQ(records.size(), received.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].channel, received[i].channel);
    EXPECT_EQ(records[i].timestamp_us, received[i].utime);
  }
  std::filesystem::remove(log_path);
}

TEST(PublisherTest, SameScriptGivesTheSameLogBitForBit) {
  // Determinism (docs/architecture.md): with the wall clock fixed, nothing else varies.
  std::vector<std::vector<LogRecord>> logs;
  for (int run = 0; run < 2; ++run) {
    const auto path = TempPath("publisher_test_det" + std::to_string(run));
    {
      LogWriter log(path.string());
      FakeClock clock;
      BusPublisherOptions po;
      po.wall_clock_us = clock.fn();
      BusPublisher publisher(nullptr, &log, po);  // log only
      Play(testing::MakeFakeRun({}), &publisher);
    }
    logs.push_back(ReadAllRecords(path.string()));
    std::filesystem::remove(path);
  }
  ASSERT_EQ(logs[0].size(), logs[1].size());
  for (std::size_t i = 0; i < logs[0].size(); ++i) {
    EXPECT_EQ(logs[0][i].channel, logs[1][i].channel);
    EXPECT_EQ(logs[0][i].data, logs[1][i].data);
  }
}

TEST(PublisherTest, StatusEverySimulatedPeriodWithRealTimeFactorAndLag) {
  LcmBus bus("memq://");
  std::vector<lcmt::twin_status_t> statuses;
  Subscriber subscriber(&bus, kDefaultChannelPrefix, [&](const DecodedMessage& m) {
    if (const auto* s = std::get_if<lcmt::twin_status_t>(&m.message)) statuses.push_back(*s);
  });
  FakeClock clock;
  const std::int64_t wall0 = clock.now_us;
  BusPublisherOptions po;
  po.status_period_s = 1.0;
  po.target_realtime_factor = 1.0;
  po.wall_clock_us = clock.fn();
  BusPublisher publisher(&bus, nullptr, po);
  // Events every 0.1 s from 0 to 10 s; the wall clock runs twice as long as simulated
  // time (a run at half real time).
  for (int i = 0; i <= 100; ++i) {
    kernel::EventRecord record;
    record.time = SimTime::FromMillis(std::int64_t{100} * i);
    clock.now_us = wall0 + 2 * record.time.micros();
    publisher.OnEvent(record);
  }
  Drain(&bus);
  // Started at the first event (0 s); a status at the first event at or after each whole
  // second: 1, 2, ..., 10 s.
  ASSERT_EQ(statuses.size(), 10u);
  for (std::size_t k = 0; k < statuses.size(); ++k) {
    const double t = static_cast<double>(k + 1);
    EXPECT_EQ(statuses[k].utime, static_cast<std::int64_t>(k + 1) * 1'000'000);
    EXPECT_DOUBLE_EQ(statuses[k].sim_elapsed_s, t);
    EXPECT_DOUBLE_EQ(statuses[k].wall_elapsed_s, 2.0 * t);
    EXPECT_DOUBLE_EQ(statuses[k].realtime_factor, 0.5);  // t / 2t
    // Target 1: simulated time should be at the wall's 2t, it is at t: t behind.
    EXPECT_DOUBLE_EQ(statuses[k].lag_s, t);
    EXPECT_EQ(statuses[k].state, lcmt::twin_status_t::STATE_RUNNING);
    EXPECT_EQ(statuses[k].events_dispatched, 10 * static_cast<std::int64_t>(k + 1) + 1);
  }
  EXPECT_DOUBLE_EQ(statuses.back().max_lag_s, 10.0);
}

TEST(PublisherTest, LagReportsAreRateLimited) {
  LcmBus bus("memq://");
  std::vector<lcmt::twin_status_t> statuses;
  Subscriber subscriber(&bus, kDefaultChannelPrefix, [&](const DecodedMessage& m) {
    if (const auto* s = std::get_if<lcmt::twin_status_t>(&m.message)) statuses.push_back(*s);
  });
  FakeClock clock;
  BusPublisherOptions po;
  po.status_period_s = 0.0;
  po.min_lag_status_interval_s = 0.1;
  po.wall_clock_us = clock.fn();
  BusPublisher publisher(&bus, nullptr, po);
  // Five reports within one wall instant: one status; 0.2 s later: a second.
  for (int i = 0; i < 5; ++i) publisher.OnLag(SimTime::FromMillis(i), 0.06 + 0.01 * i);
  clock.now_us += 200'000;
  publisher.OnLag(SimTime::FromMillis(10), 0.3);
  Drain(&bus);
  ASSERT_EQ(statuses.size(), 2u);
  EXPECT_EQ(statuses[0].state, lcmt::twin_status_t::STATE_LAGGING);
  EXPECT_DOUBLE_EQ(statuses[0].lag_s, 0.06);
  // The max includes the unpublished reports: 0.06 + 0.01 * 4 = 0.10 s, then 0.3 s.
  EXPECT_DOUBLE_EQ(statuses[1].lag_s, 0.3);
  EXPECT_DOUBLE_EQ(statuses[1].max_lag_s, 0.3);
  EXPECT_EQ(publisher.stats().messages, 2u);
}

TEST(PublisherTest, ChannelPrefixSeparatesTwoTwins) {
  LcmBus bus("memq://");
  Subscriber a(&bus, "TWIN_A_", nullptr);
  Subscriber b(&bus, "TWIN_B_", nullptr);
  BusPublisherOptions pa;
  pa.channel_prefix = "TWIN_A_";
  pa.status_period_s = 0.0;
  BusPublisher publisher_a(&bus, nullptr, pa);
  const auto steps = testing::MakeFakeRun({});
  for (const auto& s : steps) s.deliver(&publisher_a);
  Drain(&bus);
  // Every message of the fake run, each once, on A's prefix (status messages are off).
  const auto expected = testing::ExpectedCounts(testing::FakeRunOptions{}).total();
  EXPECT_EQ(a.counters().decoded, static_cast<decltype(a.counters().decoded)>(expected));
  EXPECT_EQ(b.counters().received, 0u);  // the other twin hears nothing
  BusPublisherOptions bad;
  bad.channel_prefix = "BAD PREFIX";
  EXPECT_THROW(BusPublisher(&bus, nullptr, bad), std::invalid_argument);
}

TEST(PublisherTest, ReadingTheLogBackGivesTheLineEventsAgain) {
  // The log -> event sequence reader behind `sampleline check-timing --log`: a recording
  // observer sees the scripted events again, with their times, in order.
  const auto path = TempPath("publisher_test_feed");
  const auto steps = testing::MakeFakeRun({});
  {
    LogWriter log(path.string());
    BusPublisher publisher(nullptr, &log);
    Play(steps, &publisher);
  }
  struct Recorder : plant::LineObserver {
    std::vector<std::string> seen;
    std::vector<plant::VezinIncrementEvent> increments;
    void OnPrimaryCut(const plant::PrimaryCutEvent& e) override {
      seen.push_back("PRIMARY_CUT@" + std::to_string(e.time.micros()));
    }
    void OnVezinStart(SimTime t, int) override {
      seen.push_back("VEZIN_PHASE@" + std::to_string(t.micros()));
    }
    void OnVezinStop(SimTime t, int) override {
      seen.push_back("VEZIN_PHASE@" + std::to_string(t.micros()));
    }
    void OnVezinPark(SimTime t, int, double) override {
      seen.push_back("VEZIN_PHASE@" + std::to_string(t.micros()));
    }
    void OnVezinIncrement(const plant::VezinIncrementEvent& e) override {
      seen.push_back("VEZIN_CUT+INCREMENT@" + std::to_string(e.time.micros()));
      increments.push_back(e);
    }
    void OnCycleSummary(const plant::CycleSummaryEvent& e) override {
      seen.push_back("CYCLE@" + std::to_string(e.time.micros()));
    }
    void OnStationState(const plant::StationStateEvent& e) override {
      seen.push_back("STATE_" + std::string(e.station == "vezin" ? "VEZIN" : "PRIMARY_CUTTER") +
                     "@" + std::to_string(e.time.micros()));
    }
    void OnPileProfile(const plant::PileProfileEvent& e) override {
      seen.push_back("PILE_SAMPLE_BELT_1@" + std::to_string(e.time.micros()));
    }
    void OnAlarm(const plant::AlarmEvent& e) override {
      seen.push_back("ALARM@" + std::to_string(e.time.micros()));
    }
  } recorder;
  const RecordedLog log = ReadRecordedLog(path.string());
  EXPECT_EQ(log.counters.rejected(), 0u);
  const FeedStats fed = FeedToObserver(log.messages, &recorder);
  ASSERT_EQ(recorder.seen.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(recorder.seen[i], steps[i].what + "@" + std::to_string(steps[i].time.micros()));
  }
  EXPECT_EQ(fed.vezin_increments, 14u);  // 2 cycles x 7
  EXPECT_EQ(fed.cuts_without_result, 0u);
  ASSERT_EQ(recorder.increments.size(), 14u);
  EXPECT_EQ(recorder.increments[13].index, 6);
  EXPECT_EQ(recorder.increments[13].sample_kg, testing::Split(0.05, 5));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sampleline::messaging
