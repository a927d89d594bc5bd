#pragma once

// A short scripted run of the sampling line: the events the line would report, in time
// order, without the plant model (so the bus is testable on its own). The script is fixed
// by its parameters; the counts below are what the tests expect.

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "kernel/sim_time.h"
#include "plant_models/line_events.h"

namespace sampleline::messaging::testing {

struct FakeRunOptions {
  int cycles = 2;
  int increments_per_cycle = 7;     // RulesConfig::min_increments
  int vezin_states_per_cycle = 13;  // every 10 s over the 120 s vezin run, both ends
  int primary_states_per_cycle = 3;
  int pile_cells = 60;  // more than the publisher's default 40: it must merge them
  int classes = 5;      // MaterialConfig's five size classes
  /// Cycles (0-based) that raise an alarm (a missed sensor flag before the park).
  std::vector<int> alarm_cycles = {1};
};

/// Messages the publisher sends for one scripted run, by kind (twin status excluded).
struct FakeRunCounts {
  int primary_cuts = 0;
  int vezin_phases = 0;  // start, stop, park per cycle
  int vezin_cuts = 0;
  int increments = 0;
  int cycle_summaries = 0;
  int station_states = 0;
  int pile_profiles = 0;
  int alarms = 0;
  int total() const {
    return primary_cuts + vezin_phases + vezin_cuts + increments + cycle_summaries +
           station_states + pile_profiles + alarms;
  }
};

inline FakeRunCounts ExpectedCounts(const FakeRunOptions& o) {
  FakeRunCounts c;
  c.primary_cuts = o.cycles;
  c.vezin_phases = 3 * o.cycles;
  c.vezin_cuts = o.increments_per_cycle * o.cycles;
  c.increments = o.increments_per_cycle * o.cycles;  // one result per vezin cut
  c.cycle_summaries = o.cycles;
  c.station_states = (o.vezin_states_per_cycle + o.primary_states_per_cycle) * o.cycles;
  c.pile_profiles = o.cycles;
  c.alarms = static_cast<int>(o.alarm_cycles.size());
  return c;
}

/// One scripted line event: when, what it is (the publisher's channel suffix), and how to
/// deliver it to an observer.
struct ScriptedStep {
  kernel::SimTime time;
  std::string what;
  std::function<void(plant::LineObserver*)> deliver;
};

inline plant::PerClass Split(double total_kg, int classes) {
  // Class k gets weight k+1: distinct per-class values catch swapped arrays.
  plant::PerClass out(static_cast<std::size_t>(classes));
  const double weights = classes * (classes + 1) / 2.0;
  for (int k = 0; k < classes; ++k) out[static_cast<std::size_t>(k)] = total_kg * (k + 1) / weights;
  return out;
}

/// The script, sorted by time (ties keep script order). Cycle c starts at 10 + 600 c s
/// (PrimaryCutterConfig: first cut 10 s, interval 600 s); the vezin starts 120 s after the
/// cut and runs 120 s (VezinConfig).
inline std::vector<ScriptedStep> MakeFakeRun(const FakeRunOptions& o) {
  using kernel::SimTime;
  std::vector<ScriptedStep> steps;
  auto at = [](double s) { return SimTime::FromSecondsRounded(s); };
  for (int c = 0; c < o.cycles; ++c) {
    const double t0 = 10.0 + 600.0 * c;
    for (int j = 0; j < o.primary_states_per_cycle; ++j) {
      plant::StationStateEvent e;
      e.time = at(t0 + j);
      e.station = "primary_cutter";
      e.position = 0.2 * j;
      e.speed = j == 0 ? 0.0 : 0.45;
      e.mode = j == 0 ? plant::StationMode::kAccelerating : plant::StationMode::kRunning;
      steps.push_back({e.time, "STATE_PRIMARY_CUTTER",
                       [e](plant::LineObserver* ob) { ob->OnStationState(e); }});
    }
    plant::PrimaryCutEvent cut;
    cut.time = at(t0 + 2.5);
    cut.cycle = c;
    cut.direction = c % 2 == 0 ? +1 : -1;
    cut.start_s = t0;
    cut.enter_s = t0 + 0.744;
    cut.leave_s = t0 + 1.522;
    cut.end_s = t0 + 2.5;
    cut.speed_enter_m_per_s = 0.45;
    cut.speed_leave_m_per_s = 0.45;
    cut.increment_kg = Split(15.8, o.classes);
    steps.push_back(
        {cut.time, "PRIMARY_CUT", [cut](plant::LineObserver* ob) { ob->OnPrimaryCut(cut); }});

    plant::PileProfileEvent pile;
    pile.time = at(t0 + 3.0);
    pile.belt = "sample_belt_1";
    pile.cell_length_m = 0.01;
    for (int i = 0; i < o.pile_cells; ++i) pile.cells_kg.push_back(Split(0.1 * (i % 7), o.classes));
    steps.push_back({pile.time, "PILE_SAMPLE_BELT_1",
                     [pile](plant::LineObserver* ob) { ob->OnPileProfile(pile); }});

    const double vezin_start = t0 + 1.522 + 120.0;
    steps.push_back(
        {at(vezin_start), "VEZIN_PHASE",
         [c, t = at(vezin_start)](plant::LineObserver* ob) { ob->OnVezinStart(t, c); }});
    for (int j = 0; j < o.vezin_states_per_cycle; ++j) {
      plant::StationStateEvent e;
      e.time = at(vezin_start + 10.0 * j);
      e.station = "vezin";
      e.position = std::fmod(0.47 * j, 2.0 * std::numbers::pi);
      e.speed = 4.71;
      e.mode = plant::StationMode::kRunning;
      steps.push_back(
          {e.time, "STATE_VEZIN", [e](plant::LineObserver* ob) { ob->OnStationState(e); }});
    }
    for (int i = 0; i < o.increments_per_cycle; ++i) {
      plant::VezinIncrementEvent inc;
      inc.cycle = c;
      inc.index = i;
      inc.enter_s = vezin_start + 5.0 + 16.0 * i;
      inc.leave_s = inc.enter_s + 0.089;
      inc.time = at(inc.leave_s);
      inc.speed_m_per_s = 0.45;
      inc.fed_kg = Split(0.5, o.classes);
      inc.sample_kg = Split(0.05, o.classes);
      inc.reject_kg = Split(0.45, o.classes);
      inc.extraction_pct = plant::PerClass(static_cast<std::size_t>(o.classes), 100.0);
      inc.has_extraction = true;
      steps.push_back({inc.time, "VEZIN_CUT+INCREMENT",
                       [inc](plant::LineObserver* ob) { ob->OnVezinIncrement(inc); }});
    }
    const double stop = vezin_start + 120.0;
    steps.push_back({at(stop), "VEZIN_PHASE",
                     [c, t = at(stop)](plant::LineObserver* ob) { ob->OnVezinStop(t, c); }});
    const bool alarm =
        std::find(o.alarm_cycles.begin(), o.alarm_cycles.end(), c) != o.alarm_cycles.end();
    if (alarm) {
      plant::AlarmEvent a;
      a.time = at(stop + 1.0);
      a.rule = "sensor_missed_flag";
      a.severity = plant::Severity::kAlarm;
      a.text = "the park sensor did not see the flag";
      a.figures = {{"missed_passes", 1.0}, {"overrun_rad", 6.283}};
      steps.push_back({a.time, "ALARM", [a](plant::LineObserver* ob) { ob->OnAlarm(a); }});
    }
    const double park = stop + (alarm ? 3.0 : 1.5);
    steps.push_back({at(park), "VEZIN_PHASE", [c, t = at(park)](plant::LineObserver* ob) {
                       ob->OnVezinPark(t, c, std::numbers::pi);
                     }});
    plant::CycleSummaryEvent s;
    s.time = at(park);
    s.cycle = c;
    s.primary_cut_s = t0 + 1.522;
    s.vezin_start_s = vezin_start;
    s.vezin_stop_s = stop;
    s.vezin_park_s = park;
    s.park_angle_rad = std::numbers::pi;
    s.pile_head_s = t0 + 3.0;
    s.pile_tail_s = t0 + 25.0;
    s.increments = o.increments_per_cycle;
    s.lot_kg = Split(15.8, o.classes);
    s.sample_kg = Split(0.05 * o.increments_per_cycle, o.classes);
    s.reject_kg = Split(15.8 - 0.05 * o.increments_per_cycle, o.classes);
    s.lost_kg = plant::PerClass(static_cast<std::size_t>(o.classes), 0.0);
    s.extraction_pct = plant::PerClass(static_cast<std::size_t>(o.classes), 100.0);
    s.has_extraction = true;
    s.checks = {{"increments_per_lot",
                 plant::Verdict::kPass,
                 "7 increments >= 7",
                 {{"increments", 7.0}},
                 c},
                {"vezin_start_delay",
                 plant::Verdict::kWarn,
                 "pile head arrived before the start",
                 {{"delay_s", 120.0}, {"pile_head_s", 3.0}},
                 c}};
    steps.push_back({s.time, "CYCLE", [s](plant::LineObserver* ob) { ob->OnCycleSummary(s); }});
  }
  std::stable_sort(steps.begin(), steps.end(),
                   [](const ScriptedStep& a, const ScriptedStep& b) { return a.time < b.time; });
  return steps;
}

}  // namespace sampleline::messaging::testing
