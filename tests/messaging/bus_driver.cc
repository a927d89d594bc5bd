// A small command-line driver for the bus tests that run in a private network namespace
// (netns_test.cc, netns_bus_test.sh): it is the publishing side (a scripted line run, or
// the 1 kHz station-state load), a listening subscriber, and a probe that waits for
// lcm-logger to be recording.
//
//   messaging_bus_driver publish --url URL --log FILE [--cycles N] [--max-rate HZ]
//                                [--burst N]
//   messaging_bus_driver load --url URL --rate HZ --seconds S [--log FILE]
//   messaging_bus_driver listen --url URL --out FILE --ready FILE
//                               [--until-end] [--expect-from-log LOG] [--timeout-s S]
//   messaging_bus_driver probe --url URL --until-nonempty FILE
//
// Every mode prints "key value" lines on stdout for the test to read.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "kernel/simulator.h"
#include "messaging/decoder.h"
#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"
#include "messaging/publisher.h"
#include "messaging/rate_limited_bus.h"
#include "tests/messaging/test_utilities/fake_run.h"

namespace sampleline::messaging {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int /*signal*/) { g_stop = true; }

struct Args {
  std::string mode;
  std::map<std::string, std::string> values;
  bool Has(const std::string& key) const { return values.count(key) != 0; }
  std::string Get(const std::string& key) const {
    auto it = values.find(key);
    if (it == values.end()) throw std::invalid_argument("missing --" + key);
    return it->second;
  }
  std::string Get(const std::string& key, const std::string& fallback) const {
    return Has(key) ? values.at(key) : fallback;
  }
};

Args Parse(int argc, char** argv) {
  if (argc < 2) throw std::invalid_argument("usage: messaging_bus_driver MODE --key value ...");
  Args args;
  args.mode = argv[1];
  for (int i = 2; i < argc; ++i) {
    std::string key = argv[i];
    if (key.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument " + key);
    key = key.substr(2);
    if (key == "until-end") {
      args.values[key] = "1";
    } else {
      if (i + 1 >= argc) throw std::invalid_argument("--" + key + " needs a value");
      args.values[key] = argv[++i];
    }
  }
  return args;
}

void PrintStats(const PublisherStats& stats) {
  std::cout << "messages " << stats.messages << "\n"
            << "bytes " << stats.bytes << "\n"
            << "bus_failures " << stats.bus_failures << "\n"
            << "publish_wall_s " << stats.publish_wall_s << "\n"
            << "publish_us_per_message "
            << (stats.messages ? 1e6 * stats.publish_wall_s / static_cast<double>(stats.messages)
                               : 0.0)
            << "\n";
  for (const auto& [channel, count] : stats.per_channel) {
    std::cout << "channel " << channel << " " << count << "\n";
  }
}

/// The scripted line run (fake_run.h) driven by the kernel: each scripted line event is a
/// kernel event, so the publisher also sees OnEvent and OnRunEnd as with the real Twin.
int Publish(const Args& args) {
  testing::FakeRunOptions options;
  options.cycles = std::stoi(args.Get("cycles", "2"));
  LcmBus lcm_bus(args.Get("url"));
  // A fast run outpaces lcm-logger (rate_limited_bus.h): 0 turns the limit off.
  const double max_rate_hz = std::stod(args.Get("max-rate", "1000"));
  std::optional<RateLimitedBus> limited;
  if (max_rate_hz > 0.0) limited.emplace(&lcm_bus, max_rate_hz, std::stoi(args.Get("burst", "10")));
  Bus* bus = limited ? static_cast<Bus*>(&*limited) : &lcm_bus;
  LogWriter log(args.Get("log"));
  BusPublisherOptions po;
  po.time_publishing = true;  // for the figures this driver prints
  BusPublisher publisher(bus, &log, po);
  kernel::Simulator simulator(1);
  simulator.AddObserver(&publisher);
  const kernel::EventTypeId type = simulator.RegisterEventType("fake_line.step");
  const auto steps = testing::MakeFakeRun(options);
  for (const auto& step : steps) {
    simulator.Schedule(step.time, type, [&publisher, &step] { step.deliver(&publisher); });
  }
  const kernel::RunStats run = simulator.RunUntil(steps.back().time);
  std::cout << "events " << run.events_dispatched << "\n"
            << "run_wall_s " << run.wall_seconds << "\n"
            << "rate_limit_waited_s " << (limited ? limited->waited_s() : 0.0) << "\n";
  PrintStats(publisher.stats());
  return publisher.stats().bus_failures == 0 ? 0 : 1;
}

/// Station states at `rate` Hz of simulated time, paced to the wall clock.
int Load(const Args& args) {
  const double rate_hz = std::stod(args.Get("rate", "1000"));
  const double seconds = std::stod(args.Get("seconds", "5"));
  if (!(rate_hz > 0.0) || !(seconds > 0.0)) throw std::invalid_argument("rate and seconds > 0");
  LcmBus bus(args.Get("url"));
  std::optional<LogWriter> log;
  if (args.Has("log")) log.emplace(args.Get("log"));
  BusPublisherOptions po;
  po.target_realtime_factor = 1.0;
  po.time_publishing = true;
  BusPublisher publisher(&bus, log ? &*log : nullptr, po);
  kernel::Simulator simulator(1);
  simulator.AddObserver(&publisher);
  const kernel::EventTypeId type = simulator.RegisterEventType("load.station_state");
  const kernel::SimTime period = kernel::SimTime::FromSecondsRounded(1.0 / rate_hz);
  std::uint64_t states = 0;
  std::function<void()> tick = [&] {
    plant::StationStateEvent e;
    e.time = simulator.now();
    e.station = "vezin";
    e.speed = 4.71;  // rad/s: 0.45 m/s at the 0.0955 m cutting radius
    e.position = std::fmod(e.speed * e.time.seconds(), 2.0 * std::numbers::pi);
    e.mode = plant::StationMode::kRunning;
    publisher.OnStationState(e);
    ++states;
    simulator.ScheduleAfter(period, type, tick);
  };
  simulator.Schedule(period, type, tick);
  kernel::RunOptions options;
  options.pacing = kernel::RunOptions::Pacing::kRealTime;
  options.realtime_factor = 1.0;
  const kernel::RunStats run =
      simulator.RunUntil(kernel::SimTime::FromSecondsRounded(seconds), options);
  std::cout << "station_states " << states << "\n"
            << "events " << run.events_dispatched << "\n"
            << "run_wall_s " << run.wall_seconds << "\n"
            << "max_lag_s " << run.max_lag_s << "\n"
            << "lag_reports " << run.lag_reports << "\n";
  PrintStats(publisher.stats());
  return publisher.stats().bus_failures == 0 ? 0 : 1;
}

/// Counts messages of our prefix in a log (what a replay of it must deliver).
std::uint64_t OurMessagesIn(const std::string& path) {
  const Channels channels;
  std::uint64_t n = 0;
  LogReader reader(path);
  while (auto record = reader.Next()) {
    if (record->channel.rfind(channels.prefix(), 0) == 0) ++n;
  }
  return n;
}

int Listen(const Args& args) {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  LcmBus bus(args.Get("url"));
  // A monitoring tool that writes to disk must not lose bursts to LCM's 30-message queue.
  bus.set_queue_capacity(100000);
  std::ofstream out(args.Get("out"));
  const bool until_end = args.Has("until-end");
  const std::uint64_t expect =
      args.Has("expect-from-log") ? OurMessagesIn(args.Get("expect-from-log")) : 0;
  const double timeout_s = std::stod(args.Get("timeout-s", "120"));
  bool ended = false;
  std::int64_t first_recv = 0, last_recv = 0;
  Subscriber subscriber(&bus, kDefaultChannelPrefix, [&](const DecodedMessage& m) {
    out << m.seq << '\t' << m.channel << '\t' << m.utime << '\n';
    if (first_recv == 0) first_recv = m.recv_utime;
    last_recv = m.recv_utime;
    if (const auto* s = std::get_if<lcmt::twin_status_t>(&m.message)) {
      if (s->state == lcmt::twin_status_t::STATE_ENDED) ended = true;
    }
  });
  { std::ofstream(args.Get("ready")) << "ready\n"; }
  const auto start = std::chrono::steady_clock::now();
  bool timed_out = false;
  while (!g_stop) {
    if (until_end && ended) break;
    if (expect > 0 && subscriber.counters().decoded >= expect) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        timeout_s) {
      timed_out = true;
      break;
    }
    bus.Handle(100);
  }
  // Whatever LCM already queued (the tail of a burst) before reporting.
  while (bus.Handle(0) > 0) {
  }
  out.close();
  const DecoderCounters& c = subscriber.counters();
  std::cout << "received " << c.received << "\n"
            << "decoded " << c.decoded << "\n"
            << "rejected " << c.rejected() << "\n"
            << "seq_missing " << c.seq_missing << "\n"
            << "seq_backwards " << c.seq_backwards << "\n"
            << "first_seq " << c.first_seq << "\n"
            << "station_states " << c.per_kind[static_cast<std::size_t>(MessageKind::kStationState)]
            << "\n"
            << "recv_span_s " << static_cast<double>(last_recv - first_recv) * 1e-6 << "\n"
            << "expected " << expect << "\n"
            << "timed_out " << (timed_out ? 1 : 0) << "\n"
            << "report " << subscriber.Report() << "\n";
  return timed_out ? 2 : 0;
}

/// Publishes a probe every 50 ms until lcm-logger has written something: then it is
/// subscribed and recording (it flushes every 100 ms).
int Probe(const Args& args) {
  LcmBus bus(args.Get("url"));
  const std::string file = args.Get("until-nonempty");
  const std::vector<std::uint8_t> payload = {0};
  for (int i = 0; i < 200; ++i) {
    bus.Publish("NETNS_PROBE", payload);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::error_code ec;
    if (std::filesystem::file_size(file, ec) > 0 && !ec) {
      std::cout << "probes " << i + 1 << "\n";
      return 0;
    }
  }
  std::cerr << "lcm-logger never wrote " << file << "\n";
  return 1;
}

}  // namespace
}  // namespace sampleline::messaging

int main(int argc, char** argv) {
  namespace msg = sampleline::messaging;
  try {
    const msg::Args args = msg::Parse(argc, argv);
    if (args.mode == "publish") return msg::Publish(args);
    if (args.mode == "load") return msg::Load(args);
    if (args.mode == "listen") return msg::Listen(args);
    if (args.mode == "probe") return msg::Probe(args);
    std::cerr << "unknown mode " << args.mode << "\n";
    return 64;
  } catch (const std::exception& e) {
    std::cerr << "messaging_bus_driver: " << e.what() << "\n";
    return 1;
  }
}
