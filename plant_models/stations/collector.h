#pragma once

// The sample collector (the study): it keeps the vezin's sample up to its capacity; what
// does not fit overflows to the reject return (one alarm, the first time).
//
// Lab composites. Every collector.change_period_s of plant time (a shift) the lab takes
// the composite away and puts an empty collector in place; the capacity bounds one
// composite, not the run. The change-over is instantaneous and needs no event of its own:
// it is made when the next sample arrives (nothing arrived since the change time, so the
// composite is the same) and, for the record, when the run ends. The line's mass balance
// counts the composites taken away with the sample (MassBalance::sample_kg: everything the
// vezin kept).

#include <optional>
#include <vector>

#include "kernel/sim_time.h"
#include "plant_models/config.h"
#include "plant_models/mass_balance.h"
#include "plant_models/stations/reject_return.h"

namespace sampleline::plant {

class CycleBook;

/// One composite: what the collector held between two change-overs.
struct LabComposite {
  int number = 0;  // 0-based, in the order taken
  double start_s = 0.0;
  double end_s = 0.0;    // the change-over, or the run's end for the last
  PerClass kg;           // its make-up by size class
  PerClass overflow_kg;  // sample of its period that did not fit (went to the rejects)
  int first_cycle = -1;  // the cycles whose sample is in it (-1: none)
  int last_cycle = -1;
  bool taken = true;  // false: still in the collector when the run ended
};

class Collector {
 public:
  /// Overflows into `rejects`. @throws std::logic_error on a capacity <= 0 or a change
  /// period < 0.
  Collector(const LineConfig& config, CycleBook& book, RejectReturn& rejects);

  /// `kg` of `cycle`'s sample falls into the collector now.
  void Add(int cycle, const PerClass& kg);
  /// Everything the vezin kept: the composites taken away and what the collector holds.
  const PerClass& sample_kg() const { return sample_kg_; }
  /// In the collector now.
  const PerClass& held_kg() const { return current_.kg; }
  void AddTo(MassBalance& balance) const;
  /// The composites taken away up to `now` and, last, the one in the collector then.
  std::vector<LabComposite> Composites(kernel::SimTime now) const;

 private:
  /// When composite `number` is taken away (none without change-overs).
  std::optional<kernel::SimTime> ChangeOverEnd(int number) const;
  /// Takes the composite away at every change-over up to `now`.
  void ChangeOverTo(kernel::SimTime now);
  LabComposite Fresh(int number, double start_s) const;

  const LineConfig& config_;
  CycleBook& book_;
  RejectReturn& rejects_;
  PerClass sample_kg_;
  LabComposite current_;
  std::vector<LabComposite> taken_;  // one per change-over: bounded by plant time / period
  bool overflow_alarmed_ = false;
};

}  // namespace sampleline::plant
