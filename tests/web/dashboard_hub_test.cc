// The dashboard hub: snapshots for late joiners, fan-out, bounded per-browser queues,
// coalescing, new-run detection, heartbeats; and the JSON the page receives.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "messaging/dashboard/event_json.h"
#include "messaging/dashboard/hub.h"

namespace sampleline::messaging::dashboard {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

// The hub's clock, moved by hand.
struct FakeClock {
  Hub::Clock::time_point now{};
  std::function<Hub::Clock::time_point()> Fn() {
    return [this] { return now; };
  }
};

DecodedMessage Increment(std::int64_t seq, int cycle, int index, double sample_kg) {
  lcmt::increment_result_t m{};
  m.utime = 1'000'000 * (seq + 1);
  m.seq = seq;
  m.cycle = cycle;
  m.index = index;
  m.n_classes = 2;
  m.fed_kg = {1.0, 2.0};
  m.sample_kg = {sample_kg, 0.0};
  m.reject_kg = {1.0 - sample_kg, 2.0};
  m.extraction_pct = {100.0 * sample_kg, std::numeric_limits<double>::quiet_NaN()};
  m.has_extraction = 1;
  m.sample_total_kg = sample_kg;
  return {"SAMPLELINE_INCREMENT", MessageKind::kIncrementResult, m, m.utime, m.seq, 0};
}

DecodedMessage State(std::int64_t seq, const std::string& station, double t_s, double speed) {
  lcmt::station_state_t m{};
  m.utime = static_cast<std::int64_t>(std::llround(t_s * 1e6));
  m.seq = seq;
  m.station = station;
  m.speed = speed;
  m.mode_name = "running";
  std::string channel = "SAMPLELINE_STATE_" + station;
  for (char& c : channel) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return {channel, MessageKind::kStationState, m, m.utime, m.seq, 0};
}

// The JSON objects of a chunk of server-sent events ("data: {...}\n\n" each).
std::vector<json> Events(const std::string& chunk) {
  std::vector<json> out;
  std::size_t pos = 0;
  while ((pos = chunk.find("data: ", pos)) != std::string::npos) {
    const std::size_t end = chunk.find("\n\n", pos);
    out.push_back(json::parse(chunk.substr(pos + 6, end - pos - 6)));
    pos = end;
  }
  return out;
}

// Run 1 begins with its first message (seq 0), which sends every browser a snapshot:
// tests of live delivery start after it and number their messages from 1.
void StartRun(Hub& hub) { hub.Publish(Increment(0, 0, 0, 0.0)); }

std::vector<json> Next(Hub& hub, Hub::Client& client) {
  std::optional<std::string> chunk = hub.NextChunk(client, milliseconds(0));
  EXPECT_TRUE(chunk.has_value());
  return chunk ? Events(*chunk) : std::vector<json>{};
}

TEST(DashboardJson, KeepsFullPrecisionAndMapsNanToNull) {
  // 0.1 + 0.2 is not 0.3 in binary: only a 17-digit dump gives the same double back.
  const double value = 0.1 + 0.2;
  const json j = ToJson(Increment(0, 3, 1, value));
  const json parsed = json::parse(j.dump());
  EXPECT_EQ(parsed["type"], "increment");
  EXPECT_EQ(parsed["cycle"], 3);
  EXPECT_EQ(parsed["index"], 1);
  EXPECT_EQ(parsed["sample_total_kg"].get<double>(), value);
  EXPECT_EQ(parsed["extraction_pct"][0].get<double>(), 100.0 * value);
  // A class without extraction is NaN on the bus; JSON has no NaN, the page shows "—".
  EXPECT_TRUE(parsed["extraction_pct"][1].is_null());
  // utime 2 s (seq 1 -> 2'000'000 us) as seconds.
  EXPECT_EQ(ToJson(Increment(1, 0, 0, 0.5))["t_s"].get<double>(), 2.0);
}

TEST(DashboardHub, LateJoinerGetsSnapshotOfTheRunInSequenceOrder) {
  Hub hub;
  for (int i = 0; i < 5; ++i) hub.Publish(Increment(i, 0, i, 0.01 * (i + 1)));
  hub.Publish(State(5, "vezin", 6.0, 3.0));
  hub.Publish(State(6, "vezin", 6.1, 4.0));  // 0.1 s later: latest state, not history
  auto client = hub.Connect();
  ASSERT_TRUE(client);
  const std::vector<json> events = Next(hub, *client);
  ASSERT_EQ(events.size(), 1u);
  const json& snap = events[0];
  EXPECT_EQ(snap["type"], "snapshot");
  EXPECT_EQ(snap["run"], 1);
  EXPECT_EQ(snap["messages"], 7);
  const json& kept = snap["events"];
  // 5 increments; vezin history keeps seq 5 (spacing 0.2 s drops seq 6 from the history),
  // the latest state is seq 6: 7 events, each once.
  ASSERT_EQ(kept.size(), 7u);
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i]["seq"], i);
  EXPECT_EQ(kept[2]["sample_total_kg"].get<double>(), 0.03);
  EXPECT_EQ(kept[6]["speed"].get<double>(), 4.0);
}

TEST(DashboardHub, FirstMessageStartsRunOneWithASnapshot) {
  Hub hub;
  auto client = hub.Connect();
  std::vector<json> events = Next(hub, *client);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0]["run"], 0);  // no data yet
  EXPECT_TRUE(events[0]["last_message_age_s"].is_null());
  EXPECT_TRUE(events[0]["events"].empty());
  StartRun(hub);
  events = Next(hub, *client);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0]["type"], "snapshot");
  EXPECT_EQ(events[0]["run"], 1);
  EXPECT_EQ(events[0]["events"].size(), 1u);
}

TEST(DashboardHub, EveryBrowserGetsEveryEventInOrder) {
  Hub hub;
  StartRun(hub);
  std::vector<std::shared_ptr<Hub::Client>> clients;
  for (int i = 0; i < 3; ++i) {
    clients.push_back(hub.Connect());
    ASSERT_EQ(Next(hub, *clients.back()).at(0)["type"], "snapshot");
  }
  for (int i = 1; i <= 20; ++i) hub.Publish(Increment(i, 0, i, 0.001 * i));
  for (const auto& client : clients) {
    const std::vector<json> events = Next(hub, *client);
    ASSERT_EQ(events.size(), 20u);
    for (int i = 0; i < 20; ++i) EXPECT_EQ(events[static_cast<std::size_t>(i)]["seq"], i + 1);
  }
  EXPECT_EQ(hub.Stats().dropped, 0u);
}

TEST(DashboardHub, SlowBrowserIsResyncedWithoutCostingTheOthers) {
  HubOptions options;
  options.client_queue_capacity = 8;
  Hub hub(options);
  StartRun(hub);
  auto fast = hub.Connect();
  auto slow = hub.Connect();
  Next(hub, *fast);
  Next(hub, *slow);
  std::size_t fast_received = 0;
  for (int i = 1; i <= 100; ++i) {
    hub.Publish(Increment(i, 0, i, 0.001 * i));
    fast_received += Next(hub, *fast).size();  // the fast browser keeps up
  }
  EXPECT_EQ(fast_received, 100u);
  // The slow one filled its 8 places; the 9th event dropped those 8 and itself (9) and
  // switched it to a snapshot, which then carries all 101 increments (seq 0 to 100).
  const HubStats stats = hub.Stats();
  ASSERT_EQ(stats.per_client.size(), 2u);
  EXPECT_EQ(stats.per_client[0].dropped, 0u);
  EXPECT_EQ(stats.per_client[1].dropped, 9u);
  const std::vector<json> events = Next(hub, *slow);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0]["type"], "snapshot");
  EXPECT_EQ(events[0]["events"].size(), 101u);
  EXPECT_EQ(hub.Stats().per_client[1].resyncs, 1u);
}

TEST(DashboardHub, SamplesAreCoalescedForABrowserThatIsBehind) {
  Hub hub;
  StartRun(hub);
  auto client = hub.Connect();
  Next(hub, *client);
  for (int i = 1; i <= 100; ++i) {
    hub.Publish(State(i, i % 2 == 0 ? "vezin" : "primary_cutter", 0.01 * i, i));
  }
  const std::vector<json> events = Next(hub, *client);
  // One sample per station, the newest, in order of the stations' first samples: the
  // cutter's (odd seq) is seq 99, vezin's (even) seq 100.
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0]["station"], "primary_cutter");
  EXPECT_EQ(events[0]["seq"], 99);
  EXPECT_EQ(events[1]["seq"], 100);
  EXPECT_EQ(hub.Stats().per_client[0].coalesced, 98u);  // 100 samples, 2 delivered
  EXPECT_EQ(hub.Stats().per_client[0].dropped, 0u);
}

TEST(DashboardHub, SequenceStartingAgainIsANewRun) {
  Hub hub;
  StartRun(hub);
  auto client = hub.Connect();
  Next(hub, *client);
  for (int i = 1; i < 10; ++i) hub.Publish(Increment(i, 0, i, 0.1));
  Next(hub, *client);
  hub.Publish(Increment(0, 0, 0, 0.25));  // the twin restarted: seq 0 again
  const std::vector<json> events = Next(hub, *client);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0]["type"], "snapshot");
  EXPECT_EQ(events[0]["run"], 2);
  ASSERT_EQ(events[0]["events"].size(), 1u);  // nothing of run 1 survives
  EXPECT_EQ(events[0]["events"][0]["sample_total_kg"].get<double>(), 0.25);
  EXPECT_EQ(hub.Stats().messages, 11u);  // seq 0..9 of run 1, seq 0 of run 2
}

TEST(DashboardHub, HeartbeatTellsTheAgeOfTheLastMessage) {
  FakeClock clock;
  HubOptions options;
  options.clock = clock.Fn();
  Hub hub(options);
  auto client = hub.Connect();
  Next(hub, *client);
  // Nothing published, nothing due yet: an empty chunk, not a heartbeat.
  EXPECT_EQ(hub.NextChunk(*client, milliseconds(0)), std::string());
  StartRun(hub);
  Next(hub, *client);
  clock.now += milliseconds(1500);  // > heartbeat_period (1 s)
  const std::vector<json> events = Next(hub, *client);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0]["type"], "heartbeat");
  EXPECT_EQ(events[0]["last_message_age_s"].get<double>(), 1.5);  // the fake clock's step
  EXPECT_EQ(events[0]["run"], 1);
}

TEST(DashboardHub, BusyStreamStillCarriesAHeartbeatEveryTwoPeriods) {
  FakeClock clock;
  HubOptions options;
  options.clock = clock.Fn();
  Hub hub(options);
  StartRun(hub);
  auto client = hub.Connect();
  Next(hub, *client);  // snapshot at t = 0
  hub.Publish(Increment(1, 0, 1, 0.1));
  clock.now += milliseconds(1500);  // < 2 periods since the snapshot: events only
  EXPECT_EQ(Next(hub, *client).size(), 1u);
  hub.Publish(Increment(2, 0, 2, 0.1));
  clock.now += milliseconds(600);  // 2.1 s since the snapshot: the event, then a heartbeat
  const std::vector<json> events = Next(hub, *client);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0]["type"], "increment");
  EXPECT_EQ(events[1]["type"], "heartbeat");
  EXPECT_EQ(events[1]["last_message_age_s"].get<double>(), 0.6);  // published 0.6 s ago
}

TEST(DashboardHub, RefusesBrowsersBeyondTheLimitAndEndsDisconnectedStreams) {
  HubOptions options;
  options.max_clients = 2;
  Hub hub(options);
  auto a = hub.Connect();
  auto b = hub.Connect();
  EXPECT_TRUE(a && b);
  EXPECT_FALSE(hub.Connect());
  EXPECT_EQ(hub.Stats().clients_refused, 1u);
  hub.Disconnect(a);
  EXPECT_FALSE(hub.NextChunk(*a, milliseconds(0)).has_value());
  EXPECT_TRUE(hub.Connect());  // a's place is free again
  hub.Shutdown();
  EXPECT_FALSE(hub.NextChunk(*b, milliseconds(0)).has_value());
}

TEST(DashboardHub, InventedChannelsDisplaceEachOtherNeverThePlantsOwn) {
  // Issue 33 finding 4: 64 invented station channels filled the table and the real run's
  // channels were refused for the whole run. Now the line's own six channels
  // (Channels::PlantSampleChannels) are reserved and the invented ones evict each other.
  HubOptions options;
  options.max_channels = 3;
  Hub hub(options);
  std::int64_t seq = 0;
  for (int i = 0; i < 10; ++i) hub.Publish(State(seq++, "forged_" + std::to_string(i), 0.1, 1.0));
  // The plant's stations after the flood: every one is kept and updates.
  const std::vector<std::string> plant = {"primary_cutter", "vezin", "sample_belt_1",
                                          "sample_belt_2"};
  for (const std::string& station : plant) hub.Publish(State(seq++, station, 1.0, 2.0));
  for (int i = 10; i < 1000; ++i) {
    hub.Publish(State(seq++, "forged_" + std::to_string(i), 1.5, 1.0));
  }
  for (const std::string& station : plant) hub.Publish(State(seq++, station, 2.0, 5.0));
  const HubStats stats = hub.Stats();
  // 4 plant stations + max_channels (3) invented ones; the other 997 invented evicted.
  EXPECT_EQ(stats.channels, 4u + 3u);
  EXPECT_EQ(stats.evicted_channels, 1000u - 3u);
  EXPECT_EQ(stats.messages, static_cast<std::uint64_t>(seq));  // nothing refused
  const json snapshot = json::parse(hub.SnapshotJson());
  std::map<std::string, double> latest_speed;
  for (const json& e : snapshot["events"]) {
    latest_speed[e["station"].get<std::string>()] = e["speed"].get<double>();
  }
  for (const std::string& station : plant) EXPECT_EQ(latest_speed[station], 5.0) << station;
  // The invented channels kept are the three updated last.
  EXPECT_TRUE(latest_speed.contains("forged_999") && latest_speed.contains("forged_997"));
  EXPECT_FALSE(latest_speed.contains("forged_996"));
}

TEST(DashboardHub, ABrowsersQueueDoesNotGrowWithInventedChannels) {
  HubOptions options;
  options.max_channels = 3;
  Hub hub(options);
  hub.Publish(State(0, "vezin", 0.0, 1.0));  // run 1
  auto client = hub.Connect();
  ASSERT_TRUE(hub.NextChunk(*client, milliseconds(0)));  // its snapshot
  hub.Publish(State(1, "vezin", 0.1, 1.0));
  std::int64_t seq = 2;
  for (int i = 0; i < 500; ++i) hub.Publish(State(seq++, "forged_" + std::to_string(i), 0.1, 1.0));
  // Queued: the plant's vezin and the 3 invented channels still kept, one sample each.
  std::set<std::string> stations;
  for (const json& e : Events(*hub.NextChunk(*client, milliseconds(0)))) {
    if (e.contains("station")) stations.insert(e["station"].get<std::string>());  // no heartbeat
  }
  EXPECT_EQ(stations, (std::set<std::string>{"vezin", "forged_497", "forged_498", "forged_499"}));
}

TEST(DashboardHub, AnotherSendersNumbersNeitherEndNorRestartTheRun) {
  Hub hub;
  const auto from = [](DecodedMessage m, std::uint64_t sender) {
    m.sender = sender;
    return m;
  };
  // The twin (sender 1) numbers 0, 1, 2...; a forger (sender 2) sends 8.8e18, then 5.
  hub.Publish(from(State(0, "vezin", 0.0, 1.0), 1));
  hub.Publish(from(State(1, "vezin", 0.1, 1.0), 1));
  hub.Publish(from(State(8'800'000'000'000'000'000, "vezin", 0.2, 9.0), 2));
  hub.Publish(from(State(2, "vezin", 0.3, 1.0), 1));
  hub.Publish(from(State(5, "vezin", 0.4, 9.0), 2));
  hub.Publish(from(State(3, "vezin", 0.5, 1.0), 1));
  EXPECT_EQ(hub.Stats().run, 1);
  EXPECT_EQ(hub.Stats().run_messages, 6u);
  // A restarted twin is a new sender that starts from 0: a new run.
  hub.Publish(from(State(0, "vezin", 0.0, 1.0), 3));
  EXPECT_EQ(hub.Stats().run, 2);
}

TEST(DashboardHub, OversizedMessageIsRefused) {
  HubOptions options;
  options.max_message_bytes = 2000;
  Hub hub(options);
  DecodedMessage big = State(0, "vezin", 0.0, 1.0);
  std::get<lcmt::station_state_t>(big.message).mode_name = std::string(5000, 'x');
  hub.Publish(big);
  hub.Publish(State(1, "vezin", 0.1, 1.0));
  EXPECT_EQ(hub.Stats().refused_too_large, 1u);
  EXPECT_EQ(hub.Stats().messages, 1u);
}

TEST(DashboardHub, SnapshotStaysWithinItsBudgetOldestFirst) {
  HubOptions options;
  options.max_snapshot_bytes = 20'000;
  Hub hub(options);
  for (int i = 0; i < 400; ++i) hub.Publish(Increment(i, i / 10, i % 10, 0.001 * i));
  const HubStats stats = hub.Stats();
  EXPECT_LE(stats.snapshot_bytes, options.max_snapshot_bytes);
  EXPECT_GT(stats.snapshot_evicted, 0u);
  const json snapshot = json::parse(hub.SnapshotJson());
  // What is kept is the newest stretch: the last increment, and none older than the
  // oldest kept.
  const json& events = snapshot["events"];
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back()["seq"].get<int>(), 399);
  EXPECT_EQ(static_cast<std::uint64_t>(events.size()) + stats.snapshot_evicted, 400u);
  for (std::size_t k = 1; k < events.size(); ++k) {
    EXPECT_EQ(events[k]["seq"].get<int>(), events[k - 1]["seq"].get<int>() + 1);
  }
}

TEST(DashboardHub, BrowserQueueBytesBeyondTheCapResync) {
  HubOptions options;
  options.client_queue_bytes = 5'000;
  Hub hub(options);
  StartRun(hub);
  std::shared_ptr<Hub::Client> client = hub.Connect();
  Next(hub, *client);  // the snapshot
  for (int i = 1; i < 100; ++i) hub.Publish(Increment(i, 0, i, 0.01));
  const HubStats stats = hub.Stats();
  ASSERT_EQ(stats.per_client.size(), 1u);
  EXPECT_GT(stats.per_client[0].dropped, 0u);
  const std::vector<json> events = Next(hub, *client);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front()["type"], "snapshot");
}

}  // namespace
}  // namespace sampleline::messaging::dashboard
