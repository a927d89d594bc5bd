// The two sides of the udpm receive test (netns_udpm_test.sh), inside a private network
// namespace:
//   udpm_probe listen URL SECONDS OUT   subscribe to everything on URL with LcmBus (our
//       receiver) until PROBE_END arrives or SECONDS pass; write what arrived to OUT
//   udpm_probe publish URL              publish PROBE_SMALL (100 B), PROBE_BIG (200 000 B,
//       fragmented by liblcm's sender) and PROBE_END with LcmBus (liblcm publishes)
//   udpm_probe forge GROUP PORT COUNT SEQ   send COUNT station states with sequence number
//       SEQ on invented channels SAMPLELINE_STATE_FORGED_<i>, from a socket of its own
//       (another sender than any twin): issue 33's channel-table attack

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "messaging/codec.h"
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

// LCM's short message: "LC02", a transport sequence number, the channel, NUL, the payload.
std::vector<std::uint8_t> ShortDatagram(const std::string& channel,
                                        const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out = {0x4C, 0x43, 0x30, 0x32, 0, 0, 0, 0};
  out.insert(out.end(), channel.begin(), channel.end());
  out.push_back(0);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

int Forge(const std::string& group, int port, int count, std::int64_t seq) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return 1;
  const unsigned char ttl = 0;
  ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl));
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  ::inet_pton(AF_INET, group.c_str(), &to.sin_addr);
  std::vector<std::uint8_t> payload;
  int sent = 0;
  for (int i = 0; i < count; ++i) {
    sampleline::messaging::lcmt::station_state_t m{};
    m.seq = seq;
    m.station = "forged_" + std::to_string(i);
    m.mode_name = "running";
    sampleline::messaging::EncodeInto(m, &payload);
    const std::vector<std::uint8_t> d =
        ShortDatagram("SAMPLELINE_STATE_FORGED_" + std::to_string(i), payload);
    if (::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof(to)) ==
        static_cast<ssize_t>(d.size())) {
      ++sent;
    }
    // Paced, so that the receiver's socket buffer keeps every one.
    if (i % 50 == 49) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::close(fd);
  std::cout << "forged " << sent << "\n";
  return sent == count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 4 && args[0] == "listen")
      return Listen(args[1], std::stod(args[2]), args[3]);
    if (args.size() == 2 && args[0] == "publish") return Publish(args[1]);
    if (args.size() == 5 && args[0] == "forge") {
      return Forge(args[1], std::stoi(args[2]), std::stoi(args[3]), std::stoll(args[4]));
    }
  } catch (const std::exception& e) {
    std::cerr << "udpm_probe: " << e.what() << "\n";
    return 3;
  }
  std::cerr << "usage: udpm_probe listen URL SECONDS OUT | publish URL | forge GROUP PORT COUNT "
               "SEQ\n";
  return 2;
}
