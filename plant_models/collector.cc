#include "plant_models/collector.h"

#include <algorithm>
#include <stdexcept>

#include "plant_models/cycle_book.h"
#include "plant_models/extraction.h"
#include "plant_models/per_class.h"

namespace sampleline::plant {

Collector::Collector(const LineConfig& config, CycleBook& book, RejectReturn& rejects)
    : config_(config),
      book_(book),
      rejects_(rejects),
      sample_kg_(Zeros(config.material.classes.size())) {
  if (!(config.collector.capacity_kg > 0.0)) {
    throw std::logic_error("collector: capacity must be > 0");
  }
}

void Collector::Add(int cycle, const PerClass& kg) {
  const double adding = Sum(kg);
  if (adding <= 0.0) return;
  const double room = std::max(0.0, config_.collector.capacity_kg - Sum(sample_kg_));
  PerClass kept = kg;
  CycleRecord& rec = book_.at(cycle);
  if (adding > room) {
    const PerClass overflow = Scaled(kg, 1.0 - room / adding);
    for (std::size_t j = 0; j < kept.size(); ++j) kept[j] -= overflow[j];
    plant::AddTo(rec.overflow_kg, overflow);
    rejects_.Add(cycle, overflow);
    if (!overflow_alarmed_) {
      overflow_alarmed_ = true;
      book_.Alarm("collector_overflow", Severity::kAlarm,
                  "sample collector full: the sample overflows to the rejects",
                  {{"capacity_kg", config_.collector.capacity_kg}, {"cycle", cycle}});
    }
  }
  plant::AddTo(sample_kg_, kept);
  plant::AddTo(rec.sample_kg, kept);
}

void Collector::AddTo(MassBalance& b) const { plant::AddTo(b.sample_kg, sample_kg_); }

}  // namespace sampleline::plant
