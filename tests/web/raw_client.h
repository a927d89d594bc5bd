#pragma once

// Raw TCP clients for the dashboard's load tests: connections from a chosen loopback
// source address (all of 127.0.0.0/8 is this machine), so that a flood and the probe
// are different "clients" to the server's per-client caps, and a probe that times a
// request end to end.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <string>

#include "tests/address_sanitizer.h"

namespace sampleline::messaging::dashboard::testing {

/// A connected socket from `source` (e.g. "127.0.0.7") to 127.0.0.1:port; -1 on failure.
inline int ConnectFrom(const std::string& source, int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in local{};
  local.sin_family = AF_INET;
  ::inet_pton(AF_INET, source.c_str(), &local.sin_addr);
  sockaddr_in remote{};
  remote.sin_family = AF_INET;
  remote.sin_port = htons(static_cast<std::uint16_t>(port));
  ::inet_pton(AF_INET, "127.0.0.1", &remote.sin_addr);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof(local)) != 0 ||
      ::connect(fd, reinterpret_cast<sockaddr*>(&remote), sizeof(remote)) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

/// Reads what arrives within `timeout` (until the peer closes or `max` bytes).
inline std::string ReadFor(int fd, std::chrono::milliseconds timeout, std::size_t max = 65536) {
  std::string out;
  const auto until = std::chrono::steady_clock::now() + timeout;
  char buffer[4096];
  while (out.size() < max) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
    const ssize_t n = ::recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

/// True if the peer has closed the connection (or reset it) within `timeout`.
inline bool ClosedWithin(int fd, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  char buffer[4096];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    if (::recv(fd, buffer, sizeof(buffer), 0) <= 0) return true;
  }
}

struct ProbeResult {
  int status = 0;  // 0: no answer
  double seconds = 0.0;
  std::string body;
};

/// GET `path` from `source` with Connection: close; the status line and the time to the
/// whole answer.
inline ProbeResult Probe(int port, const std::string& path, const std::string& source = "127.0.0.1",
                         std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
  ProbeResult result;
  const auto start = std::chrono::steady_clock::now();
  const int fd = ConnectFrom(source, port);
  if (fd < 0) return result;
  const std::string request =
      "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  if (::send(fd, request.data(), request.size(), MSG_NOSIGNAL) ==
      static_cast<ssize_t>(request.size())) {
    const std::string answer = ReadFor(fd, timeout, 64 * 1024 * 1024);
    if (answer.starts_with("HTTP/1.1 ") && answer.size() >= 12) {
      result.status = std::stoi(answer.substr(9, 3));
      const std::size_t body = answer.find("\r\n\r\n");
      if (body != std::string::npos) result.body = answer.substr(body + 4);
    }
  }
  ::close(fd);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

using sampleline::build_info::kAddressSanitizer;  // tests/address_sanitizer.h

/// A "KEY: N kB" line of /proc/self/status, in bytes (0 if absent).
inline std::size_t StatusBytes(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.starts_with(key + ":")) return std::stoull(line.substr(key.size() + 1)) * 1024;
  }
  return 0;
}

/// Resident set size of this process, bytes (/proc/self/status VmRSS).
inline std::size_t ResidentBytes() { return StatusBytes("VmRSS"); }

/// The peak resident set size of this process since start or ResetPeakResident(), bytes
/// (/proc/self/status VmHWM).
inline std::size_t PeakResidentBytes() { return StatusBytes("VmHWM"); }

/// Sets the peak resident set size to the present one (proc(5): clear_refs, value 5).
inline bool ResetPeakResident() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

/// Raises the soft limit of open files to the hard one (floods open a thousand sockets).
inline std::size_t RaiseFileLimit() {
  rlimit limit{};
  ::getrlimit(RLIMIT_NOFILE, &limit);
  limit.rlim_cur = limit.rlim_max;
  ::setrlimit(RLIMIT_NOFILE, &limit);
  return limit.rlim_cur;
}

}  // namespace sampleline::messaging::dashboard::testing
