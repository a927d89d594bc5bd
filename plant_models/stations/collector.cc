#include "plant_models/stations/collector.h"

#include <algorithm>
#include <stdexcept>

#include "plant_models/extraction.h"
#include "plant_models/per_class.h"
#include "plant_models/stations/cycle_book.h"

namespace sampleline::plant {

Collector::Collector(const LineConfig& config, CycleBook& book, RejectReturn& rejects)
    : config_(config),
      book_(book),
      rejects_(rejects),
      sample_kg_(Zeros(config.material.classes.size())) {
  if (!(config.collector.capacity_kg > 0.0)) {
    throw std::logic_error("collector: capacity must be > 0");
  }
  if (!(config.collector.change_period_s >= 0.0)) {
    throw std::logic_error("collector: change period must be >= 0");
  }
  current_ = Fresh(0, book.now().seconds());
}

LabComposite Collector::Fresh(int number, double start_s) const {
  LabComposite c;
  c.number = number;
  c.start_s = start_s;
  c.end_s = start_s;
  c.kg = c.overflow_kg = Zeros(config_.material.classes.size());
  return c;
}

std::optional<kernel::SimTime> Collector::ChangeOverEnd(int number) const {
  // Change-overs at whole periods of plant time: composite k ends at (k + 1) x period.
  if (config_.collector.change_period_s <= 0.0) return std::nullopt;
  return kernel::SimTime::FromSecondsRounded(config_.collector.change_period_s) * (number + 1);
}

void Collector::ChangeOverTo(kernel::SimTime now) {
  for (auto end = ChangeOverEnd(current_.number); end && *end <= now;
       end = ChangeOverEnd(current_.number)) {
    current_.end_s = end->seconds();
    taken_.push_back(current_);
    current_ = Fresh(current_.number + 1, end->seconds());
  }
}

void Collector::Add(int cycle, const PerClass& kg) {
  const double adding = Sum(kg);
  if (adding <= 0.0) return;
  ChangeOverTo(book_.now());
  const double room = std::max(0.0, config_.collector.capacity_kg - Sum(current_.kg));
  PerClass kept = kg;
  CycleRecord& rec = book_.at(cycle);
  if (adding > room) {
    const PerClass overflow = Scaled(kg, 1.0 - room / adding);
    for (std::size_t j = 0; j < kept.size(); ++j) kept[j] -= overflow[j];
    plant::AddTo(rec.overflow_kg, overflow);
    plant::AddTo(current_.overflow_kg, overflow);
    rejects_.Add(cycle, overflow);
    if (!overflow_alarmed_) {
      overflow_alarmed_ = true;
      book_.Alarm("collector_overflow", Severity::kAlarm,
                  "sample collector full: the sample overflows to the rejects",
                  {{"capacity_kg", config_.collector.capacity_kg}, {"cycle", cycle}});
    }
  }
  plant::AddTo(sample_kg_, kept);
  plant::AddTo(current_.kg, kept);
  if (current_.first_cycle < 0) current_.first_cycle = cycle;
  current_.first_cycle = std::min(current_.first_cycle, cycle);
  current_.last_cycle = std::max(current_.last_cycle, cycle);
  plant::AddTo(rec.sample_kg, kept);
}

void Collector::AddTo(MassBalance& b) const { plant::AddTo(b.sample_kg, sample_kg_); }

std::vector<LabComposite> Collector::Composites(kernel::SimTime now) const {
  std::vector<LabComposite> out = taken_;
  LabComposite last = current_;
  // Change-overs due since the last sample (no sample since: empty composites).
  for (auto end = ChangeOverEnd(last.number); end && *end <= now;
       end = ChangeOverEnd(last.number)) {
    last.end_s = end->seconds();
    out.push_back(last);
    last = Fresh(last.number + 1, last.end_s);
  }
  last.end_s = now.seconds();
  last.taken = false;
  out.push_back(last);
  return out;
}

}  // namespace sampleline::plant
