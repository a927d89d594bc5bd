#include "twin/run_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "messaging/channels.h"
#include "messaging/codec.h"
#include "plant_models/checks/checks.h"
#include "plant_models/pile/segregation.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "twin/state_sampling.h"

namespace sampleline::twin {

namespace {

// Stations sampled at each state sample (primary cutter, vezin, belts 1 and 2).
constexpr int kStations = 4;
// Events of a cycle besides the vezin's pass samples: cut, vezin start, stop and park,
// the discharge, lay, transfer and pile events, the cycle's end. Counted from the event
// types line.cc schedules; 20 is an upper bound of what one cycle schedules.
constexpr double kEventsPerCycle = 20.0;
// Log bytes of a cycle's own messages (primary cut, two pile profiles, three vezin phases,
// the cycle summary) and of one vezin increment (vezin cut + increment result), measured
// in the log of scenarios/cds_original.yaml (5 classes: 3780 B and 354 B; the cycle's 70 B
// more since issue 27 gave the two speed checks a full_speed_min_m_per_s figure, 4 + 22 + 8 B
// each, and a failing check's text names the setting that clears it); their per-class
// arrays dominate, so they are scaled by classes / 5.
constexpr double kCycleBytes5 = 3850.0, kIncrementBytes5 = 354.0;
// Event-log header of each event: magic, event number, timestamp, channel and data length.
constexpr double kLogHeaderBytes = 28.0;
// Free space kept beyond the log, for results.json, increments.csv and report.html
// (cds_original: 243 kB with 3 replicates; 64 MB leaves room for 1000 replicates).
constexpr double kResultsMarginBytes = 64e6;
// The default segregation grid's state size (40 cells x 10 layers x 5 classes): a pile
// step's work scales with the state size relative to it.
constexpr double kPileStateDefault = 40.0 * 10.0 * 5.0;
// One estimated rotor step in default-pile steps, measured here (CPU time, with the
// compiled vector operations of kernel/serial_vector_ops.h; docs/performance.md): a
// default pile step 0.044 ms (segregation_bench TripOriginal: 12.2 ms for 280 steps); the
// rotor of budget_rotor_stiff_100_cycles.yaml (drag 100 N m s, inertia 0.01 kg m^2) runs one
// cycle in 1.08 s for 1.26e6 estimated steps, 0.86 us each: 1/51.
constexpr double kRotorStepWork = 1.0 / 51.0;
// The kernel's time resolution: no period is shorter (plant_models/stations/line.cc, Duration).
constexpr double kTickS = 1e-6;

std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Bytes of one station-state message of `station` in the log (header, channel, message).
double StateMessageBytes(const messaging::Channels& channels, const std::string& station) {
  plant::StationStateEvent e;
  e.station = station;
  e.mode = plant::StationMode::kAccelerating;  // the longest mode name
  return kLogHeaderBytes + static_cast<double>(channels.StationState(station).size()) +
         static_cast<double>(messaging::ToMessage(e).getEncodedSize());
}

double StatusMessageBytes(const messaging::Channels& channels) {
  const messaging::lcmt::twin_status_t m{};
  return kLogHeaderBytes + static_cast<double>(channels.TwinStatus().size()) +
         static_cast<double>(m.getEncodedSize());
}

// Where the simulated time (the line's horizon) comes from, by its largest part.
std::pair<std::string, std::string> TimeCause(const plant::LineConfig& c, double tail_s) {
  const double first = c.primary.first_cut_s;
  const double interval = std::max(0, c.cycles - 1) * c.primary.cut_interval_s;
  const double window = c.vezin.start_delay_s + c.vezin.run_duration_s;
  double faults = 0.0;
  for (const auto& f : c.faults) faults += f.duration_s;
  const std::vector<std::pair<double, std::pair<std::string, std::string>>> parts = {
      {first, {"primary.first_cut_s = " + Sci(first) + " s", "primary.first_cut_s"}},
      {interval,
       {"cycles - 1 = " + std::to_string(c.cycles - 1) + " x primary.cut_interval_s",
        "cycles, primary.cut_interval_s"}},
      {window,
       {"vezin.delay_s + vezin.run_s = " + Sci(window) + " s", "vezin.delay_s, vezin.run_s"}},
      {tail_s,
       {"the burden's travel on the belts (" + Sci(tail_s) + " s after the cut)",
        "belts.belt_1.speed_cm_per_s, belts.belt_2.speed_cm_per_s, belts.belt_1.length_m, "
        "belts.belt_2.length_m"}},
      {faults, {"fault durations (" + Sci(faults) + " s)", "faults"}},
  };
  const auto it = std::max_element(parts.begin(), parts.end(),
                                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return it->second;
}

// Pile segregation steps of one cycle: the stability limit of explicit Adams, h <= 1 /
// lambda, with lambda the circulation's transport rate across one cell, u / dx, u = ratio *
// shear rate * flowing-layer depth (segregation.h). Percolation and diffusion are slower at
// every grid the schema allows with the defaults (docs/reliability.md). Measured against
// PileSegregation::cvode_steps(): the real count is 1.5 to 3.4 times this.
double PileStepsPerCycle(const plant::LineConfig& c, const plant::CyclePrediction& p) {
  const auto& seg = c.belts.segregation;
  if (!seg.enabled) return 0.0;
  const plant::SegregationParameters params =
      plant::PileSegregation::ResolveParameters(seg, c.material);
  const plant::SegregationOptions options;
  const double v1 = c.belts.belt_1.speed_m_per_s, v2 = c.belts.belt_2.speed_m_per_s;
  const double tan_repose = std::tan(c.material.repose_angle_rad);
  // The burden on belt 1: two half cones of radius r joined by a ridge drawn out by the
  // belt during the discharge (plant_models/config.h); on belt 2 stretched by v2 / v1.
  const double length_1 = p.burden_length_belt_1_m;
  const double ridge = v1 * c.primary.discharge_duration_s;
  const double height_1 = std::max(0.0, 0.5 * (length_1 - ridge)) * tan_repose;
  const double stretch = v2 / v1;
  const double nx = seg.grid_cells;
  struct Phase {
    double length_m, height_m, shear, ratio, duration_s;
    bool pour;  // a pour runs at most once down the slope (PourRunTime)
  };
  const double ride_1 = (c.belts.belt_1.length_m + p.burden_length_belt_1_m) / v1;
  const double ride_2 = (c.belts.belt_2.length_m + length_1 * stretch) / v2;
  const Phase phases[] = {
      {length_1, height_1, params.transfer_shear_rate_1_per_s, options.pour_surface_speed_ratio,
       c.primary.discharge_duration_s, true},
      {length_1, height_1, params.belt_shear_rate_1_per_s, options.belt_surface_speed_ratio, ride_1,
       false},
      {length_1 * stretch, height_1 / stretch, params.transfer_shear_rate_1_per_s,
       options.pour_surface_speed_ratio, c.belts.transfer_time_s, true},
      {length_1 * stretch, height_1 / stretch, params.belt_shear_rate_1_per_s,
       options.belt_surface_speed_ratio, ride_2, false},
  };
  double steps = 0.0;
  for (const Phase& ph : phases) {
    if (!(ph.length_m > 0.0)) continue;  // no burden (no increment): nothing to integrate
    const double depth = options.flowing_layer_fraction * ph.height_m;
    const double speed = ph.ratio * ph.shear * depth;
    const double rate = speed * nx / ph.length_m;  // 1/s
    double t = ph.duration_s;
    if (ph.pour && speed > 0.0) t = std::min(t, ph.height_m / tan_repose / speed);
    const double s = rate * t;
    if (!(s <= 0.0)) steps += s;  // a NaN stays NaN and is refused
  }
  return steps * (nx * seg.grid_layers * static_cast<double>(c.material.classes.size())) /
         kPileStateDefault;
}

// Vezin rotor steps of one cycle: CVODE's step is at most 0.1 rad at the fastest speed
// (VezinRotorSystem::settings) and, explicit Adams, at most 1 / (drag / inertia).
double RotorStepsPerCycle(const plant::LineConfig& c, double turn_s) {
  const auto& v = c.vezin;
  const double target = v.cutter_speed_m_per_s / plant::CutterSpeedRadiusM(v);
  const double drive = v.drive_torque_n_m > 0.0 ? v.drive_torque_n_m : v.rotor_drag_n_m_s * target;
  const double fastest = std::max(target, drive / v.rotor_drag_n_m_s);
  const double rate = std::max(fastest / 0.1, v.rotor_drag_n_m_s / v.rotor_inertia_kg_m2);
  // Running, then creeping to the flag (at most a turn at creep speed) or the timeout.
  const double active_s =
      v.run_duration_s +
      std::min(v.sensor_timeout_s, turn_s / std::max(v.creep_speed_fraction, 1e-9));
  return rate * active_s * kRotorStepWork;
}

// What every estimate below starts from: the line's horizon, its cycles and turns, the
// predicted cycle (a whole turn in the stream when it cannot be predicted) and the text
// that names what sets the horizon.
struct EstimateBasis {
  double reps = 1.0;
  double t = 0.0;  // s simulated per replicate
  double cycles = 0.0;
  double turn_s = 0.0;
  plant::CyclePrediction p;
  bool predicted = true;
  std::string time_text, time_keys, sim_text;
  double samples = 0.0;  // state samples per station and replicate
  double turns = 0.0;    // vezin turns per cycle, at most
};

EstimateBasis Basis(const plant::LineConfig& c, double simulated_s, int replicates) {
  EstimateBasis b;
  b.reps = replicates;
  b.t = simulated_s;
  b.cycles = c.cycles;
  b.turn_s =
      2.0 * std::numbers::pi * plant::CutterSpeedRadiusM(c.vezin) / c.vezin.cutter_speed_m_per_s;
  try {
    b.p = plant::PredictCycle(c);
  } catch (const std::invalid_argument&) {
    b.predicted = false;
    b.p.pass_duration_s = b.turn_s;  // at most a whole turn in the stream
  }
  const double tail_s = b.predicted ? b.p.tail_after_cut_s : 0.0;
  std::tie(b.time_text, b.time_keys) = TimeCause(c, tail_s);
  b.sim_text = Sci(b.t) + " s simulated (set mainly by " + b.time_text + ")";
  b.samples = c.state_sample_period_s > 0.0 ? b.t / std::max(c.state_sample_period_s, kTickS) : 0.0;
  b.turns = (c.vezin.run_duration_s + c.vezin.sensor_timeout_s) / b.turn_s + 1.0;
  return b;
}

// Events (per replicate, then all replicates).
void EstimateEvents(const plant::LineConfig& c, const EstimateBasis& b, RunEstimate* est) {
  const double feed = b.t / std::max(c.feed.feed_update_period_s, kTickS);
  const double motion_period = std::max(c.vezin.pass_motion_sample_period_s, kTickS);
  const double motion = b.cycles * b.turns * (b.p.pass_duration_s / motion_period + 2.0);
  const double fixed = b.cycles * kEventsPerCycle;
  est->state_samples = b.samples * kStations * b.reps;
  est->events.value = (feed + b.samples + motion + fixed) * b.reps;
  if (b.samples >= feed && b.samples >= motion) {
    est->events.dominant = "state samples: " + b.sim_text +
                           " / state_sample_period_s = " + Sci(c.state_sample_period_s) + " s";
    est->events.keys = "state_sample_period_s, " + b.time_keys;
  } else if (motion >= feed) {
    est->events.dominant = "vezin pass samples: cycles " + Sci(b.cycles) + " x " + Sci(b.turns) +
                           " turns (vezin.run_s / turn time) x " +
                           Sci(b.p.pass_duration_s / motion_period) + " samples per pass";
    est->events.keys = "cycles, vezin.run_s, vezin.cutter_speed_cm_per_s";
  } else {
    est->events.dominant =
        "feed steps: " + b.sim_text + " / " + Sci(c.feed.feed_update_period_s) + " s";
    est->events.keys = b.time_keys;
  }
  if (b.reps > 1) est->events.keys += ", replicates";
}

// Log bytes (upper bound of what the publisher writes).
void EstimateLogBytes(const scenarios::Scenario& scenario, const EstimateBasis& b, bool live,
                      RunEstimate* est) {
  const plant::LineConfig& c = scenario.line;
  const messaging::Channels channels;
  double state_bytes = 0.0;
  for (const std::string& s : {std::string("primary_cutter"), std::string("vezin"),
                               c.belts.belt_1.name, c.belts.belt_2.name}) {
    state_bytes += StateMessageBytes(channels, s);
  }
  const double class_scale = std::max(1.0, static_cast<double>(c.material.classes.size()) / 5.0);
  // Every pass that meets mass is logged, the landing kernel's thin tails included.
  const double increments = std::min(
      b.turns,
      b.predicted ? (b.p.material_discharge_s + b.p.pass_duration_s) / b.p.turn_s + 2.0 : b.turns);
  const double state_total = b.samples * state_bytes;
  const double status_s = StatusPeriodS(scenario, live);
  // One status per period, the first one and the last (at the run's end).
  const double status_total = (b.t / status_s + 2.0) * StatusMessageBytes(channels);
  const double cycle_total =
      b.cycles * class_scale * (kCycleBytes5 + increments * kIncrementBytes5);
  est->log_bytes.value = (state_total + status_total + cycle_total) * b.reps;
  if (state_total >= status_total && state_total >= cycle_total) {
    est->log_bytes.dominant = "station-state messages: " + Sci(b.samples) + " samples x " +
                              std::to_string(kStations) + " stations (" + b.sim_text +
                              " / state_sample_period_s)";
    est->log_bytes.keys = "state_sample_period_s, " + b.time_keys;
  } else if (status_total >= cycle_total) {
    est->log_bytes.dominant = "status messages: " + b.sim_text + " / " + Sci(status_s) + " s";
    est->log_bytes.keys = b.time_keys;
  } else {
    est->log_bytes.dominant = "per-cycle messages: " + Sci(b.cycles) + " cycles";
    est->log_bytes.keys = "cycles";
  }
  if (b.reps > 1) est->log_bytes.keys += ", replicates";
}

// ODE work, in default-pile steps.
void EstimateOdeWork(const plant::LineConfig& c, const EstimateBasis& b, RunEstimate* est) {
  const double rotor = RotorStepsPerCycle(c, b.turn_s) * b.cycles;
  const double pile = b.predicted ? PileStepsPerCycle(c, b.p) * b.cycles : 0.0;
  est->ode_work.value = (rotor + pile) * b.reps;
  if (rotor >= pile) {
    est->ode_work.dominant =
        "vezin rotor: time constant vezin.rotor.inertia_kg_m2 / "
        "vezin.rotor.drag_n_m_s = " +
        Sci(c.vezin.rotor_inertia_kg_m2 / c.vezin.rotor_drag_n_m_s) + " s over " +
        Sci(c.vezin.run_duration_s) + " s of vezin.run_s";
    est->ode_work.keys = "vezin.rotor.drag_n_m_s, vezin.rotor.inertia_kg_m2, vezin.run_s, cycles";
  } else {
    est->ode_work.dominant = "pile segregation: grid " +
                             std::to_string(c.belts.segregation.grid_cells) + " x " +
                             std::to_string(c.belts.segregation.grid_layers) +
                             ", shear rates and the ride time on "
                             "the belts";
    est->ode_work.keys =
        "belts.segregation.grid_cells, belts.segregation.grid_layers, "
        "belts.segregation.belt_shear_rate_1_per_s, belts.belt_1.speed_cm_per_s, "
        "belts.belt_2.speed_cm_per_s, cycles";
  }
  if (b.reps > 1) est->ode_work.keys += ", replicates";
}

}  // namespace

RunEstimate EstimateRun(const scenarios::Scenario& scenario_as_given, const RunCaps& caps) {
  // As the run will run: without state samples when they are off (twin/state_sampling.h).
  const scenarios::Scenario scenario = WithStateSampling(scenario_as_given, caps.live);
  const plant::LineConfig& c = scenario.line;
  RunEstimate est;
  est.replicates = std::max(1, scenario.replicates);
  {
    // The line's own horizon (its constructor validates the configuration).
    kernel::Simulator sim(c.seed);
    plant::GeometricPassModel pass;
    const plant::SamplingLine line(c, sim, pass);
    est.simulated_s = line.Horizon().seconds();
  }
  const EstimateBasis basis = Basis(c, est.simulated_s, est.replicates);
  EstimateEvents(c, basis, &est);
  if (caps.logging) EstimateLogBytes(scenario, basis, caps.live, &est);
  EstimateOdeWork(c, basis, &est);
  return est;
}

void CheckRunBudget(const scenarios::Scenario& scenario, const RunCaps& caps) {
  RunEstimate est;
  try {
    est = EstimateRun(scenario, caps);
  } catch (const std::invalid_argument& e) {
    throw scenarios::ScenarioError(scenario.source, 0, 0, "", "", e.what(), "");
  }
  auto refuse = [&](const EstimateTerm& term, const std::string& what, double cap,
                    const std::string& flag, double scale) {
    // NaN or infinite estimates are refused too (`!(a <= b)`).
    if (term.value <= cap) return;
    throw scenarios::ScenarioError(scenario.source, 0, 0, term.keys,
                                   "estimate " + Sci(term.value / scale) + " " + what,
                                   "run budget exceeded: " + term.dominant,
                                   "at most " + Sci(cap / scale) + " " + what + " (" + flag + ")");
  };
  refuse(est.events, "events", caps.max_events, "--max-events", 1.0);
  if (caps.logging) refuse(est.log_bytes, "MB of LCM log", caps.max_log_bytes, "--max-log-mb", 1e6);
  refuse(est.ode_work, "ODE work (default-pile steps)", caps.max_ode_work, "--max-ode-work", 1.0);
}

void CheckSweepBudget(const scenarios::SweepSpec& spec, const RunCaps& caps) {
  RunCaps sweep_caps = caps;
  sweep_caps.logging = false;
  for (const double value : spec.values) {
    scenarios::Scenario point = spec.base;
    scenarios::SetParameter(point, spec.parameter, value, spec.source);
    point.replicates = spec.replicates;
    point.source = spec.source + " (" + spec.parameter + " = " + Sci(value) + ")";
    CheckRunBudget(point, sweep_caps);
  }
}

void CheckFreeDisk(const std::filesystem::path& dir, const RunEstimate& estimate,
                   const RunCaps& caps) {
  std::error_code ec;
  const std::filesystem::space_info space = std::filesystem::space(dir, ec);
  if (ec) return;  // no figure (e.g. a special file system): the log cap still holds
  const double log = caps.logging ? std::min(estimate.log_bytes.value, caps.max_log_bytes) : 0.0;
  const double need = log + kResultsMarginBytes;
  if (static_cast<double>(space.available) < need) {
    throw std::runtime_error("not enough free disk space in " + dir.string() + ": " +
                             Sci(static_cast<double>(space.available) / 1e6) + " MB free, " +
                             Sci(need / 1e6) + " MB needed (estimated log " + Sci(log / 1e6) +
                             " MB, at most --max-log-mb, + " + Sci(kResultsMarginBytes / 1e6) +
                             " MB for the results)");
  }
}

void EventCap::OnEvent(const kernel::EventRecord& /*event*/) {
  ++events_;
  if (static_cast<double>(events_) > max_events_) {
    throw CapReached("event cap reached: " + Sci(max_events_) +
                     " events (--max-events); the run stopped here, what was recorded is kept");
  }
}

}  // namespace sampleline::twin
