// Multicast LCM (udpm) inside a private network namespace (docs/platform-notes.md: no test sends
// a packet anywhere but loopback). Skipped only if a namespace cannot be created.
//
// RecordAndReplay: the publishing command (a scripted run; SAMPLELINE_NETNS_PUBLISH_CMD
// for a real twin run) publishes while lcm-logger records; the recording must hold every
// message the publisher logged as published, same bytes, same order, same counts per
// channel, and lcm-logplayer must replay it into a subscriber in that order.
// Load: station states at 1 kHz, paced to the wall clock for 5 s, all arrive.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "messaging/channels.h"
#include "messaging/log_file.h"
#include "messaging/replay.h"

namespace sampleline::messaging {
namespace {

namespace fs = std::filesystem;

bool CanUnshare(std::string* why) {
  if (std::system("unshare -n true >/dev/null 2>&1") != 0) {
    *why =
        "cannot create a private network namespace (`unshare -n` failed: needs root or "
        "CAP_SYS_ADMIN); udpm is only tested inside one (docs/platform-notes.md)";
    return false;
  }
  return true;
}

fs::path WorkDir(const std::string& name) {
  const char* binary_dir = std::getenv("SAMPLELINE_BINARY_DIR");
  fs::path dir =
      fs::path(binary_dir ? binary_dir : fs::temp_directory_path().string()) / "netns_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Runs a script in a new network namespace with multicast routed on loopback.
int RunInNamespace(const std::string& script_args,
                   const std::string& script = SAMPLELINE_NETNS_SCRIPT) {
  const std::string command =
      "unshare -n sh -c 'ip link set lo up && ip link set lo multicast on && "
      "ip route add 224.0.0.0/4 dev lo && exec sh " +
      script + " " + script_args + "'";
  return std::system(command.c_str());
}

std::map<std::string, std::string> ReadSummary(const fs::path& path) {
  std::map<std::string, std::string> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    if (space == std::string::npos) continue;
    const std::string key = line.substr(0, space);
    if (key == "channel") continue;  // per-channel lines: several, read apart
    out[key] = line.substr(space + 1);
  }
  return out;
}

double Number(const std::map<std::string, std::string>& summary, const std::string& key) {
  auto it = summary.find(key);
  if (it == summary.end()) {
    ADD_FAILURE() << "no " << key << " in summary";
    return -1.0;
  }
  return std::stod(it->second);
}

/// "seq\tchannel" per message, as the driver's listener writes them (utime dropped).
std::vector<std::string> ReadSequence(const fs::path& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) out.push_back(line.substr(0, line.rfind('\t')));
  return out;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(NetnsTest, RecordWithLcmLoggerAndReplayWithLcmLogplayer) {
  std::string why;
  if (!CanUnshare(&why)) GTEST_SKIP() << why;
  ASSERT_EQ(std::system("command -v lcm-logger lcm-logplayer >/dev/null"), 0)
      << "lcm-logger and lcm-logplayer (liblcm-bin) are needed";
  const fs::path work = WorkDir("record");
  const int status = RunInNamespace("record " + work.string() + " " SAMPLELINE_BUS_DRIVER);
  ASSERT_EQ(status, 0) << "script failed; publisher: " << Slurp(work / "publisher.out")
                       << "\nlive: " << Slurp(work / "live.summary")
                       << "\nlogger: " << Slurp(work / "logger.out");

  // What the publisher says it sent (its own log) against what lcm-logger heard.
  const Channels channels;
  const std::vector<LogRecord> published = ReadAllRecords((work / "published.lcm").string());
  std::vector<LogRecord> recorded;
  for (LogRecord& r : ReadAllRecords((work / "recorded.lcm").string())) {
    if (r.channel.rfind(channels.prefix(), 0) == 0) recorded.push_back(std::move(r));
  }
  // The scripted run: 73 line messages (fake_run.h ExpectedCounts) plus twin statuses;
  // a real run has its own count. Anything is fine as long as it is all there.
  ASSERT_GT(published.size(), 73u - 1);
  ASSERT_EQ(recorded.size(), published.size());
  std::map<std::string, int> per_channel_published, per_channel_recorded;
  for (std::size_t i = 0; i < published.size(); ++i) {
    EXPECT_EQ(recorded[i].channel, published[i].channel) << "event " << i;
    EXPECT_EQ(recorded[i].data, published[i].data) << "event " << i;
    ++per_channel_published[published[i].channel];
    ++per_channel_recorded[recorded[i].channel];
  }
  EXPECT_EQ(per_channel_recorded, per_channel_published);

  // The published log decodes completely, numbered 0..N-1: the reference sequence.
  const RecordedLog reference = ReadRecordedLog((work / "published.lcm").string());
  EXPECT_EQ(reference.counters.rejected(), 0u);
  EXPECT_EQ(reference.counters.seq_missing, 0u);
  std::vector<std::string> expected;
  for (const DecodedMessage& m : reference.messages) {
    expected.push_back(std::to_string(m.seq) + "\t" + m.channel);
  }

  // The live subscriber and the replay through lcm-logplayer both saw exactly that.
  EXPECT_EQ(ReadSequence(work / "live.txt"), expected);
  EXPECT_EQ(ReadSequence(work / "replayed.txt"), expected);
  // And lcm-logplayer replays the publisher's own log (LogWriter's format) the same way.
  EXPECT_EQ(ReadSequence(work / "own_replayed.txt"), expected);
  for (const char* name : {"live.summary", "replayed.summary", "own_replayed.summary"}) {
    const auto summary = ReadSummary(work / name);
    EXPECT_EQ(Number(summary, "rejected"), 0.0) << name;
    EXPECT_EQ(Number(summary, "seq_missing"), 0.0) << name;
    EXPECT_EQ(Number(summary, "timed_out"), 0.0) << name;
    EXPECT_EQ(Number(summary, "decoded"), static_cast<double>(expected.size())) << name;
  }
  std::cout << "[ figures  ] recorded " << recorded.size() << " messages on "
            << per_channel_recorded.size() << " channels\n";
}

TEST(NetnsTest, StationStatesAt1kHzPacedForFiveSecondsAreAllReceived) {
  std::string why;
  if (!CanUnshare(&why)) GTEST_SKIP() << why;
  constexpr int kRateHz = 1000;
  constexpr int kSeconds = 5;
  const fs::path work = WorkDir("load");
  const int status = RunInNamespace("load " + work.string() + " " SAMPLELINE_BUS_DRIVER " " +
                                    std::to_string(kRateHz) + " " + std::to_string(kSeconds));
  ASSERT_EQ(status, 0) << Slurp(work / "load_publisher.out") << Slurp(work / "load.summary");
  const auto publisher = ReadSummary(work / "load_publisher.out");
  const auto listener = ReadSummary(work / "load.summary");

  // One state every 1 ms from 1 ms to 5 s inclusive (events at the end time are
  // dispatched): 5000.
  EXPECT_EQ(Number(publisher, "station_states"), kRateHz * kSeconds);
  EXPECT_EQ(Number(listener, "station_states"), kRateHz * kSeconds);
  // No loss: everything published arrived (states and statuses), numbered without gaps.
  EXPECT_EQ(Number(listener, "decoded"), Number(publisher, "messages"));
  EXPECT_EQ(Number(listener, "seq_missing"), 0.0);
  EXPECT_EQ(Number(listener, "first_seq"), 0.0);
  EXPECT_EQ(Number(listener, "rejected"), 0.0);
  // Paced: the states arrive over about 5 s of wall time (1 ms .. 5 s = 4.999 s); a
  // run that ignored pacing would deliver them in a few ms.
  EXPECT_GT(Number(listener, "recv_span_s"), 0.9 * kSeconds);
  std::cout << "[ figures  ] load: " << Number(listener, "station_states") << " states, "
            << Number(listener, "decoded") << " messages received of "
            << Number(publisher, "messages") << " published; run wall "
            << Number(publisher, "run_wall_s") << " s, max lag " << Number(publisher, "max_lag_s")
            << " s, lag reports " << Number(publisher, "lag_reports") << ", publish cost "
            << Number(publisher, "publish_us_per_message") << " us/message on udpm\n";
}

TEST(NetnsTest, HostileDatagramsThenLiblcmTrafficReachOurReceiverIntact) {
  // issue #17 item 1: two datagrams crashed liblcm's receive thread (the dashboard's).
  // Our receiver drops them (and 2000 random ones), stays up, and still receives what
  // liblcm's sender publishes: a short message and a 200 000-byte one in fragments.
  std::string why;
  if (!CanUnshare(&why)) GTEST_SKIP() << why;
  ASSERT_EQ(std::system("command -v python3 >/dev/null"), 0) << "python3 sends the datagrams";
  const fs::path work = WorkDir("udpm_hostile");
  const int status =
      RunInNamespace(SAMPLELINE_UDPM_PROBE " " + work.string(), SAMPLELINE_NETNS_UDPM_SCRIPT);
  const std::string listened = Slurp(work / "listen.txt");
  ASSERT_EQ(status, 0) << listened;
  const auto summary = ReadSummary(work / "listen.txt");
  EXPECT_EQ(Number(summary, "listener_exit"), 0.0) << listened;
  EXPECT_EQ(Number(summary, "ended"), 1.0) << listened;
  // Only our socket is bound to the port: liblcm (which publishes on the same bus) never
  // set up its receive side.
  EXPECT_EQ(Number(summary, "sockets_on_port"), 1.0) << listened;
  // The reproducer's second fragment is refused by the 64-bit bounds check.
  EXPECT_GE(Number(summary, "bad_fragments"), 1.0) << listened;
  EXPECT_GE(Number(summary, "datagrams"), 2002.0) << listened;
  EXPECT_NE(listened.find("message PROBE_SMALL 100 intact"), std::string::npos) << listened;
  EXPECT_NE(listened.find("message PROBE_BIG 200000 intact"), std::string::npos) << listened;
  std::cout << "[ figures  ] udpm: " << Number(summary, "datagrams") << " datagrams, "
            << Number(summary, "dropped") << " dropped\n";
}

}  // namespace
}  // namespace sampleline::messaging
