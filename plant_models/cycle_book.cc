#include "plant_models/cycle_book.h"

#include <algorithm>

#include "plant_models/per_class.h"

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
  const std::size_t classes = config.material.classes.size();
  records_.resize(static_cast<std::size_t>(std::max(0, config.cycles)));
  for (std::size_t k = 0; k < records_.size(); ++k) {
    CycleRecord& r = records_[k];
    r.cycle = static_cast<int>(k);
    r.lot_kg = r.sample_kg = r.reject_kg = r.lost_kg = r.parked_sample_kg = r.overflow_kg =
        r.carried_in_kg = r.carried_out_kg = Zeros(classes);
  }
  burden_gone_.assign(records_.size(), false);
  vezin_done_.assign(records_.size(), false);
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

bool CycleBook::AllComplete() const {
  return std::all_of(records_.begin(), records_.end(),
                     [](const CycleRecord& c) { return c.complete; });
}

void CycleBook::TryComplete(int cycle, bool force) {
  CycleRecord& rec = at(cycle);
  if (rec.complete) return;
  if (!force) {
    const auto k = static_cast<std::size_t>(cycle);
    if (!vezin_done_[k] || !burden_gone_[k]) return;
    if (rec.pile_tail_s && feed_.cursor().seconds() < *rec.pile_tail_s) return;
  }
  rec.complete = true;
  rec.extraction = ComputeExtraction(rec.sample_kg, rec.lot_kg);
  std::optional<double> next_cut;
  if (cycle + 1 < config_.cycles) {
    next_cut = config_.primary.first_cut_s + (cycle + 1) * config_.primary.cut_interval_s;
  }
  rec.checks = CheckCycleTiming(rec.Timeline(), timing_, next_cut);
  double largest = 0.0;
  for (const auto& inc : rec.increments) largest = std::max(largest, Sum(inc.event.sample_kg));
  rec.checks.push_back(CheckCutterOverflow("vezin_cutter_no_overflow", largest,
                                           config_.material.bulk_density_kg_per_m3,
                                           config_.vezin.cutter_capacity_m3, cycle));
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
  if (stop_when_done_ && AllComplete()) sim_.RequestStop();
}

}  // namespace sampleline::plant
