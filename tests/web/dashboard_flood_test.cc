// Issue 17 reproducer 6: the dashboard must answer while it is flooded from loopback.
// Each flood is bounded in count and time; every client connects to 127.0.0.1 from a
// source address of its own in 127.0.0.0/8 (no traffic leaves the machine). The probe
// comes from 127.0.0.1, a client the flood is not: a flood from the probe's own address
// would only hit that address's per-client cap (tested in dashboard_server_test.cc).
//
// The stated figure for every probe is 2 s: with nothing else running, a probe answers
// in about a millisecond; 2 s leaves room for the loaded 2-core test machine, and a denied
// dashboard (issue 17: no answer in 15 s) is far beyond it.

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "messaging/codec.h"
#include "messaging/dashboard/dashboard.h"
#include "messaging/log_file.h"
#include "tests/web/raw_client.h"

namespace sampleline::messaging::dashboard {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::ClosedWithin;
using testing::ConnectFrom;
using testing::Probe;
using testing::ProbeResult;

constexpr double kProbeLimitS = 2.0;  // see the file comment

// Source address i of a flood: 127.0.1.x, 127.0.2.x, ... (never 127.0.0.1, the probe's).
std::string FloodSource(int i) {
  return "127.0." + std::to_string(1 + i / 200) + "." + std::to_string(1 + i % 200);
}

DashboardOptions LocalOptions() {
  DashboardOptions options;
  options.lcm_url = "memq://";
  options.port = 0;
  return options;
}

// Probes the page and the status while `flooding` is true; every answer must be 200
// within the limit.
void ExpectProbesAnswered(int port, int probes, std::chrono::milliseconds spacing) {
  double slowest_s = 0.0;
  for (int i = 0; i < probes; ++i) {
    const ProbeResult page = Probe(port, i % 2 == 0 ? "/" : "/stats.json");
    EXPECT_EQ(page.status, 200) << "probe " << i;
    EXPECT_LT(page.seconds, kProbeLimitS) << "probe " << i;
    slowest_s = std::max(slowest_s, page.seconds);
    std::this_thread::sleep_for(spacing);
  }
  std::cout << probes << " probes during the flood, slowest " << slowest_s * 1e3 << " ms\n";
}

json Stats(int port) { return json::parse(Probe(port, "/stats.json").body); }

class Sockets {
 public:
  ~Sockets() {
    for (int fd : fds_) ::close(fd);
  }
  void Add(int fd) { fds_.push_back(fd); }
  const std::vector<int>& fds() const { return fds_; }

 private:
  std::vector<int> fds_;
};

// `count` connections from as many flood addresses, each sending `text` ("" nothing).
void OpenFlood(int port, int count, const std::string& text, Sockets* sockets) {
  for (int i = 0; i < count; ++i) {
    const int fd = ConnectFrom(FloodSource(i), port);
    ASSERT_GE(fd, 0) << i;
    sockets->Add(fd);
    if (!text.empty()) {
      ASSERT_EQ(::send(fd, text.data(), text.size(), MSG_NOSIGNAL),
                static_cast<ssize_t>(text.size()));
    }
  }
}

// Each test starts a dashboard; floods open a thousand sockets.
class DashboardFlood : public ::testing::Test {
 protected:
  void SetUp() override { testing::RaiseFileLimit(); }
  int Start(const DashboardOptions& options = LocalOptions()) {
    dashboard_ = std::make_unique<Dashboard>(options);
    dashboard_->Start();
    return dashboard_->port();
  }
  json FloodWithIdleSockets(const DashboardOptions& options);
  std::unique_ptr<Dashboard> dashboard_;
};

// 500 connections from 500 addresses that send nothing, then probes; the server's counters.
json DashboardFlood::FloodWithIdleSockets(const DashboardOptions& options) {
  const int port = Start(options);
  Sockets idle;
  OpenFlood(port, 500, "", &idle);
  ExpectProbesAnswered(port, 8, 100ms);
  return Stats(port);
}

TEST_F(DashboardFlood, HundredSlowLorisConnections) {
  const int port = Start();
  // 100 connections from 100 addresses each start a request and add a header byte every
  // 0.5 s: they never finish it (the attack of issue 17: 100 such held every thread).
  Sockets loris;
  ASSERT_NO_FATAL_FAILURE(
      OpenFlood(port, 100, "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ", &loris));
  std::atomic<bool> dripping{true};
  std::thread drip([&] {
    for (int round = 0; round < 16 && dripping.load(); ++round) {  // at most 8 s
      for (int fd : loris.fds()) ::send(fd, "a", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
      std::this_thread::sleep_for(500ms);
    }
  });
  // Over the default 5 s request deadline, probes every 0.25 s.
  ExpectProbesAnswered(port, 12, 250ms);
  // The deadline (5 s from accept) has closed every slow connection by 7 s.
  std::this_thread::sleep_for(3500ms);
  dripping.store(false);
  drip.join();
  int closed = 0;
  for (int fd : loris.fds()) closed += ClosedWithin(fd, 500ms) ? 1 : 0;
  EXPECT_EQ(closed, 100);
  const json stats = Stats(port);
  EXPECT_GE(stats["server"]["request_timeouts"].get<int>(), 100) << stats.dump();
  EXPECT_LE(stats["server"]["open"].get<int>(), 2) << stats.dump();  // the probe's own
}

TEST_F(DashboardFlood, FiveHundredIdleSockets) {
  // Issue 17: no answer in 15 s.
  const json stats = FloodWithIdleSockets(LocalOptions());
  // Every idle socket was accepted (1024 connections allowed) and waits, holding no thread.
  EXPECT_GE(stats["server"]["waiting"].get<int>(), 500) << stats.dump();
}

TEST_F(DashboardFlood, IdleSocketsBeyondTheConnectionCapMakeRoom) {
  DashboardOptions options = LocalOptions();
  options.server.max_connections = 100;
  // The oldest idle connections are closed to make room: the probes still get in.
  const json stats = FloodWithIdleSockets(options);
  EXPECT_LE(stats["server"]["open"].get<int>(), 100) << stats.dump();
  // 500 idle sockets into 100 places: at least 400 closed to make room (the probes close
  // their own connections).
  EXPECT_GE(stats["server"]["evicted"].get<int>(), 400) << stats.dump();
}

TEST_F(DashboardFlood, FiveHundredEventStreamClients) {
  const int port = Start();
  // 500 /events clients from 500 addresses (issue 17: 16 served, 448 got nothing).
  Sockets streams;
  ASSERT_NO_FATAL_FAILURE(
      OpenFlood(port, 500, "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", &streams));
  ExpectProbesAnswered(port, 8, 100ms);
  // Every client has an answer: a stream (the 16 stream workers, HubOptions::max_clients)
  // or an immediate 503.
  int served = 0, refused = 0, silent = 0;
  for (int fd : streams.fds()) {
    const std::string head = testing::ReadFor(fd, 2000ms, 12);
    if (head.starts_with("HTTP/1.1 200")) {
      ++served;
    } else if (head.starts_with("HTTP/1.1 503")) {
      ++refused;
    } else {
      ++silent;
    }
  }
  EXPECT_EQ(served, 16);
  EXPECT_EQ(refused, 500 - 16);
  EXPECT_EQ(silent, 0);
  const json stats = Stats(port);
  EXPECT_EQ(stats["server"]["streams_busy"].get<int>() + stats["clients_refused"].get<int>(),
            500 - 16)
      << stats.dump();
}

TEST_F(DashboardFlood, TwoHundredThousandForeignStationChannels) {
  // 200k station states on 200k invented channels (SAMPLELINE_STATE_FOREIGN_<i>), read
  // through LCM from a log (the same receive path as the network, without one).
  const std::filesystem::path log_path =
      std::filesystem::temp_directory_path() /
      ("dashboard_flood_test_" + std::to_string(::getpid()) + ".lcmlog");
  constexpr int kChannels = 200000;
  {
    LogWriter log(log_path.string());
    std::vector<std::uint8_t> bytes;
    for (int i = 0; i < kChannels; ++i) {
      lcmt::station_state_t m{};
      m.utime = i;
      m.seq = i;
      m.station = "foreign_" + std::to_string(i);
      m.mode_name = "running";
      EncodeInto(m, &bytes);
      log.Write("SAMPLELINE_STATE_FOREIGN_" + std::to_string(i), bytes, i);
    }
  }
  const std::size_t rss_before = testing::ResidentBytes();
  DashboardOptions options = LocalOptions();
  options.lcm_url = "file://" + log_path.string() + "?speed=0";
  const int port = Start(options);
  Dashboard& dashboard = *dashboard_;
  double slowest_probe_s = 0.0;
  int probes = 0;
  while (!dashboard.hub().Stats().source.ended && probes < 600) {  // at most ~60 s
    const ProbeResult probe = Probe(port, probes % 2 == 0 ? "/" : "/stats.json");
    EXPECT_EQ(probe.status, 200);
    slowest_probe_s = std::max(slowest_probe_s, probe.seconds);
    ++probes;
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_TRUE(dashboard.hub().Stats().source.ended);
  EXPECT_LT(slowest_probe_s, kProbeLimitS);
  const HubStats stats = dashboard.hub().Stats();
  EXPECT_EQ(stats.source.decoded, static_cast<std::uint64_t>(kChannels));
  // 64 invented channels kept (HubOptions::max_channels), each new one beyond displacing
  // the least recently updated (issue 33: the line's own channels are reserved apart).
  EXPECT_EQ(stats.channels, 64u);
  EXPECT_EQ(stats.evicted_channels, static_cast<std::uint64_t>(kChannels - 64));
  // The snapshot holds 64 stations (latest + thinned history, ~200 B each): well under
  // 1 MB, where issue 17 measured 36 MB sent to every browser.
  const ProbeResult snapshot = Probe(port, "/snapshot.json");
  EXPECT_EQ(snapshot.status, 200);
  EXPECT_LT(snapshot.body.size(), 1u << 20);
  const std::size_t rss_after = testing::ResidentBytes();
  std::cout << "RSS before " << rss_before / 1024 << " KiB, after " << rss_after / 1024 << " KiB; "
            << probes << " probes, slowest " << slowest_probe_s << " s\n";
  // Bound: the hub keeps <= 64 channels and <= 8 MB of JSON (HubOptions), the decoder counts
  // at most kMaxCountedChannels (1024) channels by name, and the log is read by our own
  // reader (messaging/log_file.h), not liblcm, whose handler cache remembered every channel
  // name it saw (~275 B a name, +55 MB for these 200k before the reader was ours). Nothing
  // left grows with the number of distinct names: measured +1.4 MB for 200k (the allocator's
  // high-water mark of the 200k decodes). The bound is 16 MB: flat, with the allocator's
  // margin, far below the 55 MB a per-name cost would add.
  if (testing::kAddressSanitizer) {
    std::cout << "RSS bound not checked under ASan (its quarantine holds freed memory)\n";
  } else {
    EXPECT_LT(rss_after - std::min(rss_after, rss_before), 16u << 20);
  }
  std::filesystem::remove(log_path);
}

}  // namespace
}  // namespace sampleline::messaging::dashboard
