#include "messaging/publisher.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace sampleline::messaging {
namespace {

const char* StatusStateName(std::int8_t state) {
  switch (state) {
    case lcmt::twin_status_t::STATE_RUNNING:
      return "running";
    case lcmt::twin_status_t::STATE_LAGGING:
      return "lagging";
    case lcmt::twin_status_t::STATE_ENDED:
      return "ended";
    default:
      return "unknown";
  }
}

}  // namespace

BusPublisher::BusPublisher(Bus* bus, LogWriter* log, BusPublisherOptions options)
    : bus_(bus),
      log_(log),
      options_(std::move(options)),
      channels_(options_.channel_prefix),
      piles_(options_.belts) {
  if (!(options_.status_period_s >= 0.0) || !std::isfinite(options_.status_period_s)) {
    throw std::invalid_argument("status period must be a finite number >= 0 s, got " +
                                std::to_string(options_.status_period_s));
  }
  if (options_.max_pile_cells < 1) {
    throw std::invalid_argument("max_pile_cells must be >= 1, got " +
                                std::to_string(options_.max_pile_cells));
  }
  if (!(options_.target_realtime_factor >= 0.0)) {
    throw std::invalid_argument("target real-time factor must be >= 0, got " +
                                std::to_string(options_.target_realtime_factor));
  }
  if (options_.class_sizes_mm.size() > 127 || options_.belts.size() > 127) {
    throw std::invalid_argument("at most 127 classes and 127 belts in a twin status");
  }
  if (options_.replicate < 0 || options_.replicates < 0) {
    throw std::invalid_argument("replicate index and count must be >= 0");
  }
  primary_cut_ = MakeSlot(channels_.PrimaryCut());
  vezin_phase_ = MakeSlot(channels_.VezinPhase());
  vezin_cut_ = MakeSlot(channels_.VezinCut());
  increment_ = MakeSlot(channels_.IncrementResult());
  cycle_ = MakeSlot(channels_.CycleSummary());
  alarm_ = MakeSlot(channels_.Alarm());
  status_ = MakeSlot(channels_.TwinStatus());
}

BusPublisher::Slot BusPublisher::MakeSlot(std::string channel) {
  Slot slot;
  slot.count = &stats_.per_channel[channel];
  slot.channel = std::move(channel);
  return slot;
}

std::int64_t BusPublisher::WallNowUs() const {
  if (options_.wall_clock_us) return options_.wall_clock_us();
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

template <class Message>
void BusPublisher::Send(const Slot& slot, MessageKind kind, Message* message) {
  const std::string& channel = slot.channel;
  message->seq = static_cast<std::int64_t>(stats_.messages);
  EncodeInto(*message, &buffer_);
  if (bus_ != nullptr && !bus_->Publish(channel, buffer_)) ++stats_.bus_failures;
  // Log timestamps are simulated time: lcm-logplayer then replays at the plant's pace and
  // the log of a seeded run is the same file every time (no wall clock in it but the
  // status messages' own fields).
  if (log_ != nullptr) log_->Write(channel, buffer_, message->utime);
  ++stats_.messages;
  stats_.bytes += buffer_.size();
  ++stats_.per_kind[static_cast<std::size_t>(kind)];
  ++*slot.count;
}

BusPublisher::CostTimer::CostTimer(BusPublisher* publisher)
    : publisher_(publisher->options_.time_publishing ? publisher : nullptr) {
  if (publisher_ != nullptr) start_ = std::chrono::steady_clock::now();
}

BusPublisher::CostTimer::~CostTimer() {
  if (publisher_ == nullptr) return;
  publisher_->stats_.publish_wall_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

const BusPublisher::Slot& BusPublisher::CachedSlot(std::unordered_map<std::string, Slot>* cache,
                                                   const std::string& name, bool station) {
  auto it = cache->find(name);
  if (it == cache->end()) {
    it = cache
             ->emplace(name, MakeSlot(station ? channels_.StationState(name)
                                              : channels_.PileProfile(name)))
             .first;
  }
  return it->second;
}

void BusPublisher::OnPrimaryCut(const plant::PrimaryCutEvent& event) {
  const CostTimer cost(this);
  auto message = ToMessage(event);
  Send(primary_cut_, MessageKind::kPrimaryCut, &message);
}

void BusPublisher::OnVezinStart(kernel::SimTime time, int cycle) {
  const CostTimer cost(this);
  auto message = ToVezinPhaseMessage(time, cycle, VezinPhase::kStart);
  Send(vezin_phase_, MessageKind::kVezinPhase, &message);
}

void BusPublisher::OnVezinIncrement(const plant::VezinIncrementEvent& event) {
  const CostTimer cost(this);
  // The cut first, then what it took: a subscriber that pairs them sees the pass whole
  // when the second arrives.
  auto cut = ToVezinCutMessage(event);
  auto result = ToIncrementMessage(event);
  Send(vezin_cut_, MessageKind::kVezinCut, &cut);
  Send(increment_, MessageKind::kIncrementResult, &result);
}

void BusPublisher::OnVezinStop(kernel::SimTime time, int cycle) {
  const CostTimer cost(this);
  auto message = ToVezinPhaseMessage(time, cycle, VezinPhase::kStop);
  Send(vezin_phase_, MessageKind::kVezinPhase, &message);
}

void BusPublisher::OnVezinPark(kernel::SimTime time, int cycle, double angle_rad) {
  const CostTimer cost(this);
  auto message = ToVezinPhaseMessage(time, cycle, VezinPhase::kPark, angle_rad);
  Send(vezin_phase_, MessageKind::kVezinPhase, &message);
}

void BusPublisher::OnCycleSummary(const plant::CycleSummaryEvent& event) {
  const CostTimer cost(this);
  auto message = ToMessage(event);
  Send(cycle_, MessageKind::kCycleSummary, &message);
}

void BusPublisher::OnStationState(const plant::StationStateEvent& event) {
  const CostTimer cost(this);
  auto message = ToMessage(event);
  Send(CachedSlot(&station_slots_, event.station, true), MessageKind::kStationState, &message);
  // A belt's sample moves the burden on it (pile_tracker.h).
  if (std::optional<plant::PileProfileEvent> moved = piles_.OnStationState(event)) {
    SendPile(*moved);
  }
}

void BusPublisher::OnPileProfile(const plant::PileProfileEvent& event) {
  const CostTimer cost(this);
  for (const plant::PileProfileEvent& profile : piles_.OnProfile(event)) SendPile(profile);
}

void BusPublisher::SendPile(const plant::PileProfileEvent& profile) {
  auto message = ToMessage(profile, options_.max_pile_cells);
  Send(CachedSlot(&pile_slots_, profile.belt, false), MessageKind::kPileProfile, &message);
}

void BusPublisher::OnAlarm(const plant::AlarmEvent& event) {
  const CostTimer cost(this);
  auto message = ToMessage(event);
  Send(alarm_, MessageKind::kAlarm, &message);
}

void BusPublisher::Start(kernel::SimTime sim_start) {
  started_ = true;
  sim_start_ = sim_start;
  wall_start_us_ = WallNowUs();
  next_status_ = sim_start;
  if (options_.status_period_s > 0.0) {
    // The first multiple of the period after the start.
    const kernel::SimTime period = kernel::SimTime::FromSecondsRounded(options_.status_period_s);
    if (period > kernel::SimTime::Zero()) {
      const std::int64_t k = sim_start.micros() / period.micros() + 1;
      next_status_ = kernel::SimTime::FromMicros(k * period.micros());
    }
  }
}

void BusPublisher::OnEvent(const kernel::EventRecord& event) {
  if (!started_) Start(event.time);
  ++events_seen_;
  if (options_.status_period_s <= 0.0 || event.time < next_status_) return;
  PublishStatus(event.time, lcmt::twin_status_t::STATE_RUNNING);
  const kernel::SimTime period = kernel::SimTime::FromSecondsRounded(options_.status_period_s);
  if (period <= kernel::SimTime::Zero()) {
    next_status_ = event.time + kernel::Micros(1);
    return;
  }
  // Skip the multiples that passed without an event: one status per event at most.
  const std::int64_t k = event.time.micros() / period.micros() + 1;
  next_status_ = kernel::SimTime::FromMicros(k * period.micros());
}

void BusPublisher::OnLag(kernel::SimTime now, double lag_s) {
  if (lag_s > max_lag_s_) max_lag_s_ = lag_s;
  const std::int64_t wall_us = WallNowUs();
  const double since_s = static_cast<double>(wall_us - last_lag_status_wall_us_) * 1e-6;
  if (lag_status_sent_ && since_s < options_.min_lag_status_interval_s) return;
  lag_status_sent_ = true;
  last_lag_status_wall_us_ = wall_us;
  PublishStatus(now, lcmt::twin_status_t::STATE_LAGGING, lag_s);
}

void BusPublisher::OnRunEnd(const kernel::RunStats& stats) {
  if (stats.max_lag_s > max_lag_s_) max_lag_s_ = stats.max_lag_s;
  // The kernel's count is authoritative at the end (it also covers events before the
  // publisher was attached).
  events_seen_ = stats.events_dispatched;
  PublishStatus(stats.end_time, lcmt::twin_status_t::STATE_ENDED);
  if (log_ != nullptr) log_->Flush();
}

void BusPublisher::PublishStatus(kernel::SimTime now, std::int8_t state, double lag_s) {
  const CostTimer cost(this);
  if (!started_) Start(now);
  const std::int64_t wall_us = WallNowUs();
  lcmt::twin_status_t m{};
  m.utime = now.micros();
  m.wall_utime = wall_us;
  m.sim_elapsed_s = (now - sim_start_).seconds();
  m.wall_elapsed_s = static_cast<double>(wall_us - wall_start_us_) * 1e-6;
  m.realtime_factor = m.wall_elapsed_s > 0.0 ? m.sim_elapsed_s / m.wall_elapsed_s : 0.0;
  m.target_realtime_factor = options_.target_realtime_factor;
  if (lag_s < 0.0) {
    lag_s = 0.0;
    if (options_.target_realtime_factor > 0.0) {
      // Where the wall clock says simulated time should be, minus where it is.
      const double behind_s = m.wall_elapsed_s - m.sim_elapsed_s / options_.target_realtime_factor;
      if (behind_s > 0.0) lag_s = behind_s;
    }
  }
  if (lag_s > max_lag_s_) max_lag_s_ = lag_s;
  m.lag_s = lag_s;
  m.max_lag_s = max_lag_s_;
  m.events_dispatched = static_cast<std::int64_t>(events_seen_);
  m.messages_published = static_cast<std::int64_t>(stats_.messages);
  m.state = state;
  m.state_name = StatusStateName(state);
  m.replicate = options_.replicate;
  m.replicates = options_.replicates;
  m.n_classes = static_cast<std::int8_t>(options_.class_sizes_mm.size());
  m.class_size_mm = options_.class_sizes_mm;
  m.n_belts = static_cast<std::int8_t>(options_.belts.size());
  for (const BeltGeometry& belt : options_.belts) {
    m.belt_name.push_back(belt.name);
    m.belt_length_m.push_back(belt.length_m);
  }
  Send(status_, MessageKind::kTwinStatus, &m);
}

}  // namespace sampleline::messaging
