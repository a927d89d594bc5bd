#include "plant_models/stations/cycle_book.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "plant_models/cutter_at_stream.h"
#include "plant_models/per_class.h"
#include "plant_models/vezin_geometry.h"

namespace sampleline::plant {

CycleTimeline CycleRecord::Timeline() const {
  CycleTimeline t;
  t.cycle = cycle;
  if (cut) {
    PrimaryCutTiming p;
    p.command_s = primary.start_s;
    p.enter_s = primary.enter_s;
    p.leave_s = primary.leave_s;
    p.park_s = primary.end_s;
    p.speed_enter_m_per_s = primary.speed_enter_m_per_s;
    p.speed_leave_m_per_s = primary.speed_leave_m_per_s;
    p.stalled = primary.stalled;
    t.primary = p;
  }
  t.vezin_start_s = vezin_start_s;
  t.vezin_stop_s = vezin_stop_s;
  t.vezin_park_s = vezin_park_s;
  t.park_angle_rad = park_angle_rad;
  t.pile_head_s = pile_head_s;
  t.pile_tail_s = pile_tail_s;
  for (const auto& inc : increments) {
    t.increments.push_back({inc.event.enter_s, inc.event.leave_s, inc.event.speed_m_per_s});
  }
  return t;
}

CycleBook::CycleBook(const LineConfig& config, kernel::Simulator& simulator, const VezinFeed& feed)
    : config_(config), sim_(simulator), feed_(feed), timing_(TimingGeometry::FromConfig(config)) {
  cycles_ = std::max(0, config.cycles);
  classes_ = config.material.classes.size();
  burden_gone_.assign(static_cast<std::size_t>(cycles_), false);
  vezin_done_.assign(static_cast<std::size_t>(cycles_), false);
}

CycleRecord& CycleBook::at(int cycle) {
  if (cycle < 0 || cycle >= cycles_) {
    throw std::logic_error("cycle book: cycle " + std::to_string(cycle) + " out of range (0 to " +
                           std::to_string(cycles_ - 1) + ")");
  }
  if (cycle < first_live_) {
    throw std::logic_error("cycle book: cycle " + std::to_string(cycle) +
                           " was changed after it was retired (complete, with the next one)");
  }
  while (first_live_ + static_cast<int>(live_.size()) <= cycle) {
    CycleRecord& r = live_.emplace_back();
    r.cycle = first_live_ + static_cast<int>(live_.size()) - 1;
    r.lot_kg = r.sample_kg = r.reject_kg = r.lost_kg = r.parked_sample_kg = r.overflow_kg =
        r.carried_in_kg = r.carried_out_kg = r.expected_count = Zeros(classes_);
  }
  return live_[static_cast<std::size_t>(cycle - first_live_)];
}

bool CycleBook::complete(int cycle) const {
  if (cycle < first_live_) return true;
  const auto k = static_cast<std::size_t>(cycle - first_live_);
  return k < live_.size() && live_[k].complete;
}

void CycleBook::Retire() {
  // The oldest cycle goes once it and the next one are complete (or it is the last).
  while (first_live_ < cycles_ && complete(first_live_) &&
         (first_live_ + 1 == cycles_ || complete(first_live_ + 1))) {
    CycleRecord rec = std::move(live_.front());
    live_.pop_front();
    ++first_live_;
    std::optional<double> next;
    if (!live_.empty() && live_.front().cut) next = live_.front().primary.start_s;
    std::vector<CheckResult> timing = CheckCycleTiming(rec.Timeline(), timing_, next);
    if (sink_ != nullptr) {
      sink_->OnCycleRetired(std::move(rec), std::move(timing));
    } else {
      kept_records_.push_back(std::move(rec));
      kept_timing_.insert(kept_timing_.end(), timing.begin(), timing.end());
    }
  }
}

void CycleBook::Alarm(const std::string& rule, Severity severity, const std::string& text,
                      std::vector<std::pair<std::string, double>> figures) {
  AlarmEvent a;
  a.time = sim_.now();
  a.rule = rule;
  a.severity = severity;
  a.text = text;
  a.figures = std::move(figures);
  alarms_.push_back(a);
  for (LineObserver* o : observers_) o->OnAlarm(a);
}

void CycleBook::TryComplete(int cycle, bool force) {
  if (retired(cycle)) return;
  CycleRecord& rec = at(cycle);
  if (rec.complete) return;
  if (!force) {
    const auto k = static_cast<std::size_t>(cycle);
    if (!vezin_done_[k] || !burden_gone_[k]) return;
    if (rec.pile_tail_s && feed_.cursor().seconds() < *rec.pile_tail_s) return;
  }
  rec.complete = true;
  ++completed_;
  rec.extraction = ComputeExtraction(rec.sample_kg, rec.lot_kg);
  std::optional<double> next_cut;
  if (cycle + 1 < config_.cycles) {
    next_cut = config_.primary.first_cut_s + (cycle + 1) * config_.primary.cut_interval_s;
  }
  rec.checks = CheckCycleTiming(rec.Timeline(), timing_, next_cut);
  double largest = 0.0;
  for (const auto& inc : rec.increments) largest = std::max(largest, Sum(inc.event.sample_kg));
  rec.checks.push_back(CheckCutterOverflow(
      "vezin_cutter_no_overflow", largest, config_.material.bulk_density_kg_per_m3,
      VezinCutterCapacityM3(config_.vezin), cycle, VezinCapacityText(config_.vezin)));
  if (rec.cut) {
    rec.checks.push_back(CheckCutterOverflow("primary_cutter_no_overflow", Sum(rec.lot_kg),
                                             config_.material.bulk_density_kg_per_m3,
                                             config_.primary.capacity_m3, cycle));
  }
  CycleSummaryEvent s;
  s.time = sim_.now();
  s.cycle = cycle;
  s.primary_cut_s = rec.primary.start_s;
  s.vezin_start_s = rec.vezin_start_s.value_or(0.0);
  s.vezin_stop_s = rec.vezin_stop_s.value_or(0.0);
  s.vezin_park_s = rec.vezin_park_s.value_or(0.0);
  s.park_angle_rad = rec.park_angle_rad.value_or(0.0);
  s.pile_head_s = rec.pile_head_s.value_or(0.0);
  s.pile_tail_s = rec.pile_tail_s.value_or(0.0);
  s.increments = static_cast<int>(rec.increments.size());
  s.lot_kg = rec.lot_kg;
  s.sample_kg = rec.sample_kg;
  s.reject_kg = rec.reject_kg;
  s.lost_kg = rec.lost_kg;
  s.extraction_pct = ExtractionOrNaN(rec.extraction);
  s.has_extraction = HasExtraction(rec.extraction);
  s.checks = rec.checks;
  for (LineObserver* o : observers_) o->OnCycleSummary(s);
  Retire();
  if (stop_when_done_ && AllComplete()) sim_.RequestStop();
}

}  // namespace sampleline::plant
