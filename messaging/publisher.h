#pragma once

// Turns the line's events and the kernel's run progress into LCM messages, in event order,
// on a bus and into the run's LCM log.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "kernel/simulator.h"
#include "messaging/bus.h"
#include "messaging/channels.h"
#include "messaging/codec.h"
#include "messaging/log_file.h"
#include "messaging/pile_tracker.h"
#include "plant_models/line_events.h"

namespace sampleline::messaging {

struct BusPublisherOptions {
  std::string channel_prefix = std::string(kDefaultChannelPrefix);
  /// A twin-status message every this many simulated seconds (on the first kernel event
  /// at or after each multiple); 0: only on lag and at the end of the run.
  double status_period_s = 1.0;
  /// Pile profiles are merged to at most this many cells (messages stay < ~2 kB).
  int max_pile_cells = 40;
  /// The run's pacing target (simulated s per wall s), for the status' lag; 0: fast mode.
  double target_realtime_factor = 0.0;
  /// Lag reports from the kernel become a status message at most this often (wall s), so
  /// that a run that falls behind does not flood the bus with status messages.
  double min_lag_status_interval_s = 0.1;
  /// Times every publishing call into PublisherStats::publish_wall_s. Off by default: the
  /// two clock reads are ~20 % of a station-state publish (perf); measure the cost of
  /// publishing with messaging_bench or a run with and without the publisher instead.
  bool time_publishing = false;
  /// Wall clock in microseconds since the Unix epoch; empty: std::chrono::system_clock.
  /// Tests inject a fake clock.
  std::function<std::int64_t()> wall_clock_us;
  /// What the twin status tells a reader of the run (twin_status_t): the replicate
  /// (0-based index) and the replicates of the job (0: not told), each class's nominal
  /// size in mm, the belts in the order the material flows. With belts, pile profiles are
  /// also published as the belts carry the burdens on and empty (pile_tracker.h).
  int replicate = 0;
  int replicates = 0;
  std::vector<double> class_sizes_mm;
  std::vector<BeltGeometry> belts;
};

/// What the publisher sent, for the run's results and the cost figure of issue #6.
struct PublisherStats {
  std::uint64_t messages = 0;      // sent (bus and log), also the next sequence number
  std::uint64_t bytes = 0;         // payload bytes
  std::uint64_t bus_failures = 0;  // messages the transport refused (still logged)
  std::array<std::uint64_t, kMessageKindCount> per_kind{};
  std::map<std::string, std::uint64_t> per_channel;
  /// With BusPublisherOptions::time_publishing: wall time spent converting, encoding,
  /// publishing and logging, s (a steady-clock pair around every publishing call). 0
  /// otherwise.
  double publish_wall_s = 0.0;
};

/// The twin's publisher. Attach it to the line (LineObserver) and to the simulator
/// (SimulatorObserver); every callback publishes at once, so messages leave in the order
/// the events happened, numbered by `seq` from 0 across all channels.
///
/// Channels (Channels): PRIMARY_CUT, VEZIN_PHASE, VEZIN_CUT then INCREMENT for each vezin
/// pass, CYCLE, STATE_<station>, PILE_<belt>, ALARM, STATUS. See messaging/README.md.
///
/// Either `bus` or `log` may be null (log only; bus only). Both must outlive the publisher.
/// Not thread-safe: call from the simulation thread.
class BusPublisher : public plant::LineObserver, public kernel::SimulatorObserver {
 public:
  /// @throws std::invalid_argument on a bad prefix, a negative period or max_pile_cells < 1.
  BusPublisher(Bus* bus, LogWriter* log, BusPublisherOptions options = {});

  // plant::LineObserver
  void OnPrimaryCut(const plant::PrimaryCutEvent& event) override;
  void OnVezinStart(kernel::SimTime time, int cycle) override;
  void OnVezinIncrement(const plant::VezinIncrementEvent& event) override;
  void OnVezinStop(kernel::SimTime time, int cycle) override;
  void OnVezinPark(kernel::SimTime time, int cycle, double angle_rad) override;
  void OnCycleSummary(const plant::CycleSummaryEvent& event) override;
  void OnStationState(const plant::StationStateEvent& event) override;
  void OnPileProfile(const plant::PileProfileEvent& event) override;
  void OnAlarm(const plant::AlarmEvent& event) override;

  // kernel::SimulatorObserver
  void OnEvent(const kernel::EventRecord& event) override;
  void OnLag(kernel::SimTime now, double lag_s) override;
  void OnRunEnd(const kernel::RunStats& stats) override;

  /// Sets the origin of the status' elapsed times (else: the first kernel event seen).
  void Start(kernel::SimTime sim_start);
  /// Publishes a twin status now. `lag_s` < 0: computed from the clocks.
  void PublishStatus(kernel::SimTime now, std::int8_t state, double lag_s = -1.0);

  const PublisherStats& stats() const { return stats_; }
  const Channels& channels() const { return channels_; }

 private:
  /// Adds the wall time of one publishing call to PublisherStats::publish_wall_s.
  class CostTimer {
   public:
    explicit CostTimer(BusPublisher* publisher);  // no-op unless time_publishing
    ~CostTimer();
    CostTimer(const CostTimer&) = delete;
    CostTimer& operator=(const CostTimer&) = delete;

   private:
    BusPublisher* publisher_;  // null: not timing
    std::chrono::steady_clock::time_point start_;
  };

  /// A channel and its counter in stats_.per_channel (map nodes never move).
  struct Slot {
    std::string channel;
    std::uint64_t* count = nullptr;
  };
  Slot MakeSlot(std::string channel);
  template <class Message>
  void Send(const Slot& slot, MessageKind kind, Message* message);
  void SendPile(const plant::PileProfileEvent& profile);
  const Slot& CachedSlot(std::unordered_map<std::string, Slot>* cache, const std::string& name,
                         bool station);
  std::int64_t WallNowUs() const;

  Bus* bus_;
  LogWriter* log_;
  BusPublisherOptions options_;
  Channels channels_;
  PublisherStats stats_;
  PileTracker piles_;
  // Channel names built once (publishing a station state must not build them again).
  Slot primary_cut_, vezin_phase_, vezin_cut_, increment_, cycle_, alarm_, status_;
  std::unordered_map<std::string, Slot> station_slots_, pile_slots_;
  std::vector<std::uint8_t> buffer_;

  bool started_ = false;
  kernel::SimTime sim_start_;
  std::int64_t wall_start_us_ = 0;
  kernel::SimTime next_status_;
  std::uint64_t events_seen_ = 0;
  double max_lag_s_ = 0.0;
  std::int64_t last_lag_status_wall_us_ = 0;
  bool lag_status_sent_ = false;
};

}  // namespace sampleline::messaging
