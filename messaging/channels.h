#pragma once

// The channel catalogue (messaging/README.md): one message type per channel, every
// channel name starting with a prefix the user sets so that two twins can share a network.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sampleline::messaging {

inline constexpr std::string_view kDefaultChannelPrefix = "SAMPLELINE_";

/// Which message type a channel carries.
enum class MessageKind {
  kPrimaryCut,       // PRIMARY_CUT    primary_cut_t
  kVezinPhase,       // VEZIN_PHASE    vezin_phase_t
  kVezinCut,         // VEZIN_CUT      vezin_cut_t
  kIncrementResult,  // INCREMENT      increment_result_t
  kCycleSummary,     // CYCLE          cycle_summary_t
  kStationState,     // STATE_<NAME>   station_state_t
  kPileProfile,      // PILE_<NAME>    pile_profile_t
  kAlarm,            // ALARM          alarm_t
  kTwinStatus,       // STATUS         twin_status_t
};
inline constexpr int kMessageKindCount = 9;

/// One name per kind, the same everywhere (reports, counters, the dashboard's event types,
/// the Python reader): "primary_cut", "vezin_phase", "vezin_cut", "increment", "cycle",
/// "station_state", "pile_profile", "alarm", "status".
const char* ToString(MessageKind kind);

/// Channel names under one prefix.
class Channels {
 public:
  /// @throws std::invalid_argument if `prefix` has a character other than A-Z, a-z, 0-9,
  /// '_', '-', '.' or '/' (the prefix also goes into a subscription regex).
  explicit Channels(std::string_view prefix = kDefaultChannelPrefix);

  const std::string& prefix() const { return prefix_; }

  std::string PrimaryCut() const { return prefix_ + "PRIMARY_CUT"; }
  std::string VezinPhase() const { return prefix_ + "VEZIN_PHASE"; }
  std::string VezinCut() const { return prefix_ + "VEZIN_CUT"; }
  std::string IncrementResult() const { return prefix_ + "INCREMENT"; }
  std::string CycleSummary() const { return prefix_ + "CYCLE"; }
  std::string Alarm() const { return prefix_ + "ALARM"; }
  std::string TwinStatus() const { return prefix_ + "STATUS"; }
  /// "<prefix>STATE_VEZIN" for station "vezin": the name upper-cased, other characters
  /// than [A-Z0-9_] replaced by '_'.
  std::string StationState(std::string_view station) const;
  /// "<prefix>PILE_SAMPLE_BELT_1" for belt "sample_belt_1".
  std::string PileProfile(std::string_view belt) const;

  /// The message kind a channel of this prefix carries; nullopt for a channel outside the
  /// catalogue (another prefix, or an unknown name under ours).
  std::optional<MessageKind> Classify(std::string_view channel) const;

  /// The station-state and pile-profile channels the shipped line publishes under this
  /// prefix (its four stations, its two belts' piles): a receiver keeps room for them
  /// whatever else arrives, since anyone on the network can invent more (issue 33).
  std::vector<std::string> PlantSampleChannels() const;

  /// POSIX regex (LCM subscription syntax) matching every channel under the prefix.
  std::string AllChannelsRegex() const;

 private:
  std::string prefix_;
};

}  // namespace sampleline::messaging
