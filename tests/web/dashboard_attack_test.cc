// Issue 33 finding 3, each attack as the issue describes it, inside a private network
// namespace (in_netns.sh: the dashboard's udpm input and its HTTP never leave it). During
// each attack a genuine publisher sends alarms over udpm and a genuine browser (an
// EventSource-like reader from 127.0.0.1, reconnecting 1 s after its stream ends) must
// receive every one; `/` must answer 200 within 1 s (the figure) every 100 ms; and
// the process's peak resident memory must stay within the documented worst case
// (kWorstCaseMemoryBytes, server_limits.h). Attackers connect from addresses of their own
// in 127.0.0.0/8 unless the attack is about sharing 127.0.0.1.

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "messaging/channels.h"
#include "messaging/codec.h"
#include "messaging/dashboard/assets.h"
#include "messaging/dashboard/dashboard.h"
#include "messaging/lcm_bus.h"
#include "tests/web/raw_client.h"

namespace sampleline::messaging::dashboard {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::ConnectFrom;

constexpr double kRootAnswerS = 1.0;  // issue 33: "answers / within 1 s"
// Loopback multicast inside the namespace; ttl=0 keeps it on this host in any case.
constexpr char kUdpmUrl[] = "udpm://239.255.76.67:7667?ttl=0";

// Only the loopback device exists in a namespace made by in_netns.sh.
bool InPrivateNamespace() {
  std::ifstream devices("/proc/net/dev");
  std::string line;
  int others = 0;
  while (std::getline(devices, line)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string name = line.substr(0, colon);
    name.erase(0, name.find_first_not_of(' '));
    others += name == "lo" ? 0 : 1;
  }
  return others == 0;
}

std::size_t ChartBytes() {
  for (const Asset& asset : EmbeddedAssets()) {
    if (asset.name == "chart.umd.js") return asset.body.size();
  }
  return 0;
}

// Alarms with seq 0, 1, ... every 50 ms over udpm, as the twin publishes them.
class GenuinePublisher {
 public:
  GenuinePublisher() : bus_(kUdpmUrl) {
    thread_ = std::thread([this] {
      std::vector<std::uint8_t> bytes;
      while (!stop_.load()) {
        lcmt::alarm_t m{};
        m.seq = sent_;
        m.utime = sent_ * 50000;
        m.rule = "attack_test";
        m.severity_name = "info";
        m.text = "genuine " + std::to_string(sent_);
        EncodeInto(m, &bytes);
        bus_.Publish(Channels().Alarm(), bytes);
        ++sent_;
        std::this_thread::sleep_for(50ms);
      }
    });
  }
  /// Stops; the number of alarms published (seq 0 .. n-1).
  std::int64_t Stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
    return sent_;
  }
  ~GenuinePublisher() { Stop(); }

 private:
  LcmBus bus_;
  std::atomic<bool> stop_{false};
  std::int64_t sent_ = 0;
  std::thread thread_;
};

// Reads /events from 127.0.0.1 as the page's EventSource does, and keeps the alarm seqs it
// sees, one by one or in a snapshot.
class GenuineBrowser {
 public:
  explicit GenuineBrowser(int port) {
    thread_ = std::thread([this, port] { Run(port); });
  }
  ~GenuineBrowser() { Stop(); }
  void Stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  bool HasAll(std::int64_t count) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::int64_t seq = 0; seq < count; ++seq) {
      if (!seqs_.contains(seq)) return false;
    }
    return true;
  }
  std::size_t Received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return seqs_.size();
  }
  int refused() const { return refused_.load(); }

 private:
  void Run(int port);
  void Take(const std::string& data);
  std::atomic<bool> stop_{false};
  std::atomic<int> refused_{0};
  std::mutex mutex_;
  std::set<std::int64_t> seqs_;
  std::thread thread_;
};

void GenuineBrowser::Take(const std::string& data) {
  const json event = json::parse(data, nullptr, false);
  if (!event.is_object()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (event.value("type", "") == "alarm") seqs_.insert(event["seq"].get<std::int64_t>());
  if (event.value("type", "") != "snapshot") return;
  for (const json& kept : event["events"]) {
    if (kept.value("type", "") == "alarm") seqs_.insert(kept["seq"].get<std::int64_t>());
  }
}

void GenuineBrowser::Run(int port) {
  while (!stop_.load()) {
    const int fd = ConnectFrom("127.0.0.1", port);
    const std::string request = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    std::string text;
    while (!stop_.load()) {
      const std::string more = testing::ReadFor(fd, 200ms);
      if (more.empty() && testing::ClosedWithin(fd, 1ms)) break;
      text += more;
      if (text.starts_with("HTTP/1.1 503")) ++refused_;
      // Chunked framing aside, every event is one "data: ...\n\n" line.
      for (std::size_t at; (at = text.find("data: ")) != std::string::npos;) {
        const std::size_t end = text.find("\n\n", at);
        if (end == std::string::npos) break;
        Take(text.substr(at + 6, end - at - 6));
        text.erase(0, end + 2);
      }
      if (text.starts_with("HTTP/1.1 503")) break;
    }
    ::close(fd);
    for (int i = 0; i < 10 && !stop_.load(); ++i)
      std::this_thread::sleep_for(100ms);  // retry: 1000
  }
}

class DashboardAttack : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!InPrivateNamespace()) GTEST_SKIP() << "run through tests/web/in_netns.sh (ctest does)";
    testing::RaiseFileLimit();
    DashboardOptions options;
    options.lcm_url = kUdpmUrl;
    options.port = 0;
    dashboard_ = std::make_unique<Dashboard>(options);
    dashboard_->Start();
    port_ = dashboard_->port();
    publisher_ = std::make_unique<GenuinePublisher>();
    rss_before_ = testing::ResidentBytes();
    ASSERT_TRUE(testing::ResetPeakResident());
  }

  // Probes `/` every 100 ms for `duration`: each must be 200 within kRootAnswerS.
  void ExpectRootAnswered(std::chrono::milliseconds duration) {
    const auto until = std::chrono::steady_clock::now() + duration;
    double slowest_s = 0.0;
    int probes = 0;
    while (std::chrono::steady_clock::now() < until) {
      const testing::ProbeResult probe = testing::Probe(port_, "/", "127.0.0.1", 3000ms);
      EXPECT_EQ(probe.status, 200) << "probe " << probes;
      EXPECT_LT(probe.seconds, kRootAnswerS) << "probe " << probes;
      slowest_s = std::max(slowest_s, probe.seconds);
      ++probes;
      std::this_thread::sleep_for(100ms);
    }
    std::cout << probes << " probes of /, slowest " << slowest_s * 1e3 << " ms\n";
  }

  // The publisher stops; the browser must hold every alarm within 3 s (a snapshot after a
  // reconnect comes within its 1 s retry).
  void ExpectEveryGenuineMessage(GenuineBrowser* browser) {
    const std::int64_t sent = publisher_->Stop();
    EXPECT_GT(sent, 10);  // 50 ms apart over attacks of 2 s and more
    for (int i = 0; i < 30 && !browser->HasAll(sent); ++i) std::this_thread::sleep_for(100ms);
    EXPECT_TRUE(browser->HasAll(sent)) << browser->Received() << " of " << sent << " alarms";
  }

  void ExpectWithinDocumentedMemory() {
    const std::size_t peak = testing::PeakResidentBytes();
    std::cout << "RSS before " << rss_before_ / 1024 << " KiB, peak during the attack "
              << peak / 1024 << " KiB\n";
    if (testing::kAddressSanitizer) return;  // its quarantine holds freed memory
    EXPECT_LT(peak - std::min(peak, rss_before_), kWorstCaseMemoryBytes);
  }

  json ServerStats() {
    return json::parse(testing::Probe(port_, "/stats.json").body, nullptr, false)["server"];
  }

  std::unique_ptr<Dashboard> dashboard_;
  std::unique_ptr<GenuinePublisher> publisher_;
  int port_ = 0;
  std::size_t rss_before_ = 0;
};

// `count` connections, connection i from 127.0.(1 + i / 200).(1 + i % 200), each sending
// `text`; closed on destruction.
struct Attackers {
  Attackers(int port, int count, const std::string& text) {
    for (int i = 0; i < count; ++i) {
      const std::string source =
          "127.0." + std::to_string(1 + i / 200) + "." + std::to_string(1 + i % 200);
      fds.push_back(ConnectFrom(source, port));
      ::send(fds.back(), text.data(), text.size(), MSG_NOSIGNAL);
    }
  }
  ~Attackers() {
    for (int fd : fds) ::close(fd);
  }
  std::vector<int> fds;
};

// Reads what `fd` receives until it closes, `timeout` passes or `cap` bytes came; the count.
std::size_t Drain(int fd, std::chrono::milliseconds timeout, std::size_t cap) {
  std::size_t total = 0;
  const auto until = std::chrono::steady_clock::now() + timeout;
  std::vector<char> buffer(1 << 16);
  while (total < cap && std::chrono::steady_clock::now() < until) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), 0);
    if (n <= 0) break;
    total += static_cast<std::size_t>(n);
  }
  return total;
}

TEST_F(DashboardAttack, FourRequestsOfTwoThousandRangesEach) {
  GenuineBrowser browser(port_);
  // Issue 33: `Range: bytes=0-,0-,...` with 2,000 ranges, a 6 kB request, returned 411 MB
  // (2,000 copies of chart.umd.js) and four at once took 1.8 GB.
  std::string ranges = "0-";
  for (int i = 1; i < 2000; ++i) ranges += ",0-";
  const std::string request =
      "GET /chart.umd.js HTTP/1.1\r\nHost: 127.0.0.1\r\nRange: bytes=" + ranges +
      "\r\nConnection: close\r\n\r\n";
  EXPECT_GT(request.size(), 6000u);
  const std::size_t chart = ChartBytes();
  ASSERT_GT(chart, 0u);
  Attackers attack(port_, 4, request);
  std::vector<std::size_t> received(attack.fds.size());
  std::vector<std::thread> readers;
  for (std::size_t i = 0; i < attack.fds.size(); ++i) {
    // Read at most 4 copies: past one the test has failed already.
    readers.emplace_back([&, i] { received[i] = Drain(attack.fds[i], 10s, 4 * chart); });
  }
  ExpectRootAnswered(2000ms);
  for (std::thread& reader : readers) reader.join();
  std::cout << "chart.umd.js " << chart << " B; answers " << received[0] << ", " << received[1]
            << ", " << received[2] << ", " << received[3] << " B\n";
  for (std::size_t bytes : received) {
    // The whole file once (the ranges dropped) and a response header (~200 B; 1 KiB).
    EXPECT_GT(bytes, chart);
    EXPECT_LE(bytes, chart + 1024);
  }
  ExpectWithinDocumentedMemory();
  ExpectEveryGenuineMessage(&browser);
  EXPECT_EQ(ServerStats().value("ranges_dropped", 0), 4);
}

TEST_F(DashboardAttack, SeventyEncodedEventStreamRequests) {
  GenuineBrowser browser(port_);
  std::this_thread::sleep_for(300ms);  // its stream first
  // Issue 33: each `/%65vents` was a file to the gatekeeper and a stream to httplib: it
  // held one of the 4 file workers for 10 s, and with 70 of them `/` answered 503.
  Attackers attack(port_, 70, "GET /%65vents HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  ExpectRootAnswered(3000ms);
  int streams = 0, refused = 0;
  for (int fd : attack.fds) {
    const std::string head = testing::ReadFor(fd, 200ms, 12);
    streams += head.starts_with("HTTP/1.1 200") ? 1 : 0;
    refused += head.starts_with("HTTP/1.1 503") ? 1 : 0;
  }
  // Streams now: the 16 stream workers (HubOptions::max_clients) less the browser's; the
  // rest refused at once, as any stream beyond the budget (dashboard_flood_test.cc).
  EXPECT_EQ(streams, 15);
  EXPECT_EQ(refused, 70 - 15);
  EXPECT_EQ(ServerStats().value("files_busy", -1), 0);  // no file worker was taken
  ExpectWithinDocumentedMemory();
  ExpectEveryGenuineMessage(&browser);
}

TEST_F(DashboardAttack, SixtyEightPostBodiesTrickledAtAByteASecond) {
  GenuineBrowser browser(port_);
  // Issue 33: 68 such requests (4 file workers + 64 queued) made `/` answer 503.
  Attackers attack(port_, 68, "POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 100\r\n\r\n");
  std::atomic<bool> trickling{true};
  std::thread trickle([&] {
    for (int second = 0; second < 3 && trickling.load(); ++second) {  // at most 3 s
      for (int fd : attack.fds) ::send(fd, "x", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
      std::this_thread::sleep_for(1s);
    }
  });
  ExpectRootAnswered(3000ms);
  trickling.store(false);
  trickle.join();
  int closed = 0;
  for (int fd : attack.fds) closed += testing::ClosedWithin(fd, 100ms) ? 1 : 0;
  EXPECT_EQ(closed, 68);  // refused at once (413), no worker waited for the bodies
  EXPECT_EQ(ServerStats().value("bodies_refused", 0), 68);
  ExpectWithinDocumentedMemory();
  ExpectEveryGenuineMessage(&browser);
}

TEST_F(DashboardAttack, SixtyEightBrotliRequestsForChartJs) {
  GenuineBrowser browser(port_);
  // Found with issue 33: httplib compressed with brotli when asked, 0.5 s of CPU and
  // ~10 MB per answer of chart.umd.js (gzip: 15 ms). 68 at once (4 file workers + 64
  // queued, as the queue then was) kept `/` waiting for seconds; with gzip they still
  // filled that queue at once and `/` was told 503 (a clean clone, 2026-12-25): the queue
  // is 128 deep (server_limits.h).
  Attackers attack(port_, 68,
                   "GET /chart.umd.js HTTP/1.1\r\nHost: 127.0.0.1\r\nAccept-Encoding: br\r\n"
                   "Connection: close\r\n\r\n");
  std::atomic<bool> reading{true};
  std::thread reader([&] {  // the attackers take their answers
    while (reading.load()) {
      for (int fd : attack.fds) Drain(fd, 1ms, 1 << 20);
    }
  });
  ExpectRootAnswered(2000ms);
  reading.store(false);
  reader.join();
  ExpectWithinDocumentedMemory();
  ExpectEveryGenuineMessage(&browser);
}

TEST_F(DashboardAttack, ALocalProcessHoldingEightStreams) {
  // Issue 33: the per-address caps apply to 127.0.0.1, which every local browser shares;
  // a process holding 8 /events streams (max_streams_per_client) denied everyone else.
  std::vector<int> hog;
  for (int i = 0; i < 8; ++i) {
    hog.push_back(ConnectFrom("127.0.0.1", port_));
    const std::string request = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    ::send(hog.back(), request.data(), request.size(), MSG_NOSIGNAL);
  }
  std::atomic<bool> hogging{true};
  std::thread reader([&] {  // it reads its streams, as browsers would
    while (hogging.load()) {
      for (int fd : hog) Drain(fd, 10ms, 1 << 20);
    }
  });
  // It has held them longer than ServerLimits::stream_min_life (2 s).
  std::this_thread::sleep_for(2500ms);
  GenuineBrowser browser(port_);
  ExpectRootAnswered(2000ms);
  EXPECT_EQ(browser.refused(), 0);
  ExpectWithinDocumentedMemory();
  ExpectEveryGenuineMessage(&browser);
  // The hog's oldest stream made room; the hog keeps the other 7.
  EXPECT_EQ(ServerStats().value("streams_evicted", 0), 1);
  hogging.store(false);
  reader.join();
  for (int fd : hog) ::close(fd);
}

}  // namespace
}  // namespace sampleline::messaging::dashboard
