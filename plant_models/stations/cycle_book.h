#pragma once

// The line's cycle book: one record per cycle that the stations fill in as the cycle
// passes them, the alarms, and the observers they report to. A cycle is complete when
// its burden has left belt 2, the vezin has parked and the vezin feed is resolved past
// the burden's tail; it is then summarised (checks, OnCycleSummary).
//
// Retired cycles. Once a cycle and the next one are complete (its timing checks need the
// next cut's time), the book retires it: hands the record and its timing checks to the
// cycle sink, in cycle order, and keeps nothing of it. Without a sink the book keeps
// every retired cycle itself (short runs and tests); with one, the book holds only the
// cycles still in the line, so a long run's memory does not grow with its cycles.

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kernel/simulator.h"
#include "plant_models/checks/checks.h"
#include "plant_models/config.h"
#include "plant_models/extraction.h"
#include "plant_models/line_events.h"
#include "plant_models/stations/vezin_feed.h"

namespace sampleline::plant {

struct IncrementRecord {
  VezinIncrementEvent event;
  /// Extraction against the cycle's lot (the primary increment): segregation shows here.
  Extraction extraction;
  /// Extraction against what fell during the pass: the cutter's own bias.
  Extraction pass_extraction;
  /// Particles of each class the pass's sample is expected to hold (expected_counts.h).
  PerClass expected_count;
  std::string model;
};

struct CycleRecord {
  int cycle = 0;
  bool cut = false;  // the primary cut happened
  PrimaryCutEvent primary;
  std::optional<double> full_speed_s;  // primary reached full speed
  std::optional<double> braking_s;     // primary began braking
  std::optional<double> vezin_start_s, vezin_stop_s, vezin_park_s, park_angle_rad;
  std::optional<double> pile_head_s, pile_tail_s;
  int passes = 0;  // turns through the stream, with or without material
  /// The burden's total flow into the vezin feed: its peak and its total variation
  /// (sum of |jumps|, from 0 back to 0), which bound how far a periodic cutter's kept
  /// fraction can stray from A / (2 pi r) (docs/plant_model.md).
  double feed_peak_kg_per_s = 0.0;
  double feed_variation_kg_per_s = 0.0;
  std::vector<IncrementRecord> increments;
  PerClass lot_kg;
  PerClass sample_kg;
  PerClass reject_kg;
  PerClass lost_kg;           // reached the vezin while it stood (part of reject)
  PerClass parked_sample_kg;  // fell into a cutter parked in the stream (part of sample)
  PerClass overflow_kg;       // collector overflow (part of reject)
  /// Held by the pass model when an earlier cycle ended and released into this cycle's
  /// sample and reject (an input besides the lot); held when this cycle ended and carried
  /// over to the next (an output besides sample and reject). Per class, exactly:
  /// lot + carried_in = sample + reject + carried_out once the cycle is complete.
  PerClass carried_in_kg;
  PerClass carried_out_kg;
  /// Particles of each class the composite is expected to hold: the sum over its increments.
  PerClass expected_count;
  Extraction extraction;
  std::vector<CheckResult> checks;
  bool complete = false;   // summarised (OnCycleSummary sent)
  bool cut_short = false;  // summarised when the run ended, before it had finished

  CycleTimeline Timeline() const;
};

/// Takes each retired cycle: the complete record and its timing checks (CheckTiming's
/// for this cycle, against the next cycle's actual cut), in cycle order.
class CycleSink {
 public:
  virtual ~CycleSink() = default;
  virtual void OnCycleRetired(CycleRecord record, std::vector<CheckResult> timing_checks) = 0;
};

class CycleBook {
 public:
  /// `feed` tells how far the vezin feed is resolved. @throws std::invalid_argument on a
  /// vezin configuration the timing checks cannot use.
  CycleBook(const LineConfig& config, kernel::Simulator& simulator, const VezinFeed& feed);

  // ---- Reporting ----
  void AddObserver(LineObserver* observer) { observers_.push_back(observer); }
  bool observed() const { return !observers_.empty(); }
  template <class F>
  void Notify(F&& f) const {
    for (LineObserver* o : observers_) f(*o);
  }
  void Alarm(const std::string& rule, Severity severity, const std::string& text,
             std::vector<std::pair<std::string, double>> figures = {});
  const std::vector<AlarmEvent>& alarms() const { return alarms_; }
  kernel::SimTime now() const { return sim_.now(); }

  // ---- Records ----
  int size() const { return cycles_; }
  /// The record of a cycle still in the line. @throws std::logic_error for a retired
  /// cycle (nothing may change a cycle once it is retired) or one out of range.
  CycleRecord& at(int cycle);
  bool retired(int cycle) const { return cycle < first_live_; }
  bool complete(int cycle) const;
  const TimingGeometry& timing() const { return timing_; }

  /// Where retired cycles go (null: kept by the book). Set before the run.
  void set_sink(CycleSink* sink) { sink_ = sink; }
  /// Without a sink: the retired cycles and their timing checks (in cycle order), moved
  /// out of the book.
  std::vector<CycleRecord> TakeKeptRecords() { return std::move(kept_records_); }
  std::vector<CheckResult> TakeKeptTimingChecks() { return std::move(kept_timing_); }

  // ---- Completion ----
  /// The cycle's burden has left the line (or there was none).
  void MarkBurdenGone(int cycle) { burden_gone_.at(static_cast<std::size_t>(cycle)) = true; }
  /// The vezin has finished with the cycle (parked, or restarted for the next one).
  void MarkVezinDone(int cycle) { vezin_done_.at(static_cast<std::size_t>(cycle)) = true; }
  bool vezin_done(int cycle) const { return vezin_done_.at(static_cast<std::size_t>(cycle)); }
  /// Summarises the cycle if it is complete (or with `force`, as it stands).
  void TryComplete(int cycle, bool force = false);
  bool AllComplete() const { return completed_ == cycles_; }
  /// When set, the simulator is asked to stop once every cycle is complete.
  void set_stop_when_done(bool stop) { stop_when_done_ = stop; }

 private:
  const LineConfig& config_;
  kernel::Simulator& sim_;
  const VezinFeed& feed_;
  TimingGeometry timing_;
  std::vector<LineObserver*> observers_;
  int cycles_ = 0;
  std::size_t classes_ = 0;
  // Cycles [first_live_, first_live_ + live_.size()) in the line, created as first used.
  std::deque<CycleRecord> live_;
  int first_live_ = 0;
  int completed_ = 0;
  std::vector<bool> burden_gone_, vezin_done_;  // one bit per cycle
  CycleSink* sink_ = nullptr;
  std::vector<CycleRecord> kept_records_;  // retired, without a sink
  std::vector<CheckResult> kept_timing_;
  void Retire();
  std::vector<AlarmEvent> alarms_;
  bool stop_when_done_ = false;
};

}  // namespace sampleline::plant
