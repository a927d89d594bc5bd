#include "plant_models/checks/checks.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "plant_models/cutter_at_stream.h"
#include "plant_models/number_text.h"
#include "plant_models/pile/belt_2_burden.h"
#include "plant_models/pile/pile_shape.h"
#include "plant_models/primary_kinematics.h"

namespace sampleline::plant {
namespace {

constexpr double kMmPerM = 1000.0;

CheckResult Make(std::string rule, Verdict verdict, std::string text,
                 std::vector<std::pair<std::string, double>> figures, int cycle = -1) {
  CheckResult r;
  r.rule = std::move(rule);
  r.verdict = verdict;
  r.text = std::move(text);
  r.figures = std::move(figures);
  r.cycle = cycle;
  return r;
}

// Figures in a check's text: three decimals unless said.
std::string Fmt(double v, int digits = 3) { return Fixed(v, digits); }

// "; clears with vezin.delay_s <= 119.8 s for this pile": the nearest setting of `key` that
// clears the check in this cycle, rounded (to 0.1) towards the side that clears it.
std::string Clears(const std::string& key, bool at_most, double value, const std::string& unit) {
  const double rounded = at_most ? std::floor(value * 10.0) / 10.0 : std::ceil(value * 10.0) / 10.0;
  return "; clears with " + key + (at_most ? " <= " : " >= ") + Fmt(rounded, 1) + " " + unit +
         " for this pile";
}

}  // namespace

TimingGeometry TimingGeometry::FromConfig(const LineConfig& config) {
  TimingGeometry g;
  g.primary_speed_m_per_s = config.primary.speed_m_per_s;
  // The passes' speeds are quoted at the stream's inner edge (vezin_pass.cc).
  g.vezin_speed_m_per_s = VezinSpeedAtMPerS(config.vezin, config.vezin.cutting_radius_m);
  g.vezin = VezinGeometry::FromConfig(config.vezin);
  g.start_delay_s = config.vezin.start_delay_s;
  g.run_duration_s = config.vezin.run_duration_s;
  g.min_increments = config.rules.min_increments;
  const RotorDynamics d = RotorDynamics::FromConfig(config.vezin);
  // omega(t) = omega_0 (1 - exp(-t / tau)) from rest under full drive.
  g.rotor_settle_s = d.time_constant_s() * std::log(1.0 / g.speed_tolerance);
  return g;
}

namespace {

// Primary cutter at constant speed across the whole stream.
void CheckPrimarySpeed(const CycleTimeline& tl, const TimingGeometry& g,
                       std::vector<CheckResult>* out_ptr) {
  std::vector<CheckResult>& out = *out_ptr;
  const int c = tl.cycle;
  if (tl.primary) {
    const auto& p = *tl.primary;
    const double v_min = (1.0 - g.speed_tolerance) * g.primary_speed_m_per_s;
    const bool ok = !p.stalled && p.speed_enter_m_per_s >= v_min && p.speed_leave_m_per_s >= v_min;
    std::string text = ok ? "primary cutter at full speed across the stream"
                          : (p.stalled ? "primary cutter stalled in the stream"
                                       : "primary cutter below full speed in the stream");
    text += " (enters at " + Fmt(p.enter_s) + " s at " + Fmt(p.speed_enter_m_per_s) +
            " m/s, leaves at " + Fmt(p.leave_s) + " s at " + Fmt(p.speed_leave_m_per_s) +
            " m/s; nominal " + Fmt(g.primary_speed_m_per_s) + " m/s)";
    out.push_back(Make("primary_constant_speed", ok ? Verdict::kPass : Verdict::kFail, text,
                       {{"enter_s", p.enter_s},
                        {"leave_s", p.leave_s},
                        {"speed_enter_m_per_s", p.speed_enter_m_per_s},
                        {"speed_leave_m_per_s", p.speed_leave_m_per_s},
                        {"nominal_speed_m_per_s", g.primary_speed_m_per_s},
                        {"full_speed_min_m_per_s", v_min},
                        {"stalled", p.stalled ? 1.0 : 0.0}},
                       c));
  }
}

// The tail of the increment into the vezin feed while the vezin runs: after its start (a
// tail before it means the whole increment went by a stopped vezin) and before its stop.
CheckResult TailCheck(double head, double tail, double start, double stop, const TimingGeometry& g,
                      const std::vector<std::pair<std::string, double>>& figures, int c) {
  const bool after_start = tail >= start, before_stop = tail <= stop;
  std::string text = "tail of the increment at " + Fmt(tail) + " s, vezin stop command at " +
                     Fmt(stop) + " s (margin " + Fmt(stop - tail) + " s)";
  if (!after_start) {
    text += "; the tail went by before the vezin started at " + Fmt(start) + " s" +
            Clears("vezin.delay_s", true, g.start_delay_s + head - start, "s");
  } else if (!before_stop) {
    text += Clears("vezin.run_s", false, g.run_duration_s + tail - stop, "s");
  }
  return Make("increment_tail_before_vezin_stop",
              after_start && before_stop ? Verdict::kPass : Verdict::kFail, text, figures, c);
}

// The increment reaches the vezin inside its run window.
void CheckIncrementWindow(const CycleTimeline& tl, const TimingGeometry& g,
                          std::vector<CheckResult>* out_ptr) {
  std::vector<CheckResult>& out = *out_ptr;
  const int c = tl.cycle;
  if (!tl.pile_head_s || !tl.pile_tail_s) {
    out.push_back(Make("increment_in_vezin_window", Verdict::kWarn,
                       "no material of this cycle reached the vezin feed", {}, c));
  } else if (!tl.vezin_start_s || !tl.vezin_stop_s) {
    out.push_back(Make("increment_in_vezin_window", Verdict::kFail,
                       "material reached the vezin feed but the vezin never ran",
                       {{"head_s", *tl.pile_head_s}, {"tail_s", *tl.pile_tail_s}}, c));
  } else {
    const double head = *tl.pile_head_s, tail = *tl.pile_tail_s;
    const double start = *tl.vezin_start_s, stop = *tl.vezin_stop_s;
    const std::vector<std::pair<std::string, double>> figures = {{"head_s", head},
                                                                 {"tail_s", tail},
                                                                 {"vezin_start_s", start},
                                                                 {"vezin_stop_s", stop},
                                                                 {"head_margin_s", head - start},
                                                                 {"tail_margin_s", stop - tail}};
    const bool head_ok = head >= start;
    // The vezin starts start_delay_s after the cut: a shorter delay moves the start, and
    // with it the rotor's settling, earlier by as much (run_duration_s after it, the stop).
    out.push_back(Make(
        "increment_head_after_vezin_start", head_ok ? Verdict::kPass : Verdict::kFail,
        "head of the increment at " + Fmt(head) + " s, vezin start at " + Fmt(start) +
            " s (margin " + Fmt(head - start) + " s)" +
            (head_ok ? "" : Clears("vezin.delay_s", true, g.start_delay_s + head - start, "s")),
        figures, c));
    if (head_ok) {
      const double late = head - start - g.rotor_settle_s;
      out.push_back(
          Make("vezin_at_speed_at_head", late >= 0.0 ? Verdict::kPass : Verdict::kWarn,
               "head arrives " + Fmt(head - start) + " s after the start; the rotor needs " +
                   Fmt(g.rotor_settle_s) + " s to reach full speed" +
                   (late >= 0.0 ? "" : Clears("vezin.delay_s", true, g.start_delay_s + late, "s")),
               {{"head_after_start_s", head - start}, {"rotor_settle_s", g.rotor_settle_s}}, c));
    }
    out.push_back(TailCheck(head, tail, start, stop, g, figures, c));
  }
}

// The vezin parks outside the stream.
void CheckVezinPark(const CycleTimeline& tl, const TimingGeometry& g,
                    std::vector<CheckResult>* out_ptr) {
  std::vector<CheckResult>& out = *out_ptr;
  const int c = tl.cycle;
  if (tl.park_angle_rad) {
    const double cover = g.vezin.StreamCoverage(*tl.park_angle_rad);
    out.push_back(Make("vezin_parks_outside_stream", cover > 0.0 ? Verdict::kFail : Verdict::kPass,
                       "parked at " + Fmt(*tl.park_angle_rad * 180.0 / std::numbers::pi, 1) +
                           " deg, covering " + Fmt(100.0 * cover, 1) + " % of the stream",
                       {{"park_angle_rad", *tl.park_angle_rad},
                        {"stream_coverage", cover},
                        {"park_s", tl.vezin_park_s.value_or(0.0)}},
                       c));
  }
}

// Vezin at constant speed over every increment.
void CheckVezinSpeed(const CycleTimeline& tl, const TimingGeometry& g,
                     std::vector<CheckResult>* out_ptr) {
  std::vector<CheckResult>& out = *out_ptr;
  const int c = tl.cycle;
  if (!tl.increments.empty()) {
    double worst = g.vezin_speed_m_per_s;
    double worst_t = tl.increments.front().enter_s;
    for (const auto& inc : tl.increments) {
      if (inc.speed_m_per_s < worst) {
        worst = inc.speed_m_per_s;
        worst_t = inc.enter_s;
      }
    }
    const double v_min = (1.0 - g.speed_tolerance) * g.vezin_speed_m_per_s;
    const bool ok = worst >= v_min;
    // No setting is named: the slow passes are the rotor's spin-up through material that came
    // before the body's head (the landing kernel's thin tails), and the timeline does not
    // record when the first mass came (a shorter delay meets it with slow passes again).
    out.push_back(Make("vezin_constant_speed", ok ? Verdict::kPass : Verdict::kWarn,
                       "slowest increment at " + Fmt(worst) + " m/s (enters at " + Fmt(worst_t) +
                           " s); nominal " + Fmt(g.vezin_speed_m_per_s) + " m/s",
                       {{"slowest_m_per_s", worst},
                        {"slowest_enter_s", worst_t},
                        {"nominal_m_per_s", g.vezin_speed_m_per_s},
                        {"full_speed_min_m_per_s", v_min}},
                       c));
  }
}

// The cycle is over before the next cut.
void CheckNoOverlap(const CycleTimeline& tl, std::optional<double> next_cut_s,
                    std::vector<CheckResult>* out_ptr) {
  std::vector<CheckResult>& out = *out_ptr;
  const int c = tl.cycle;
  if (next_cut_s) {
    double end = tl.primary ? tl.primary->park_s : 0.0;
    if (tl.vezin_park_s) end = std::max(end, *tl.vezin_park_s);
    if (tl.pile_tail_s) end = std::max(end, *tl.pile_tail_s);
    const bool ok = end <= *next_cut_s && (tl.vezin_park_s.has_value() || !tl.vezin_start_s);
    // The next cut comes cut_interval_s after this one's command.
    std::string clears;
    if (!ok && tl.primary && end > *next_cut_s) {
      clears = Clears("primary.cut_interval_s", false, end - tl.primary->command_s, "s");
    }
    out.push_back(Make(
        "cycles_do_not_overlap", ok ? Verdict::kPass : Verdict::kFail,
        "cycle ends at " + Fmt(end) + " s, next primary cut at " + Fmt(*next_cut_s) + " s" + clears,
        {{"cycle_end_s", end}, {"next_cut_s", *next_cut_s}}, c));
  }
}

}  // namespace

std::vector<CheckResult> CheckCycleTiming(const CycleTimeline& tl, const TimingGeometry& g,
                                          std::optional<double> next_cut_s) {
  std::vector<CheckResult> out;
  CheckPrimarySpeed(tl, g, &out);
  CheckIncrementWindow(tl, g, &out);
  CheckVezinPark(tl, g, &out);
  // Enough increments.
  out.push_back(
      CheckIncrementCount(static_cast<int>(tl.increments.size()), g.min_increments, tl.cycle));
  CheckVezinSpeed(tl, g, &out);
  CheckNoOverlap(tl, next_cut_s, &out);
  return out;
}

std::vector<CheckResult> CheckTiming(const std::vector<CycleTimeline>& timelines,
                                     const TimingGeometry& geometry) {
  std::vector<CheckResult> out;
  for (std::size_t i = 0; i < timelines.size(); ++i) {
    std::optional<double> next;
    if (i + 1 < timelines.size() && timelines[i + 1].primary) {
      next = timelines[i + 1].primary->command_s;
    }
    auto checks = CheckCycleTiming(timelines[i], geometry, next);
    out.insert(out.end(), checks.begin(), checks.end());
  }
  return out;
}

CycleTimeline& TimelineRecorder::At(int cycle) {
  // The index sizes the table: a corrupt one (from a log) must not allocate without bound.
  if (cycle < 0 || cycle >= kMaxCycles) {
    throw std::invalid_argument("TimelineRecorder: cycle index " + std::to_string(cycle) +
                                " out of range (0 to " + std::to_string(kMaxCycles - 1) + ")");
  }
  const auto index = static_cast<std::size_t>(cycle);
  if (cycles_.size() <= index) {
    cycles_.resize(index + 1);
    seen_.resize(index + 1, false);
  }
  seen_[index] = true;
  cycles_[index].cycle = cycle;
  return cycles_[index];
}

void TimelineRecorder::OnPrimaryCut(const PrimaryCutEvent& e) {
  At(e.cycle).primary = PrimaryCutTiming{
      e.start_s, e.enter_s, e.leave_s, e.end_s, e.speed_enter_m_per_s, e.speed_leave_m_per_s,
      e.stalled};
}

void TimelineRecorder::OnVezinStart(kernel::SimTime time, int cycle) {
  At(cycle).vezin_start_s = time.seconds();
}

void TimelineRecorder::OnVezinIncrement(const VezinIncrementEvent& e) {
  At(e.cycle).increments.push_back({e.enter_s, e.leave_s, e.speed_m_per_s});
}

void TimelineRecorder::OnVezinStop(kernel::SimTime time, int cycle) {
  At(cycle).vezin_stop_s = time.seconds();
}

void TimelineRecorder::OnVezinPark(kernel::SimTime time, int cycle, double angle_rad) {
  CycleTimeline& t = At(cycle);
  t.vezin_park_s = time.seconds();
  t.park_angle_rad = angle_rad;
}

void TimelineRecorder::OnCycleSummary(const CycleSummaryEvent& e) {
  CycleTimeline& t = At(e.cycle);
  if (e.pile_head_s != 0.0 || e.pile_tail_s != 0.0) {
    t.pile_head_s = e.pile_head_s;
    t.pile_tail_s = e.pile_tail_s;
  }
}

std::vector<CycleTimeline> TimelineRecorder::timelines() const {
  std::vector<CycleTimeline> out;
  for (std::size_t i = 0; i < cycles_.size(); ++i) {
    if (seen_[i]) out.push_back(cycles_[i]);
  }
  return out;
}

Verdict WorstVerdict(const std::vector<CheckResult>& checks) {
  Verdict worst = Verdict::kPass;
  for (const auto& c : checks) {
    if (c.verdict == Verdict::kFail) return Verdict::kFail;
    if (c.verdict == Verdict::kWarn) worst = Verdict::kWarn;
  }
  return worst;
}

CyclePrediction PredictCycle(const LineConfig& config) {
  CyclePrediction p;
  const auto& pc = config.primary;
  const auto& b1 = config.belts.belt_1;
  const auto& b2 = config.belts.belt_2;
  if (!(b1.speed_m_per_s > 0.0 && b2.speed_m_per_s > 0.0)) {
    throw std::invalid_argument("PredictCycle: belt speeds must be > 0");
  }
  const PrimaryKinematics k = PrimaryKinematics::FromConfig(config);
  p.increment_kg = NominalPrimaryIncrementKg(config);
  const double ramp_s = pc.speed_m_per_s / pc.acceleration_m_per_s2;
  const double ramp_m = 0.5 * pc.speed_m_per_s * ramp_s;
  const double leave_s = ramp_s + (k.leave_s_m() - ramp_m) / pc.speed_m_per_s;
  const BurdenShape shape =
      ShapeBurden(p.increment_kg / config.material.bulk_density_kg_per_m3,
                  config.material.repose_angle_rad, b1.speed_m_per_s, pc.discharge_duration_s,
                  b1.width_m, std::max(config.belts.segregation.grid_cells, 1));
  p.burden_length_belt_1_m = shape.length_m;
  // The body's discharge at belt 2's head: the rigid stream's length / v1, or the landed
  // body's (belt_2_burden.h).
  const Belt2Burden on_belt_2 = PredictBelt2Burden(config, shape, p.increment_kg);
  p.burden_discharge_s = on_belt_2.body_length_m / b2.speed_m_per_s;
  const auto& v = config.vezin;
  // The pass window (vezin.h): the sector's arc, the stream and both lips' tops.
  const VezinGeometry vg = VezinGeometry::FromConfig(v);
  // Angles over the rotor speed V / r_V, written r_V angle / V.
  const double r_v = CutterSpeedRadiusM(v);
  p.pass_duration_s = r_v * (vg.leave_angle_rad() - vg.enter_angle_rad()) / v.cutter_speed_m_per_s;
  p.turn_s = 2.0 * std::numbers::pi * r_v / v.cutter_speed_m_per_s;
  p.expected_increments = (p.burden_discharge_s + p.pass_duration_s) / p.turn_s;
  const double lay_end_s = leave_s + pc.discharge_delay_s + pc.discharge_duration_s;
  const double rigid_head_s = lay_end_s + (b1.length_m - shape.front_offset_m) / b1.speed_m_per_s +
                              config.belts.transfer_time_s + b2.length_m / b2.speed_m_per_s;
  p.head_after_cut_s = rigid_head_s + on_belt_2.body_front_behind_rigid_m / b2.speed_m_per_s;
  p.material_discharge_s = on_belt_2.landed_length_m / b2.speed_m_per_s;
  p.tail_after_cut_s = rigid_head_s + on_belt_2.landed_front_behind_rigid_m / b2.speed_m_per_s +
                       p.material_discharge_s;
  // The peak at the rigid stream's column time: the landing spread only lowers it.
  const double column_s =
      shape.length_m / b1.speed_m_per_s / static_cast<double>(shape.column_fraction.size());
  const double peak_fraction =
      *std::max_element(shape.column_fraction.begin(), shape.column_fraction.end());
  p.peak_vezin_increment_kg =
      peak_fraction * p.increment_kg / column_s * r_v * vg.sector_rad() / v.cutter_speed_m_per_s;
  return p;
}

CheckResult CheckIncrementCount(int increments, int min_increments, int cycle) {
  const bool ok = increments >= min_increments;
  return Make("min_increments_per_primary", ok ? Verdict::kPass : Verdict::kFail,
              std::to_string(increments) + " vezin increments per primary increment (at least " +
                  std::to_string(min_increments) + ")",
              {{"increments", increments}, {"min_increments", min_increments}}, cycle);
}

CheckResult CheckIncrementsTaken(int fewest, int fewest_cycle, int cycles, int min_increments) {
  const bool ok = cycles > 0 && fewest >= min_increments;
  const std::string text =
      cycles == 0 ? std::string("no cycle ran")
                  : "the fewest increments a cycle took: " + std::to_string(fewest) + " (cycle " +
                        std::to_string(fewest_cycle + 1) + ") over " + std::to_string(cycles) +
                        " cycle(s) (at least " + std::to_string(min_increments) + ")";
  return Make(
      "min_increments_per_primary_taken", ok ? Verdict::kPass : Verdict::kFail, text,
      {{"fewest_increments", fewest}, {"cycles", cycles}, {"min_increments", min_increments}});
}

CheckResult CheckCutterOverflow(const char* rule, double increment_kg, double bulk_density,
                                double capacity_m3, int cycle, const std::string& where) {
  const double volume = increment_kg / bulk_density;
  const bool ok = volume <= capacity_m3;
  return Make(rule, ok ? Verdict::kPass : Verdict::kFail,
              "increment volume " + Fmt(volume * 1e3) + " L, cutter holds " +
                  Fmt(capacity_m3 * 1e3) + " L" + (where.empty() ? "" : " " + where),
              {{"increment_m3", volume}, {"capacity_m3", capacity_m3}}, cycle);
}

namespace {

// The aperture rules at the narrowest opening the stream meets (the vezin's inner edge)
// and the speed rule at the fastest point (its outer edge), for each cutter; each message
// names where it was checked (cutter_at_stream.h).
void AppendCutterRules(const LineConfig& config, std::vector<CheckResult>& out) {
  const auto& r = config.rules;
  const double top = config.material.top_size_m;
  for (const CutterAtStream& c : {PrimaryAtStream(config.primary), VezinAtStream(config.vezin)}) {
    const std::string& n = c.name;
    const double a = c.narrowest_opening_m();
    const std::string at_a = c.InnerText();
    out.push_back(Make(n + "_aperture_at_least_3D",
                       a >= r.min_aperture_top_sizes * top ? Verdict::kPass : Verdict::kFail,
                       n + " aperture " + Fmt(a * kMmPerM, 1) + " mm " + at_a + " = " +
                           Fmt(a / top, 2) + " D (at least " + Fmt(r.min_aperture_top_sizes, 1) +
                           " D, D = " + Fmt(top * kMmPerM, 1) + " mm)",
                       {{"aperture_m", a},
                        {"radius_m", c.inner_radius_m},
                        {"top_size_m", top},
                        {"ratio", a / top},
                        {"min_ratio", r.min_aperture_top_sizes}}));
    out.push_back(Make(
        n + "_aperture_at_least_10mm", a >= r.min_aperture_m ? Verdict::kPass : Verdict::kFail,
        n + " aperture " + Fmt(a * kMmPerM, 1) + " mm " + at_a + " (never under " +
            Fmt(r.min_aperture_m * kMmPerM, 1) + " mm)",
        {{"aperture_m", a}, {"radius_m", c.inner_radius_m}, {"min_aperture_m", r.min_aperture_m}}));
    const double v = c.fastest_speed_m_per_s();
    const bool speed_ok = v <= r.max_cutter_speed_m_per_s;
    // The stated speed scales every speed along the cutter: the largest that passes.
    const double stated =
        c.rotary ? config.vezin.cutter_speed_m_per_s : config.primary.speed_m_per_s;
    const std::string clears = speed_ok
                                   ? std::string()
                                   : "; clears with " + n + ".cutter_speed_cm_per_s <= " +
                                         Fmt(stated * r.max_cutter_speed_m_per_s / v * 100.0, 1);
    out.push_back(Make(n + "_speed_at_most_0.6", speed_ok ? Verdict::kPass : Verdict::kFail,
                       n + " cutter speed " + Fmt(v, 3) + " m/s " + c.OuterText() +
                           " (rule of thumb: at most " + Fmt(r.max_cutter_speed_m_per_s, 2) +
                           " m/s)" + clears,
                       {{"speed_m_per_s", v},
                        {"radius_m", c.outer_radius_m},
                        {"max_speed_m_per_s", r.max_cutter_speed_m_per_s}}));
  }
}

}  // namespace

std::vector<CheckResult> CheckSamplingRules(const LineConfig& config) {
  std::vector<CheckResult> out;
  AppendCutterRules(config, out);
  const auto& r = config.rules;
  // The primary's ramps must fit between the parks and the stream.
  const auto& pc = config.primary;
  const double accel_m = pc.speed_m_per_s * pc.speed_m_per_s / (2.0 * pc.acceleration_m_per_s2);
  const double decel_m = pc.speed_m_per_s * pc.speed_m_per_s / (2.0 * pc.deceleration_m_per_s2);
  const bool ramps_ok = accel_m <= pc.park_clearance_m && decel_m <= pc.park_clearance_m;
  out.push_back(Make("primary_constant_speed_across_stream",
                     ramps_ok ? Verdict::kPass : Verdict::kFail,
                     "acceleration needs " + Fmt(accel_m) + " m and braking " + Fmt(decel_m) +
                         " m; the park clearance is " + Fmt(pc.park_clearance_m) + " m",
                     {{"accel_distance_m", accel_m},
                      {"decel_distance_m", decel_m},
                      {"park_clearance_m", pc.park_clearance_m}}));
  out.push_back(Make("vezin_radial_edges",
                     config.vezin.radial_edges ? Verdict::kPass : Verdict::kFail,
                     config.vezin.radial_edges ? "vezin cutter edges are radial"
                                               : "vezin cutter edges are not radial",
                     {{"radial", config.vezin.radial_edges ? 1.0 : 0.0}}));
  const double edge = config.vezin.edge_angle_rad;
  const double friction = config.material.internal_friction_angle_rad;
  const double to_deg = 180.0 / std::numbers::pi;
  Verdict edge_verdict = Verdict::kPass;
  std::string edge_text = "edge angle " + Fmt(edge * to_deg, 1) + " deg";
  if (edge < r.min_edge_angle_rad) {
    edge_verdict = Verdict::kFail;
    edge_text +=
        " below " + Fmt(r.min_edge_angle_rad * to_deg, 1) + " deg: fines pile on the blade tops";
  } else if (edge < friction) {
    edge_verdict = Verdict::kWarn;
    edge_text += " below the internal friction angle " + Fmt(friction * to_deg, 1) +
                 " deg: material may not slide off the blades";
  } else {
    edge_text += " >= the internal friction angle " + Fmt(friction * to_deg, 1) + " deg";
  }
  out.push_back(Make("vezin_edge_angle", edge_verdict, edge_text,
                     {{"edge_angle_rad", edge},
                      {"min_edge_angle_rad", r.min_edge_angle_rad},
                      {"internal_friction_angle_rad", friction}}));
  const CyclePrediction p = PredictCycle(config);
  out.push_back(Make("min_increments_per_primary_predicted",
                     p.expected_increments >= r.min_increments ? Verdict::kPass : Verdict::kFail,
                     "the burden discharges over " + Fmt(p.burden_discharge_s, 2) + " s: about " +
                         Fmt(p.expected_increments, 2) +
                         " increments per primary increment (at least " +
                         std::to_string(r.min_increments) + ")",
                     {{"expected_increments", p.expected_increments},
                      {"burden_discharge_s", p.burden_discharge_s},
                      {"turn_s", p.turn_s},
                      {"min_increments", r.min_increments}}));
  out.push_back(CheckCutterOverflow("primary_cutter_no_overflow", p.increment_kg,
                                    config.material.bulk_density_kg_per_m3, pc.capacity_m3, -1));
  out.push_back(CheckCutterOverflow(
      "vezin_cutter_no_overflow", p.peak_vezin_increment_kg, config.material.bulk_density_kg_per_m3,
      VezinCutterCapacityM3(config.vezin), -1, VezinCapacityText(config.vezin)));
  return out;
}

}  // namespace sampleline::plant
