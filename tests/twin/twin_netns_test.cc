// Issue #6: inside a private network namespace, the twin (sampleline run) publishes on
// udpm while lcm-logger records; the recording holds every event that the run's
// results.json reports (same counts per channel, same order), and lcm-logplayer replays
// it into a subscriber with the same sequence. The namespace plumbing and the recording
// are messaging's netns_bus_test.sh; the publishing command here is the real twin.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <variant>

#include "messaging/log_file.h"
#include "messaging/replay.h"

namespace {

namespace fs = std::filesystem;
using sampleline::messaging::DecodedMessage;
using sampleline::messaging::MessageKind;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> ReadSequence(const fs::path& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) out.push_back(line.substr(0, line.rfind('\t')));
  return out;
}

TEST(TwinNetns, LcmLoggerRecordsEveryEventTheResultsReport) {
  if (std::system("unshare -n true >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "unshare -n is not permitted here";
  const fs::path work = fs::path(std::getenv("SAMPLELINE_BINARY_DIR")) / "twin_netns_test";
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path repo = std::getenv("SAMPLELINE_SOURCE_DIR");
  // Two cycles of the original plant with station states every second, paced at 40 x
  // real time (about 120 messages per wall second). lcm-logger keeps LCM's default
  // 30-message queue: at the default 10 Hz states and 50 x pace (1200 messages/s) it
  // dropped 26 of 35 000 on this loaded 2-core machine (messaging/README.md); the twin's
  // own log is the complete record at any rate.
  {
    std::ofstream f(work / "scenario.yaml");
    // The rule of thumb relaxed to 0.65 m/s: the plant's vezin meets the stream's outer edge
    // at 0.635 m/s and fails the 0.6 m/s rule (issue 30); the publish command needs exit 0.
    f << "name: cds_original\nstate_sample_period_s: 1\nrules: {max_cutter_speed_cm_per_s: 65}\n";
  }
  const std::string publish =
      "'" SAMPLELINE_TWIN_BIN "' run '" + (work / "scenario.yaml").string() +
      "' --replicates 1 --cycles 2 --realtime 40 --lcm-url \"$SAMPLELINE_LCM_URL\" --out '" +
      (work / "twin").string() + "' && cp '" +
      (work / "twin/cds_original/replicate_1.lcmlog").string() + "' \"$SAMPLELINE_PUBLISHED_LOG\"";
  setenv("SAMPLELINE_NETNS_PUBLISH_CMD", publish.c_str(), 1);
  const std::string command =
      "unshare -n sh -c 'ip link set lo up && ip link set lo multicast on && "
      "ip route add 224.0.0.0/4 dev lo && exec sh " SAMPLELINE_NETNS_SCRIPT " record " +
      work.string() + " " SAMPLELINE_BUS_DRIVER "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << "publisher: " << Slurp(work / "publisher.out")
                                             << "\nlogger: " << Slurp(work / "logger.out");

  std::ifstream rf(work / "twin/cds_original/results.json");
  const nlohmann::json results = nlohmann::json::parse(rf);
  const auto& rep = results["replicates"][0];
  // What results.json reports, in order: per cycle its primary cut, its increments (by
  // index) and its summary; and the alarms.
  std::vector<std::string> reported;
  std::size_t alarms = rep["alarms"].size();
  for (const auto& c : rep["cycles"]) {
    const int cycle = c["cycle"].get<int>();
    if (c.contains("primary_increment")) reported.push_back("cut " + std::to_string(cycle));
    for (const auto& inc : c["vezin_increments"]) {
      reported.push_back("increment " + std::to_string(cycle) + "." +
                         std::to_string(inc["index"].get<int>()));
    }
    if (c["complete"].get<bool>()) reported.push_back("cycle " + std::to_string(cycle));
  }

  // The same, from what lcm-logger recorded on the network.
  const auto recorded = sampleline::messaging::ReadRecordedLog((work / "recorded.lcm").string());
  EXPECT_EQ(recorded.counters.rejected(), 0u);
  EXPECT_EQ(recorded.counters.seq_missing, 0u) << "messages lost between the twin and lcm-logger";
  std::vector<std::string> heard;
  std::size_t heard_alarms = 0;
  for (const DecodedMessage& m : recorded.messages) {
    if (const auto* p = std::get_if<sampleline::messaging::lcmt::primary_cut_t>(&m.message)) {
      heard.push_back("cut " + std::to_string(p->cycle));
    } else if (const auto* i =
                   std::get_if<sampleline::messaging::lcmt::increment_result_t>(&m.message)) {
      heard.push_back("increment " + std::to_string(i->cycle) + "." + std::to_string(i->index));
    } else if (const auto* s =
                   std::get_if<sampleline::messaging::lcmt::cycle_summary_t>(&m.message)) {
      heard.push_back("cycle " + std::to_string(s->cycle));
    } else if (m.kind == MessageKind::kAlarm) {
      ++heard_alarms;
    }
  }
  // 2 cycles of the original plant: 2 cuts, 8 increments each, 2 summaries. With the
  // rigid stream at the transfer (the scenarios' default) the burden discharges in 10.52 s
  // and takes (10.52 + pass) / turn = 7.9 passes (PredictCycle), 8 as the plant does; the
  // measured landing kernel took 18. Whatever the counts, they must be the same.
  EXPECT_EQ(reported.size(), 2u + 16u + 2u);
  EXPECT_EQ(heard, reported);
  EXPECT_EQ(heard_alarms, alarms);

  // The recording is byte for byte what the twin says it published (its own log), and
  // the replay through lcm-logplayer reached the subscriber in the same sequence.
  const auto published = sampleline::messaging::ReadAllRecords((work / "published.lcm").string());
  std::vector<sampleline::messaging::LogRecord> ours;
  for (auto& r : sampleline::messaging::ReadAllRecords((work / "recorded.lcm").string())) {
    if (r.channel.rfind("SAMPLELINE_", 0) == 0) ours.push_back(std::move(r));
  }
  ASSERT_EQ(ours.size(), published.size());
  for (std::size_t k = 0; k < ours.size(); ++k) {
    ASSERT_EQ(ours[k].channel, published[k].channel) << k;
    ASSERT_EQ(ours[k].data, published[k].data) << k;
  }
  EXPECT_EQ(ReadSequence(work / "replayed.txt"), ReadSequence(work / "live.txt"));
  EXPECT_EQ(ReadSequence(work / "live.txt").size(), published.size());
  std::cout << "[ figures  ] " << published.size() << " messages recorded, " << reported.size()
            << " results events matched\n";
}

}  // namespace
