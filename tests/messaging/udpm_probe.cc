// The two sides of the udpm receive test (netns_udpm_test.sh), inside a private network
// namespace:
//   udpm_probe listen URL SECONDS OUT   subscribe to everything on URL with LcmBus (our
//       receiver) until PROBE_END arrives or SECONDS pass; write what arrived to OUT
//   udpm_probe publish URL              publish PROBE_SMALL (100 B), PROBE_BIG (200 000 B,
//       fragmented by liblcm's sender) and PROBE_END with LcmBus (liblcm publishes)

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "messaging/lcm_bus.h"

namespace {

using sampleline::messaging::LcmBus;

std::vector<std::uint8_t> Pattern(std::size_t n) {
  std::vector<std::uint8_t> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint8_t>((i * 31 + 7) % 251);
  return out;
}

/// UDP sockets of this process's namespace bound to `port` (/proc/net/udp, hex ports).
int SocketsOnPort(int port) {
  std::ifstream in("/proc/net/udp");
  std::string line;
  std::getline(in, line);  // header
  int n = 0;
  char hex[8];
  std::snprintf(hex, sizeof(hex), ":%04X", port);
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string slot, local;
    fields >> slot >> local;
    if (local.size() >= 5 && local.substr(local.size() - 5) == hex) ++n;
  }
  return n;
}

int Listen(const std::string& url, double seconds, const std::string& out_path) {
  LcmBus bus(url);
  std::ofstream out(out_path);
  bool ended = false;
  bus.Subscribe(".*",
                [&](const std::string& channel, std::span<const std::uint8_t> data, std::int64_t) {
                  const std::vector<std::uint8_t> expected = Pattern(data.size());
                  const bool intact = std::equal(data.begin(), data.end(), expected.begin());
                  out << "message " << channel << " " << data.size() << " "
                      << (intact ? "intact" : "changed") << "\n";
                  ended = ended || channel == "PROBE_END";
                });
  // liblcm publishes on this bus but must never have bound a receive socket: only ours.
  out << "sockets_on_port " << SocketsOnPort(7667) << "\n";
  out << "ready 1\n" << std::flush;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!ended && std::chrono::steady_clock::now() < deadline) bus.Handle(100);
  const auto* counters = bus.udpm_counters();
  if (counters != nullptr) {
    out << "bad_fragments " << counters->bad_fragments << "\n";
    out << "dropped " << counters->dropped() << "\n";
    out << "datagrams " << counters->datagrams << "\n";
  }
  out << "ended " << (ended ? 1 : 0) << "\n";
  return ended ? 0 : 1;
}

int Publish(const std::string& url) {
  LcmBus bus(url);
  bool ok = bus.Publish("PROBE_SMALL", Pattern(100));
  ok = bus.Publish("PROBE_BIG", Pattern(200000)) && ok;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ok = bus.Publish("PROBE_END", Pattern(1)) && ok;
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 4 && args[0] == "listen")
      return Listen(args[1], std::stod(args[2]), args[3]);
    if (args.size() == 2 && args[0] == "publish") return Publish(args[1]);
  } catch (const std::exception& e) {
    std::cerr << "udpm_probe: " << e.what() << "\n";
    return 3;
  }
  std::cerr << "usage: udpm_probe listen URL SECONDS OUT | publish URL\n";
  return 2;
}
