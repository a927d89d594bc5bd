#pragma once

// The reject return (the study): everything the vezin does not keep, and the collector's
// overflow, goes back to the mill feed belt after a fixed transit time.

#include <deque>

#include "kernel/simulator.h"
#include "plant_models/config.h"
#include "plant_models/mass_balance.h"

namespace sampleline::plant {

class CycleBook;

class RejectReturn {
 public:
  /// @throws std::logic_error on a negative transit time (the schema refuses it).
  RejectReturn(const LineConfig& config, const kernel::Simulator& simulator, CycleBook& book);

  /// `kg` of `cycle` enters the return now (booked to the cycle's reject).
  void Add(int cycle, const PerClass& kg);
  /// All of the reject, and what has reached the mill feed belt, at the current time.
  void AddTo(MassBalance& balance) const;

 private:
  struct Batch {
    kernel::SimTime arrival;
    PerClass kg;
  };
  // Moving a batch from the return to the mill feed changes no total, so a balance (const)
  // may do it.
  void Drain() const;

  const LineConfig& config_;
  const kernel::Simulator& sim_;
  CycleBook& book_;
  PerClass reject_kg_;
  // Still on the return system, oldest first (all take the same transit time, so arrival
  // order is push order), and what has reached the mill feed belt.
  mutable std::deque<Batch> in_return_;
  mutable PerClass returned_kg_;
};

}  // namespace sampleline::plant
