#include "plant_models/stations/reject_return.h"

#include <stdexcept>

#include "plant_models/extraction.h"
#include "plant_models/per_class.h"
#include "plant_models/stations/cycle_book.h"

namespace sampleline::plant {

RejectReturn::RejectReturn(const LineConfig& config, const kernel::Simulator& simulator,
                           CycleBook& book)
    : config_(config),
      sim_(simulator),
      book_(book),
      reject_kg_(Zeros(config.material.classes.size())),
      returned_kg_(Zeros(config.material.classes.size())) {
  if (!(config.reject_return.transit_s >= 0.0)) {
    throw std::logic_error("reject return: transit must be >= 0");
  }
}

void RejectReturn::Drain() const {
  while (!in_return_.empty() && in_return_.front().arrival <= sim_.now()) {
    plant::AddTo(returned_kg_, in_return_.front().kg);
    in_return_.pop_front();
  }
}

void RejectReturn::Add(int cycle, const PerClass& kg) {
  if (Sum(kg) == 0.0) return;
  plant::AddTo(reject_kg_, kg);
  plant::AddTo(book_.at(cycle).reject_kg, kg);
  Drain();
  in_return_.push_back(
      {sim_.now() + kernel::SimTime::FromSecondsRounded(config_.reject_return.transit_s), kg});
}

void RejectReturn::AddTo(MassBalance& b) const {
  plant::AddTo(b.reject_kg, reject_kg_);
  Drain();
  plant::AddTo(b.reject_returned_kg, returned_kg_);
}

}  // namespace sampleline::plant
