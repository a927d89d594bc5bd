// The dashboard's server on its own terms (loopback only): a busy port is refused with a
// clear error and exit 2 (no SO_REUSEPORT), a warning beyond loopback, the per-client
// caps, an oversized header, a log URL that would truncate the log, keep-alive.

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "messaging/dashboard/dashboard.h"
#include "tests/web/raw_client.h"

namespace sampleline::messaging::dashboard {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::ConnectFrom;
using testing::Probe;

DashboardOptions LocalOptions() {
  DashboardOptions options;
  options.lcm_url = "memq://";
  options.port = 0;
  return options;
}

TEST(DashboardServer, SecondDashboardOnABusyPortExitsTwoWithAClearError) {
  Dashboard first(LocalOptions());
  first.Start();
  DashboardOptions options = LocalOptions();
  options.port = first.port();
  ::testing::internal::CaptureStderr();
  const int code = dashboard::Run(options);
  const std::string error = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 2);
  EXPECT_NE(error.find("port " + std::to_string(first.port()) + " is in use on 127.0.0.1"),
            std::string::npos)
      << error;
  // The first one still answers alone (with SO_REUSEPORT both would have bound).
  EXPECT_EQ(Probe(first.port(), "/stats.json").status, 200);
}

TEST(DashboardServer, ListensWithARealBacklog) {
  Dashboard dashboard(LocalOptions());
  dashboard.Start();
  // `ss -ltn` shows a listening socket's backlog as its Send-Q: 1024 (ServerLimits), where
  // cpp-httplib listens with 5. The kernel caps it at net.core.somaxconn (4096 here).
  const std::string command = "ss -ltnH 'sport = :" + std::to_string(dashboard.port()) + "'";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[512] = {};
  const bool read = std::fgets(line, sizeof(line), pipe) != nullptr;
  ::pclose(pipe);
  ASSERT_TRUE(read) << command;
  // "LISTEN 0 1024 127.0.0.1:PORT 0.0.0.0:*"
  std::istringstream fields(line);
  std::string state;
  int recv_q = -1, send_q = -1;
  fields >> state >> recv_q >> send_q;
  EXPECT_EQ(state, "LISTEN");
  EXPECT_EQ(send_q, 1024) << line;
}

TEST(DashboardServer, WarnsWhenListeningBeyondLoopback) {
  Dashboard local(LocalOptions());
  local.Start();
  EXPECT_TRUE(local.loopback_only());
  DashboardOptions options = LocalOptions();
  options.bind_address = "0.0.0.0";  // bound for a moment, no traffic
  Dashboard open(options);
  open.Start();
  EXPECT_FALSE(open.loopback_only());
}

TEST(DashboardServer, RefusesALogUrlThatWouldWriteTheLog) {
  DashboardOptions options = LocalOptions();
  options.lcm_url = "file:///tmp/never_written.lcmlog?speed=0&mode=w";
  EXPECT_THROW(Dashboard dashboard(options), std::invalid_argument);
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(dashboard::Run(options), 2);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("mode=w"), std::string::npos);
}

TEST(DashboardServer, PerClientConnectionCap) {
  testing::RaiseFileLimit();
  Dashboard dashboard(LocalOptions());
  dashboard.Start();
  // 70 connections from one address; the cap is 64 (ServerLimits): 6 closed at once.
  std::vector<int> fds;
  for (int i = 0; i < 70; ++i) fds.push_back(ConnectFrom("127.0.3.1", dashboard.port()));
  std::this_thread::sleep_for(300ms);  // well within the 5 s request deadline
  int closed = 0;
  for (int fd : fds) closed += testing::ClosedWithin(fd, 5ms) ? 1 : 0;
  for (int fd : fds) ::close(fd);
  EXPECT_EQ(closed, 6);
  EXPECT_EQ(dashboard.server_stats().refused_per_client, 6u);
  // Another address is not affected.
  EXPECT_EQ(Probe(dashboard.port(), "/").status, 200);
}

TEST(DashboardServer, PerClientStreamCap) {
  Dashboard dashboard(LocalOptions());
  dashboard.Start();
  // 10 event streams from one address: 8 (ServerLimits) get a stream, 2 a 503.
  std::vector<int> fds;
  int served = 0, refused = 0;
  for (int i = 0; i < 10; ++i) {
    const int fd = ConnectFrom("127.0.3.2", dashboard.port());
    const std::string request = "GET /events HTTP/1.1\r\nHost: x\r\n\r\n";
    ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    const std::string head = testing::ReadFor(fd, 1000ms, 12);
    served += head.starts_with("HTTP/1.1 200") ? 1 : 0;
    refused += head.starts_with("HTTP/1.1 503") ? 1 : 0;
    fds.push_back(fd);
  }
  EXPECT_EQ(served, 8);
  EXPECT_EQ(refused, 2);
  EXPECT_EQ(dashboard.server_stats().refused_streams_per_client, 2u);
  for (int fd : fds) ::close(fd);
}

TEST(DashboardServer, OversizedHeaderIsRefused) {
  Dashboard dashboard(LocalOptions());
  dashboard.Start();
  const int fd = ConnectFrom("127.0.0.1", dashboard.port());
  const std::string request = "GET / HTTP/1.1\r\nX-Big: " + std::string(9000, 'a') + "\r\n\r\n";
  ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
  EXPECT_TRUE(testing::ReadFor(fd, 1000ms).starts_with("HTTP/1.1 431"));
  ::close(fd);
  EXPECT_EQ(dashboard.server_stats().headers_too_large, 1u);
}

TEST(DashboardServer, KeepAliveAndPipelinedRequests) {
  Dashboard dashboard(LocalOptions());
  dashboard.Start();
  const int fd = ConnectFrom("127.0.0.1", dashboard.port());
  // Two requests in one write: both answered on the same connection, in order.
  const std::string two =
      "GET /stats.json HTTP/1.1\r\nHost: x\r\n\r\nGET /dashboard.css HTTP/1.1\r\nHost: x\r\n\r\n";
  ::send(fd, two.data(), two.size(), MSG_NOSIGNAL);
  const std::string answers = testing::ReadFor(fd, 1500ms);
  const std::size_t first = answers.find("HTTP/1.1 200");
  const std::size_t second = answers.find("HTTP/1.1 200", first + 1);
  EXPECT_NE(first, std::string::npos);
  EXPECT_NE(second, std::string::npos) << answers.substr(0, 400);
  EXPECT_NE(answers.find("text/css"), std::string::npos);
  ::close(fd);
  EXPECT_EQ(dashboard.server_stats().accepted, 1u);
}

}  // namespace
}  // namespace sampleline::messaging::dashboard
