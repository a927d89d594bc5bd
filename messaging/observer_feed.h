#pragma once

// Recorded messages played into a plant::LineObserver as the line would have reported
// them (the inverse of BusPublisher), one at a time, so that a log is never held whole
// (check-timing --log streams it: issue 33).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "messaging/decoder.h"
#include "plant_models/checks/checks.h"
#include "plant_models/line_events.h"

namespace sampleline::messaging {

/// Cycle indices a log may carry (0-based); a larger one is a corrupt field, refused
/// before anything is sized by it (issue #17). The timeline recorder's own bound.
inline constexpr int kMaxLogCycle = plant::TimelineRecorder::kMaxCycles;

/// What is wrong with the message's cycle field (record, byte offset, channel and value),
/// or nullopt if it has none or it is in [0, kMaxLogCycle).
std::optional<std::string> CycleFieldProblem(const DecodedMessage& message);

/// @throws std::invalid_argument with CycleFieldProblem of the first message that has one.
void CheckCycleFields(const std::vector<DecodedMessage>& messages);

struct FeedStats {
  std::uint64_t primary_cuts = 0;
  std::uint64_t vezin_phases = 0;
  std::uint64_t vezin_increments = 0;     // delivered passes
  std::uint64_t cuts_without_result = 0;  // vezin_cut_t with no increment_result_t after it
  std::uint64_t results_without_cut = 0;  // increment_result_t with no cut before (dropped)
  std::uint64_t cycle_summaries = 0;
  std::uint64_t station_states = 0;
  std::uint64_t pile_profiles = 0;
  std::uint64_t alarms = 0;
};

/// A vezin_cut_t is delivered with the increment_result_t of the same cycle and index that
/// follows it, or alone (empty masses) if none does: plant instrumentation may publish cut
/// times only. So one cut is held until the next message (or Finish).
class ObserverFeed {
 public:
  /// `observer` must outlive this.
  explicit ObserverFeed(plant::LineObserver* observer) : observer_(observer) {}

  /// The caller checks the cycle field first (CycleFieldProblem).
  void Feed(const DecodedMessage& message);
  /// Delivers a held cut. Call once after the last message.
  void Finish();
  const FeedStats& stats() const { return stats_; }

 private:
  void FlushCut();
  void Deliver(const Message& message);

  plant::LineObserver* observer_;
  std::optional<lcmt::vezin_cut_t> pending_cut_;
  FeedStats stats_;
};

/// Every message through an ObserverFeed, in the given order.
/// @throws std::invalid_argument on a cycle field out of range (CheckCycleFields), before
/// any message is delivered.
FeedStats FeedToObserver(const std::vector<DecodedMessage>& messages,
                         plant::LineObserver* observer);

}  // namespace sampleline::messaging
