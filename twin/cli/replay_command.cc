#include "twin/cli/replay_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "messaging/replay.h"
#include "twin/cli/command_support.h"

namespace sampleline::twin {
namespace {

struct ReplayOptions {
  std::string log;
  double speed = 1.0;
  double max_gap_s = messaging::kDefaultMaxGapS;
  std::string lcm_url = DefaultLcmUrl();
  std::string channel_prefix = "SAMPLELINE_";
};

int RunReplay(const ReplayOptions& o) {
  // Read the log once before sending anything: refuse what is not a recording.
  const auto scan = messaging::ReadRecordedLog(o.log, o.channel_prefix, /*keep_messages=*/false);
  const auto recording = messaging::AssessRecording(scan, o.log, o.channel_prefix);
  if (recording.state == messaging::RecordingState::kNotARecording) {
    throw std::invalid_argument(recording.text);
  }
  messaging::ReplayPacing pacing;
  pacing.max_gap_s = o.max_gap_s;
  std::uint64_t said = 0;
  pacing.on_gap_capped = [&o, &said](double asked_s) {
    // Said as it happens, for the first few: a replay that seems to skip is explained.
    constexpr std::uint64_t kSaidAtMost = 5;
    if (++said <= kSaidAtMost) {
      std::cerr << "replay: the log waits " << asked_s << " s between two records; waiting "
                << o.max_gap_s << " s (--max-gap)"
                << (said == kSaidAtMost ? "; further cuts counted at the end" : "") << "\n";
    }
  };
  const auto stats = messaging::ReplayLog(o.log, o.speed, o.lcm_url, pacing);
  if (stats.gaps_capped > 0) {
    std::cerr << "replay: " << stats.gaps_capped << " wait(s) longer than --max-gap " << o.max_gap_s
              << " s cut to it (the longest " << stats.longest_gap_s << " s)\n";
  }
  std::cout << "replayed " << stats.messages << " message(s) from " << o.log << " ("
            << messaging::DescribeReading(scan) << ")\n";
  if (recording.state == messaging::RecordingState::kIncomplete) {
    std::cout << "recording incomplete: " << recording.text << "\n";
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

Command AddReplayCommand(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  auto* replay = app.add_subcommand("replay", "Republish an LCM log");
  replay->add_option("LOG", o->log, "LCM log file")->required()->check(CLI::ExistingFile);
  replay->add_option("--speed", o->speed, "Replay speed factor (0: as fast as possible)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  replay
      ->add_option("--max-gap", o->max_gap_s,
                   "Longest wait between two messages, s: a longer silence in the log is cut to "
                   "it, said on stderr")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  replay->add_option("--lcm-url", o->lcm_url, "Where to publish (default: $LCM_DEFAULT_URL)");
  replay
      ->add_option("--channel-prefix", o->channel_prefix, "Prefix of the recorded twin's channels")
      ->capture_default_str();
  return {replay, [o] { return RunReplay(*o); }};
}

}  // namespace sampleline::twin
