#include "messaging/observer_feed.h"

#include <stdexcept>
#include <type_traits>
#include <variant>

namespace sampleline::messaging {
namespace {

std::optional<std::int32_t> CycleOf(const Message& message) {
  return std::visit(
      [](const auto& m) -> std::optional<std::int32_t> {
        if constexpr (requires { m.cycle; }) {
          return m.cycle;
        } else {
          return std::nullopt;
        }
      },
      message);
}

}  // namespace

std::optional<std::string> CycleFieldProblem(const DecodedMessage& m) {
  const std::optional<std::int32_t> cycle = CycleOf(m.message);
  if (!cycle || (*cycle >= 0 && *cycle < kMaxLogCycle)) return std::nullopt;
  const std::string where = m.record >= 0 ? "record " + std::to_string(m.record + 1) + " at byte " +
                                                std::to_string(m.offset) + ", "
                                          : std::string();
  return where + "channel " + m.channel + ": cycle " + std::to_string(*cycle) +
         " out of range (a 0-based index, 0 to " + std::to_string(kMaxLogCycle - 1) + ")";
}

void CheckCycleFields(const std::vector<DecodedMessage>& messages) {
  for (const DecodedMessage& m : messages) {
    if (std::optional<std::string> problem = CycleFieldProblem(m)) {
      throw std::invalid_argument(*problem);
    }
  }
}

void ObserverFeed::FlushCut() {
  if (!pending_cut_) return;
  observer_->OnVezinIncrement(ToEvent(*pending_cut_, nullptr));
  ++stats_.vezin_increments;
  ++stats_.cuts_without_result;
  pending_cut_.reset();
}

void ObserverFeed::Feed(const DecodedMessage& m) {
  if (const auto* result = std::get_if<lcmt::increment_result_t>(&m.message)) {
    if (pending_cut_ && pending_cut_->cycle == result->cycle &&
        pending_cut_->index == result->index) {
      observer_->OnVezinIncrement(ToEvent(*pending_cut_, result));
      ++stats_.vezin_increments;
      pending_cut_.reset();
    } else {
      FlushCut();
      ++stats_.results_without_cut;
    }
    return;
  }
  FlushCut();
  Deliver(m.message);
}

void ObserverFeed::Finish() { FlushCut(); }

void ObserverFeed::Deliver(const Message& message) {
  std::visit(
      [&](const auto& msg) {
        using T = std::decay_t<decltype(msg)>;
        if constexpr (std::is_same_v<T, lcmt::primary_cut_t>) {
          observer_->OnPrimaryCut(ToEvent(msg));
          ++stats_.primary_cuts;
        } else if constexpr (std::is_same_v<T, lcmt::vezin_phase_t>) {
          const kernel::SimTime time = kernel::SimTime::FromMicros(msg.utime);
          ++stats_.vezin_phases;
          switch (msg.phase) {
            case lcmt::vezin_phase_t::PHASE_START:
              observer_->OnVezinStart(time, msg.cycle);
              break;
            case lcmt::vezin_phase_t::PHASE_STOP:
              observer_->OnVezinStop(time, msg.cycle);
              break;
            case lcmt::vezin_phase_t::PHASE_PARK:
              observer_->OnVezinPark(time, msg.cycle, msg.park_angle_rad);
              break;
            default:
              --stats_.vezin_phases;  // an unknown phase from a newer publisher: skip
              break;
          }
        } else if constexpr (std::is_same_v<T, lcmt::vezin_cut_t>) {
          pending_cut_ = msg;
        } else if constexpr (std::is_same_v<T, lcmt::cycle_summary_t>) {
          observer_->OnCycleSummary(ToEvent(msg));
          ++stats_.cycle_summaries;
        } else if constexpr (std::is_same_v<T, lcmt::station_state_t>) {
          observer_->OnStationState(ToEvent(msg));
          ++stats_.station_states;
        } else if constexpr (std::is_same_v<T, lcmt::pile_profile_t>) {
          observer_->OnPileProfile(ToEvent(msg));
          ++stats_.pile_profiles;
        } else if constexpr (std::is_same_v<T, lcmt::alarm_t>) {
          observer_->OnAlarm(ToEvent(msg));
          ++stats_.alarms;
        }
        // twin_status_t: not a line event.
      },
      message);
}

FeedStats FeedToObserver(const std::vector<DecodedMessage>& messages,
                         plant::LineObserver* observer) {
  CheckCycleFields(messages);
  ObserverFeed feed(observer);
  for (const DecodedMessage& m : messages) feed.Feed(m);
  feed.Finish();
  return feed.stats();
}

}  // namespace sampleline::messaging
