#include "messaging/channels.h"

#include <stdexcept>

#include "plant_models/config.h"

namespace sampleline::messaging {
namespace {

bool IsPrefixChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.' || c == '/';
}

std::string ChannelSuffix(std::string_view name) {
  std::string out;
  out.reserve(name.size());
  for (char c : name) {
    if (c >= 'a' && c <= 'z') {
      out.push_back(static_cast<char>(c - 'a' + 'A'));
    } else if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_') {
      out.push_back(c);
    } else {
      out.push_back('_');
    }
  }
  return out;
}

bool StartsWith(std::string_view s, std::string_view head) {
  return s.size() >= head.size() && s.substr(0, head.size()) == head;
}

}  // namespace

const char* ToString(MessageKind kind) {
  switch (kind) {
    case MessageKind::kPrimaryCut:
      return "primary_cut";
    case MessageKind::kVezinPhase:
      return "vezin_phase";
    case MessageKind::kVezinCut:
      return "vezin_cut";
    case MessageKind::kIncrementResult:
      return "increment";
    case MessageKind::kCycleSummary:
      return "cycle";
    case MessageKind::kStationState:
      return "station_state";
    case MessageKind::kPileProfile:
      return "pile_profile";
    case MessageKind::kAlarm:
      return "alarm";
    case MessageKind::kTwinStatus:
      return "status";
  }
  return "unknown";
}

Channels::Channels(std::string_view prefix) : prefix_(prefix) {
  for (char c : prefix_) {
    if (!IsPrefixChar(c)) {
      throw std::invalid_argument("LCM channel prefix \"" + prefix_ + "\": character '" +
                                  std::string(1, c) +
                                  "' is not allowed (use A-Z, a-z, 0-9, '_', '-', '.', '/')");
    }
  }
}

std::string Channels::StationState(std::string_view station) const {
  return prefix_ + "STATE_" + ChannelSuffix(station);
}

std::string Channels::PileProfile(std::string_view belt) const {
  return prefix_ + "PILE_" + ChannelSuffix(belt);
}

std::optional<MessageKind> Channels::Classify(std::string_view channel) const {
  if (!StartsWith(channel, prefix_)) return std::nullopt;
  const std::string_view rest = channel.substr(prefix_.size());
  if (rest == "PRIMARY_CUT") return MessageKind::kPrimaryCut;
  if (rest == "VEZIN_PHASE") return MessageKind::kVezinPhase;
  if (rest == "VEZIN_CUT") return MessageKind::kVezinCut;
  if (rest == "INCREMENT") return MessageKind::kIncrementResult;
  if (rest == "CYCLE") return MessageKind::kCycleSummary;
  if (rest == "ALARM") return MessageKind::kAlarm;
  if (rest == "STATUS") return MessageKind::kTwinStatus;
  if (StartsWith(rest, "STATE_") && rest.size() > 6) return MessageKind::kStationState;
  if (StartsWith(rest, "PILE_") && rest.size() > 5) return MessageKind::kPileProfile;
  return std::nullopt;
}

std::vector<std::string> Channels::PlantSampleChannels() const {
  const plant::SampleBeltsConfig belts;
  // The stations' names (plant_models/stations: PrimaryCutter::name(), Vezin::name()) and
  // the belts' (config.h); messaging_line_test checks that the real line publishes its
  // samples on these channels only.
  std::vector<std::string> out;
  for (const std::string_view station :
       {std::string_view("primary_cutter"), std::string_view("vezin"),
        std::string_view(belts.belt_1.name), std::string_view(belts.belt_2.name)}) {
    out.push_back(StationState(station));
  }
  out.push_back(PileProfile(belts.belt_1.name));
  out.push_back(PileProfile(belts.belt_2.name));
  return out;
}

std::string Channels::AllChannelsRegex() const {
  std::string regex;
  for (char c : prefix_) {
    if (c == '.') regex += '\\';  // the only regex metacharacter a prefix may hold
    regex += c;
  }
  return regex + ".*";
}

}  // namespace sampleline::messaging
