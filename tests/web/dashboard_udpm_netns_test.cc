// Issue 33 finding 4, in a private network namespace: 200 station states forged on
// invented channels, then a genuine run (the scripted run of messaging_bus_driver) while a
// forger keeps sending numbers near 2^63. Before the fix the first 64 forged channels
// filled the hub's table and every station and pile message of the run was refused, and
// the forged numbers pushed seq_missing to 8.8e18. Now every genuine message reaches the
// hub and the page shows the run's own latest samples and events.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "messaging/channels.h"
#include "messaging/dashboard/server_limits.h"
#include "messaging/replay.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(DashboardUdpmNetns, ForgedChannelsAndNumbersLetEveryGenuineMessageThrough) {
  if (std::system("unshare -n true >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "unshare -n is not permitted here";
  }
  const char* dashboard_env = std::getenv("SAMPLELINE_DASHBOARD_UNDER_TEST");
  const std::string dashboard = dashboard_env != nullptr ? dashboard_env : SAMPLELINE_DASHBOARD;
  const fs::path work =
      fs::temp_directory_path() / ("dashboard_udpm_netns_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string command =
      "unshare -n sh -c 'ip link set lo up && ip link set lo multicast on && "
      "ip route add 224.0.0.0/4 dev lo && exec sh " SAMPLELINE_FORGERY_SCRIPT " " +
      work.string() + " " + dashboard + " " SAMPLELINE_UDPM_PROBE " " SAMPLELINE_BUS_DRIVER "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << Slurp(work / "dashboard.out");

  const json stats = json::parse(Slurp(work / "stats.json"));
  const json snapshot = json::parse(Slurp(work / "snapshot.json"));
  const auto genuine = sampleline::messaging::ReadRecordedLog((work / "genuine.lcm").string());
  // Everything the dashboard decoded went into the hub: 200 + 300 forged and the run's
  // messages; nothing refused (before: every station and pile message of the run).
  const std::uint64_t forged = 200 + 300;
  EXPECT_EQ(stats["source"]["decoded"].get<std::uint64_t>(), forged + genuine.messages.size());
  EXPECT_EQ(stats["messages"].get<std::uint64_t>(), forged + genuine.messages.size());
  // The forger's numbers are counted as its own jumps, not as the run's lost messages.
  EXPECT_EQ(stats["source"]["seq_missing"].get<std::uint64_t>(), 0u);

  // The page shows the genuine run: its latest sample per station and pile channel, and
  // every discrete event (cuts, increments, cycles), by sequence number.
  std::map<std::string, std::int64_t> latest_sample;
  std::set<std::int64_t> events;
  for (const auto& m : genuine.messages) {
    if (m.kind == sampleline::messaging::MessageKind::kStationState ||
        m.kind == sampleline::messaging::MessageKind::kPileProfile) {
      latest_sample[m.channel] = m.seq;
    } else if (m.kind != sampleline::messaging::MessageKind::kTwinStatus) {
      events.insert(m.seq);
    }
  }
  ASSERT_FALSE(latest_sample.empty());
  std::set<std::int64_t> shown;
  std::map<std::string, std::int64_t> shown_latest;
  for (const json& e : snapshot["events"]) {
    const std::string channel = e["channel"].get<std::string>();
    if (channel.find("FORGED") != std::string::npos) continue;
    shown.insert(e["seq"].get<std::int64_t>());
    shown_latest[channel] = std::max(shown_latest[channel], e["seq"].get<std::int64_t>());
  }
  for (const auto& [channel, seq] : latest_sample) {
    EXPECT_EQ(shown_latest[channel], seq) << channel << " is not the run's latest";
  }
  for (std::int64_t seq : events) EXPECT_TRUE(shown.contains(seq)) << "event " << seq << " missing";

  // Under the attack the page stays served: `/` answered 200 within 1 s at every probe (one
  // every 100 ms while the run was published), and the dashboard's resident memory grew by
  // less than its documented worst case (server_limits.h, docs/dashboard.md).
  std::istringstream probes(Slurp(work / "probes.txt"));
  int probe_count = 0;
  int probes_failed = -1;
  double slowest_s = -1.0;
  probes >> probe_count >> probes_failed >> slowest_s;
  EXPECT_GT(probe_count, 0);
  EXPECT_EQ(probes_failed, 0) << "of " << probe_count << " probes of /";
  EXPECT_LT(slowest_s, 1.0);
  const std::size_t rss_before = std::stoull(Slurp(work / "rss_before_kb.txt")) * 1024;
  const std::size_t rss_peak = std::stoull(Slurp(work / "rss_peak_kb.txt")) * 1024;
  EXPECT_LT(rss_peak - std::min(rss_peak, rss_before),
            sampleline::messaging::dashboard::kWorstCaseMemoryBytes);
  std::cout << "[ figures  ] " << genuine.messages.size() << " genuine messages, " << forged
            << " forged; hub channels " << stats["channels"] << ", evicted "
            << stats.value("evicted_channels", json(-1)) << "; / probed " << probe_count
            << " times, slowest " << slowest_s << " s; peak RSS " << rss_peak / 1024
            << " KiB (before the attack " << rss_before / 1024 << " KiB)\n";
  fs::remove_all(work);
}

}  // namespace
