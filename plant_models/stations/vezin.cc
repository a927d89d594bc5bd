#include "plant_models/stations/vezin.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "plant_models/stations/cycle_book.h"

namespace sampleline::plant {

VezinRotorSystem::VezinRotorSystem(const VezinGeometry& geometry, const RotorDynamics& dynamics)
    : geometry_(geometry),
      dynamics_(dynamics),
      enter_angle_rad_(geometry.enter_angle_rad()),
      leave_angle_rad_(geometry.leave_angle_rad()) {
  if (!(geometry_.aperture_m > 0.0 && geometry_.stream_width_m > 0.0 &&
        geometry_.lip_width_m >= 0.0 &&
        leave_angle_rad_ - enter_angle_rad_ < 2.0 * std::numbers::pi)) {
    throw std::invalid_argument(
        "vezin: aperture and stream width must be > 0, the aperture narrower than the "
        "diameter of the stream's inner edge, and the sector, its lips and the stream must "
        "fit in one turn together");
  }
}

kernel::IntegratorSettings VezinRotorSystem::settings() const {
  kernel::IntegratorSettings s;
  s.method = kernel::IntegratorSettings::Method::kAdams;
  s.linear_solver = kernel::IntegratorSettings::LinearSolver::kNone;
  s.relative_tolerance = 1e-10;
  s.absolute_tolerance = 1e-12;
  // At most ~0.1 rad per step at full speed: a periodic witness cannot cross twice.
  // The fastest the rotor can turn is the steady speed of the full drive.
  const double fastest =
      std::max(dynamics_.target_rad_per_s, dynamics_.full_drive_n_m / dynamics_.drag_n_m_s);
  s.max_step_s = 0.1 / std::max(fastest, 1e-3);
  s.max_steps = 1000000;
  return s;
}

void VezinRotorSystem::Derivatives(double /*t_s*/, std::span<const double> x,
                                   std::span<double> dx) const {
  const RotorState st = RotorState::Of(x);
  RotorState d;
  d.theta_rad = st.omega_rad_per_s;
  d.omega_rad_per_s = (drive_.drive_n_m - dynamics_.drag_n_m_s * st.omega_rad_per_s -
                       (drive_.brake_on ? dynamics_.brake_n_m : 0.0)) /
                      dynamics_.inertia_kg_m2;
  d.WriteTo(dx);
}

std::vector<kernel::Witness> VezinRotorSystem::witnesses() const {
  using kernel::CrossingDirection;
  return {{"leading_edge_enters_stream", CrossingDirection::kRising},
          {"trailing_edge_leaves_stream", CrossingDirection::kRising},
          {"sensor_sees_flag", CrossingDirection::kRising},
          {"rotor_stopped", CrossingDirection::kRising}};
}

void VezinRotorSystem::Witnesses(double /*t_s*/, std::span<const double> x,
                                 std::span<double> g) const {
  constexpr double kInactive = -1.0;
  const double theta = RotorState::Of(x).theta_rad;
  // sin(theta - a) rises through zero exactly when theta passes a (mod 2 pi) forwards.
  g[kEnters] = std::sin(theta - enter_angle_rad_);
  g[kLeaves] = std::sin(theta - leave_angle_rad_);
  g[kSensorSeesFlag] = drive_.sensor_armed ? std::sin(theta - geometry_.park_angle_rad) : kInactive;
  g[kStopped] = drive_.brake_on ? -RotorState::Of(x).omega_rad_per_s : kInactive;
}

// ---- The station -------------------------------------------------------------------------

Vezin::Vezin(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book,
             VezinFeed& feed, CutterPassModel& pass_model, Collector& collector,
             RejectReturn& rejects)
    : config_(config),
      sim_(simulator),
      book_(book),
      system_(VezinGeometry::FromConfig(config.vezin), RotorDynamics::FromConfig(config.vezin)),
      passes_(config, simulator, book, feed, pass_model, collector, rejects) {
  const VezinConfig& v = config.vezin;
  if (!(v.start_delay_s >= 0.0 && v.run_duration_s > 0.0 && v.sensor_timeout_s > 0.0)) {
    throw std::logic_error("vezin: start_delay must be >= 0, run_duration and sensor_timeout > 0");
  }
  ev_start_ = sim_.RegisterEventType("vezin.start_command");
  ev_stop_ = sim_.RegisterEventType("vezin.stop_command");
  ev_backup_stop_ = sim_.RegisterEventType("vezin.backup_stop");
  id_ = sim_.AddSubsystem(system_);
  passes_.set_rotor(id_);
  for (int w = 0; w < static_cast<int>(system_.witnesses().size()); ++w) {
    sim_.OnWitness(id_, w, [this, w](double /*t_s*/, std::span<double> x) { OnWitness(w, x); });
  }
  parked_theta_ = v.park_angle_rad;
  parked_coverage_ = system_.geometry().StreamCoverage(parked_theta_);
}

void Vezin::ScheduleStart(kernel::SimTime t, int cycle) {
  sim_.Schedule(t, ev_start_, [this, cycle] { Start(cycle); });
}

void Vezin::AddSensorMisses(int count) {
  sensor_misses_left_ += count;
  book_.Alarm("fault_injected", Severity::kInfo,
              "position sensor will miss the park flag " + std::to_string(count) + " time(s)",
              {{"count", count}});
}

void Vezin::RestartIntegration() {
  // The drive changed outside a crossing: CVODE restarts from the current state.
  const std::vector<double> x(sim_.State(id_).begin(), sim_.State(id_).end());
  sim_.SetState(id_, x);
}

void Vezin::ResolveTo(kernel::SimTime t) {
  passes_.ResolveTo(
      t, phase_ == Phase::kParked ? std::optional<double>(parked_coverage_) : std::nullopt);
}

void Vezin::Start(int cycle) {
  CycleRecord& rec = book_.at(cycle);
  const RotorDynamics& d = system_.dynamics();
  if (phase_ != Phase::kParked) {
    book_.Alarm("vezin_start_while_running", Severity::kAlarm,
                "vezin start for cycle " + std::to_string(cycle) + " while cycle " +
                    std::to_string(cycle_) + " has not parked",
                {{"cycle", cycle}});
    const int previous = cycle_;
    if (previous >= 0 && !book_.vezin_done(previous)) {
      passes_.EndCycle(previous);
      book_.MarkVezinDone(previous);
      book_.TryComplete(previous);
    }
    system_.set_drive({d.full_drive_n_m, false, false});
    RestartIntegration();
    sim_.Cancel(backup_event_);
  } else {
    ResolveTo(sim_.now());  // what fell while it stood
    const RotorState start{WrapAngle(parked_theta_), 0.0};
    double x0[RotorState::kSize];
    start.WriteTo(x0);
    system_.set_drive({d.full_drive_n_m, false, false});
    sim_.Activate(id_, x0);
    parked_coverage_ = 0.0;
    if (system_.geometry().StreamCoverage(parked_theta_) > 0.0) {
      passes_.Begin(start.theta_rad, start.omega_rad_per_s, system_.geometry());
    }
  }
  phase_ = Phase::kRunning;
  cycle_ = cycle;
  rec.vezin_start_s = sim_.now().seconds();
  book_.Notify([&](LineObserver& o) { o.OnVezinStart(sim_.now(), cycle); });
  sim_.ScheduleAfter(kernel::SimTime::FromSecondsRounded(config_.vezin.run_duration_s), ev_stop_,
                     [this] { Stop(); });
}

void Vezin::Stop() {
  if (phase_ != Phase::kRunning) return;
  RotorDrive drive = system_.drive();
  drive.drive_n_m = system_.dynamics().creep_drive_n_m;
  drive.sensor_armed = true;
  system_.set_drive(drive);
  RestartIntegration();
  phase_ = Phase::kStopping;
  book_.at(cycle_).vezin_stop_s = sim_.now().seconds();
  book_.Notify([&](LineObserver& o) { o.OnVezinStop(sim_.now(), cycle_); });
  backup_event_ =
      sim_.ScheduleAfter(kernel::SimTime::FromSecondsRounded(config_.vezin.sensor_timeout_s),
                         ev_backup_stop_, [this] { BackupStop(); });
}

void Vezin::Brake() {
  system_.set_drive({0.0, true, false});
  phase_ = Phase::kBraking;
}

void Vezin::BackupStop() {
  if (phase_ != Phase::kStopping) return;
  const RotorState st = RotorState::Of(sim_.State(id_));
  book_.Alarm("vezin_backup_stop", Severity::kCritical,
              "position sensor did not see the park flag within " +
                  std::to_string(config_.vezin.sensor_timeout_s) + " s: backup stop wherever it is",
              {{"cycle", cycle_}, {"angle_rad", WrapAngle(st.theta_rad)}});
  Brake();
  RestartIntegration();
}

void Vezin::OnWitness(int witness, std::span<double> x) {
  RotorState st = RotorState::Of(x);
  switch (witness) {
    case VezinRotorSystem::kEnters:
      if (!passes_.in_pass()) {
        ResolveTo(sim_.now());
        passes_.Begin(st.theta_rad, st.omega_rad_per_s, system_.geometry());
      }
      break;
    case VezinRotorSystem::kLeaves:
      if (passes_.in_pass()) passes_.Finish(st.theta_rad, st.omega_rad_per_s, cycle_);
      break;
    case VezinRotorSystem::kSensorSeesFlag:
      if (phase_ != Phase::kStopping) break;
      if (sensor_misses_left_ > 0) {
        --sensor_misses_left_;
        book_.Alarm("sensor_missed_flag", Severity::kAlarm,
                    "position sensor missed the park flag: the vezin keeps turning",
                    {{"cycle", cycle_}, {"angle_rad", WrapAngle(st.theta_rad)}});
        break;
      }
      Brake();
      sim_.Cancel(backup_event_);
      break;
    case VezinRotorSystem::kStopped: {
      st.omega_rad_per_s = 0.0;
      st.WriteTo(x);
      if (passes_.in_pass()) passes_.Finish(st.theta_rad, st.omega_rad_per_s, cycle_);
      ResolveTo(sim_.now());
      sim_.Deactivate(id_);
      phase_ = Phase::kParked;
      parked_theta_ = st.theta_rad;
      parked_coverage_ = system_.geometry().StreamCoverage(parked_theta_);
      const double angle = WrapAngle(parked_theta_);
      const int cycle = cycle_;
      CycleRecord& rec = book_.at(cycle);
      rec.vezin_park_s = sim_.now().seconds();
      rec.park_angle_rad = angle;
      if (parked_coverage_ > 0.0) {
        book_.Alarm(
            "vezin_parked_in_stream", Severity::kAlarm,
            "vezin parked with its cutter in the stream: what falls now goes partly to "
            "the sample",
            {{"cycle", cycle}, {"angle_rad", angle}, {"stream_coverage", parked_coverage_}});
      }
      book_.Notify([&](LineObserver& o) { o.OnVezinPark(sim_.now(), cycle, angle); });
      passes_.EndCycle(cycle);
      book_.MarkVezinDone(cycle);
      book_.TryComplete(cycle);
      break;
    }
    default:
      break;
  }
}

void Vezin::PublishState() const {
  StationStateEvent e;
  e.time = sim_.now();
  e.station = "vezin";
  const bool active = sim_.IsActive(id_);
  const RotorState st = active ? RotorState::Of(sim_.State(id_)) : RotorState{};
  e.position = WrapAngle(active ? st.theta_rad : parked_theta_);
  e.speed = active ? st.omega_rad_per_s : 0.0;
  switch (phase_) {
    case Phase::kParked:
      e.mode = StationMode::kParked;
      break;
    case Phase::kRunning:
      e.mode =
          e.speed < (1.0 - book_.timing().speed_tolerance) * system_.dynamics().target_rad_per_s
              ? StationMode::kAccelerating
              : StationMode::kRunning;
      break;
    default:
      e.mode = StationMode::kStopping;
  }
  book_.Notify([&](LineObserver& o) { o.OnStationState(e); });
}

}  // namespace sampleline::plant
