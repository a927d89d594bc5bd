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
  const auto stats = messaging::ReplayLog(o.log, o.speed, o.lcm_url);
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
  replay->add_option("--lcm-url", o->lcm_url, "Where to publish (default: $LCM_DEFAULT_URL)");
  replay
      ->add_option("--channel-prefix", o->channel_prefix, "Prefix of the recorded twin's channels")
      ->capture_default_str();
  return {replay, [o] { return RunReplay(*o); }};
}

}  // namespace sampleline::twin
