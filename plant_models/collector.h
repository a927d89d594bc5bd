#pragma once

// The sample collector (plant.md): it keeps the vezin's sample up to its capacity; what
// does not fit overflows to the reject return (one alarm, the first time).

#include "plant_models/config.h"
#include "plant_models/mass_balance.h"
#include "plant_models/reject_return.h"

namespace sampleline::plant {

class CycleBook;

class Collector {
 public:
  /// Overflows into `rejects`. @throws std::logic_error on a capacity <= 0.
  Collector(const LineConfig& config, CycleBook& book, RejectReturn& rejects);

  /// `kg` of `cycle`'s sample falls into the collector now.
  void Add(int cycle, const PerClass& kg);
  const PerClass& sample_kg() const { return sample_kg_; }
  void AddTo(MassBalance& balance) const;

 private:
  const LineConfig& config_;
  CycleBook& book_;
  RejectReturn& rejects_;
  PerClass sample_kg_;
  bool overflow_alarmed_ = false;
};

}  // namespace sampleline::plant
