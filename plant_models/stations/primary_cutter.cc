#include "plant_models/stations/primary_cutter.h"

#include <algorithm>
#include <stdexcept>

#include "plant_models/extraction.h"
#include "plant_models/per_class.h"
#include "plant_models/stations/cycle_book.h"

namespace sampleline::plant {

using Mode = PrimaryDrive::Mode;

// ---- The continuous system ---------------------------------------------------------------

PrimaryCutterSystem::PrimaryCutterSystem(const PrimaryKinematics& kinematics) : k_(kinematics) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("primary cutter: ") + what);
  };
  require(k_.speed_m_per_s > 0.0, "speed must be > 0");
  require(k_.aperture_m > 0.0, "aperture must be > 0");
  require(k_.stream_width_m > 0.0, "stream width must be > 0");
  require(k_.clearance_m >= 0.0, "park clearance must be >= 0");
  require(k_.acceleration_m_per_s2 > 0.0 && k_.deceleration_m_per_s2 > 0.0,
          "acceleration and deceleration must be > 0");
}

kernel::IntegratorSettings PrimaryCutterSystem::settings() const {
  kernel::IntegratorSettings s;
  s.method = kernel::IntegratorSettings::Method::kAdams;
  s.linear_solver = kernel::IntegratorSettings::LinearSolver::kNone;
  s.relative_tolerance = 1e-10;
  s.absolute_tolerance = 1e-12;
  // A step never spans more than a fraction of the aperture, so the piecewise-linear
  // overlap is integrated accurately across its kinks.
  s.max_step_s = 0.02;
  return s;
}

void PrimaryCutterSystem::Derivatives(double /*t_s*/, std::span<const double> x,
                                      std::span<double> dx) const {
  const PrimaryState st = PrimaryState::Of(x);
  PrimaryState d;
  d.s_m = st.v_m_per_s;
  switch (drive_.mode) {
    case Mode::kAccelerating:
      d.v_m_per_s = k_.acceleration_m_per_s2;
      break;
    case Mode::kBraking:
      d.v_m_per_s = -k_.deceleration_m_per_s2;
      break;
    default:
      d.v_m_per_s = 0.0;
  }
  d.c_s = k_.OverlapFraction(st.s_m);
  d.WriteTo(dx);
}

std::vector<kernel::Witness> PrimaryCutterSystem::witnesses() const {
  using kernel::CrossingDirection;
  return {{"leading_edge_enters_stream", CrossingDirection::kRising},
          {"trailing_edge_leaves_stream", CrossingDirection::kRising},
          {"reaches_full_speed", CrossingDirection::kRising},
          {"begins_braking", CrossingDirection::kRising},
          {"arrives_at_park", CrossingDirection::kRising},
          {"at_stream_centre", CrossingDirection::kRising}};
}

void PrimaryCutterSystem::Witnesses(double /*t_s*/, std::span<const double> x,
                                    std::span<double> g) const {
  constexpr double kInactive = -1.0;  // a witness of another mode never crosses
  const Mode mode = drive_.mode;
  const PrimaryState st = PrimaryState::Of(x);
  const double s = st.s_m;
  const double v = st.v_m_per_s;
  g[kEntersStream] = s - k_.enter_s_m();
  g[kLeavesStream] = s - k_.leave_s_m();
  g[kFullSpeed] = mode == Mode::kAccelerating ? v - k_.speed_m_per_s : kInactive;
  g[kBeginsBraking] = (mode == Mode::kAccelerating || mode == Mode::kCruising)
                          ? v * v / (2.0 * k_.deceleration_m_per_s2) - (k_.travel_m() - s)
                          : kInactive;
  g[kArrivesAtPark] = mode == Mode::kBraking ? -v : kInactive;
  g[kAtStreamCentre] =
      (drive_.stall_armed && mode != Mode::kStalled) ? s - k_.centre_s_m() : kInactive;
}

// ---- The station -------------------------------------------------------------------------

PrimaryCutter::PrimaryCutter(const LineConfig& config, kernel::Simulator& simulator,
                             CycleBook& book, FeedStation& feed)
    : config_(config),
      sim_(simulator),
      book_(book),
      feed_(feed),
      system_(PrimaryKinematics::FromConfig(config)),
      bucket_kg_(Zeros(config.material.classes.size())) {
  const PrimaryCutterConfig& p = config.primary;
  if (!(p.cut_interval_s > 0.0 && p.first_cut_s >= 0.0 && p.discharge_delay_s >= 0.0 &&
        p.discharge_duration_s >= 0.0 && p.capacity_m3 > 0.0)) {
    throw std::logic_error(
        "primary cutter: cut_interval and capacity must be > 0, first_cut, discharge_delay and "
        "discharge_duration >= 0");
  }
  ev_cut_ = sim_.RegisterEventType("primary_cutter.cut_command");
  ev_lay_ = sim_.RegisterEventType("sample_belt_1.burden_laid");
  ev_stall_end_ = sim_.RegisterEventType("primary_cutter.stall_end");
  id_ = sim_.AddSubsystem(system_);
  for (int w = 0; w < static_cast<int>(system_.witnesses().size()); ++w) {
    sim_.OnWitness(id_, w, [this, w](double t_s, std::span<double> x) { OnWitness(w, t_s, x); });
  }
}

void PrimaryCutter::ScheduleCut(kernel::SimTime t, int cycle) {
  sim_.Schedule(t, ev_cut_, [this, cycle] { Cut(cycle); });
}

void PrimaryCutter::SetDrive(Mode mode) {
  PrimaryDrive d = system_.drive();
  d.mode = mode;
  system_.set_drive(d);
}

void PrimaryCutter::RestartIntegration() {
  // The drive changed outside a crossing: CVODE restarts from the current state.
  const std::vector<double> x(sim_.State(id_).begin(), sim_.State(id_).end());
  sim_.SetState(id_, x);
}

double PrimaryCutter::TakeInterceptedSeconds() {
  if (!cutting_) return 0.0;
  const double c = PrimaryState::Of(sim_.State(id_)).c_s;
  const double dc = c - c_bank_;
  c_bank_ = c;
  return dc;
}

double PrimaryCutter::InterceptedSeconds() const {
  return cutting_ ? PrimaryState::Of(sim_.State(id_)).c_s - c_bank_ : 0.0;
}

void PrimaryCutter::Receive(const PerClass& kg) { plant::AddTo(bucket_kg_, kg); }

void PrimaryCutter::Cut(int cycle) {
  CycleRecord& rec = book_.at(cycle);
  if (cutting_) {
    book_.Alarm("primary_cut_skipped", Severity::kAlarm,
                "cut " + std::to_string(cycle) + " commanded while cut " +
                    std::to_string(cut_cycle_) + " is still under way",
                {{"cycle", cycle}});
    book_.MarkBurdenGone(cycle);
    return;
  }
  feed_.Bank();
  cutting_ = true;
  cut_cycle_ = cycle;
  c_bank_ = 0.0;
  rec.cut = true;
  rec.primary.cycle = cycle;
  rec.primary.direction = cycle % 2 == 0 ? +1 : -1;
  rec.primary.start_s = sim_.now().seconds();
  system_.set_drive({Mode::kAccelerating, stall_pending_});
  double x0[PrimaryState::kSize];
  PrimaryState{}.WriteTo(x0);
  sim_.Activate(id_, x0);
}

void PrimaryCutter::ArmStall(double duration_s) {
  stall_pending_ = true;
  stall_duration_s_ = duration_s;
  if (cutting_ && PrimaryState::Of(sim_.State(id_)).s_m < system_.kinematics().centre_s_m()) {
    PrimaryDrive d = system_.drive();
    d.stall_armed = true;
    system_.set_drive(d);
    RestartIntegration();
  }
}

void PrimaryCutter::OnWitness(int witness, double t_s, std::span<double> x) {
  CycleRecord& rec = book_.at(cut_cycle_);
  PrimaryState st = PrimaryState::Of(x);
  switch (witness) {
    case PrimaryCutterSystem::kEntersStream:
      rec.primary.enter_s = t_s;
      rec.primary.speed_enter_m_per_s = st.v_m_per_s;
      break;
    case PrimaryCutterSystem::kLeavesStream:
      rec.primary.leave_s = t_s;
      rec.primary.speed_leave_m_per_s = st.v_m_per_s;
      break;
    case PrimaryCutterSystem::kFullSpeed:
      st.v_m_per_s = system_.kinematics().speed_m_per_s;
      st.WriteTo(x);
      SetDrive(Mode::kCruising);
      rec.full_speed_s = t_s;
      break;
    case PrimaryCutterSystem::kBeginsBraking:
      SetDrive(Mode::kBraking);
      rec.braking_s = t_s;
      break;
    case PrimaryCutterSystem::kArrivesAtPark:
      Park(t_s, x);
      break;
    case PrimaryCutterSystem::kAtStreamCentre: {
      st.v_m_per_s = 0.0;
      st.WriteTo(x);
      system_.set_drive({Mode::kStalled, false});
      stall_pending_ = false;
      rec.primary.stalled = true;
      book_.Alarm(
          "primary_stall", Severity::kAlarm,
          "primary cutter stalled in the stream for " + std::to_string(stall_duration_s_) + " s",
          {{"cycle", cut_cycle_}, {"position_m", st.s_m}, {"duration_s", stall_duration_s_}});
      sim_.ScheduleAfter(kernel::SimTime::FromSecondsRounded(stall_duration_s_), ev_stall_end_,
                         [this] {
                           if (!cutting_) return;
                           SetDrive(Mode::kAccelerating);
                           RestartIntegration();
                           book_.Alarm("primary_stall_cleared", Severity::kInfo,
                                       "primary cutter moving again", {{"cycle", cut_cycle_}});
                         });
      break;
    }
    default:
      break;
  }
}

void PrimaryCutter::Park(double t_s, std::span<double> x) {
  CycleRecord& rec = book_.at(cut_cycle_);
  // The handler's state is the integrator's at the crossing, so the bank reads this c.
  feed_.Bank();
  PrimaryState st = PrimaryState::Of(x);
  st.v_m_per_s = 0.0;
  st.s_m = system_.kinematics().travel_m();
  st.WriteTo(x);
  sim_.Deactivate(id_);
  cutting_ = false;
  // The bucket holds capacity_m3; the excess spills back into the main stream.
  const double held = Sum(bucket_kg_);
  const double capacity_kg = config_.primary.capacity_m3 * config_.material.bulk_density_kg_per_m3;
  if (held > capacity_kg) {
    const PerClass spill = Scaled(bucket_kg_, 1.0 - capacity_kg / held);
    for (std::size_t j = 0; j < spill.size(); ++j) bucket_kg_[j] -= spill[j];
    feed_.ReturnToMainStream(spill);
    book_.Alarm("primary_cutter_overflow", Severity::kAlarm,
                "primary increment exceeded the cutter's volume; the excess spilled to the mill "
                "feed",
                {{"cycle", cut_cycle_},
                 {"increment_kg", held},
                 {"capacity_kg", capacity_kg},
                 {"spilled_kg", Sum(spill)}});
  }
  rec.primary.time = sim_.now();
  rec.primary.end_s = t_s;
  rec.primary.increment_kg = bucket_kg_;
  rec.primary.constant_speed = !rec.primary.stalled && rec.full_speed_s &&
                               *rec.full_speed_s <= rec.primary.enter_s && rec.braking_s &&
                               *rec.braking_s >= rec.primary.leave_s;
  rec.lot_kg = bucket_kg_;
  if (!rec.primary.constant_speed) {
    book_.Alarm("primary_not_constant_speed", Severity::kWarning,
                "primary cutter was not at full speed across the whole stream: biased increment",
                {{"cycle", cut_cycle_},
                 {"speed_enter_m_per_s", rec.primary.speed_enter_m_per_s},
                 {"speed_leave_m_per_s", rec.primary.speed_leave_m_per_s}});
  }
  chute_.push_back({cut_cycle_, bucket_kg_});
  bucket_kg_ = Zeros(bucket_kg_.size());
  const int cycle = cut_cycle_;
  const kernel::SimTime lay = std::max(
      sim_.now(),
      kernel::SimTime::FromSecondsRounded(rec.primary.leave_s + config_.primary.discharge_delay_s +
                                          config_.primary.discharge_duration_s));
  sim_.Schedule(lay, ev_lay_, [this, cycle] { Discharge(cycle); });
  book_.Notify([&](LineObserver& o) { o.OnPrimaryCut(rec.primary); });
}

void PrimaryCutter::Discharge(int cycle) {
  auto it = std::find_if(chute_.begin(), chute_.end(),
                         [cycle](const ChuteLoad& l) { return l.cycle == cycle; });
  if (it == chute_.end()) throw std::logic_error("primary cutter: discharge without a load");
  const PerClass kg = it->kg;
  chute_.erase(it);
  if (!discharge_) throw std::logic_error("primary cutter: discharge port not connected");
  discharge_(cycle, kg);
}

void PrimaryCutter::AddTo(MassBalance& b) const {
  const double dc = InterceptedSeconds();
  const PerClass& flow = feed_.flow();
  for (std::size_t j = 0; j < bucket_kg_.size(); ++j) {
    b.primary_cutter_kg[j] += bucket_kg_[j];
    b.primary_cutter_kg[j] += flow[j] * dc;
  }
  for (const ChuteLoad& load : chute_) plant::AddTo(b.primary_cutter_kg, load.kg);
}

void PrimaryCutter::PublishState() const {
  StationStateEvent e;
  e.time = sim_.now();
  e.station = "primary_cutter";
  const PrimaryKinematics& k = system_.kinematics();
  // The state is read only while cutting (before the first cut there is none).
  const PrimaryState st = cutting_ ? PrimaryState::Of(sim_.State(id_)) : PrimaryState{};
  const int direction = cut_cycle_ % 2 == 0 ? +1 : -1;
  // Position from park A; a cut in direction -1 runs from park B back to park A.
  const double s = cutting_ ? st.s_m : (cut_cycle_ < 0 ? 0.0 : k.travel_m());
  e.position = direction > 0 ? s : k.travel_m() - s;
  e.speed = cutting_ ? direction * st.v_m_per_s : 0.0;
  if (!cutting_) {
    e.mode = StationMode::kParked;
  } else {
    switch (system_.drive().mode) {
      case Mode::kAccelerating:
        e.mode = StationMode::kAccelerating;
        break;
      case Mode::kCruising:
        e.mode = StationMode::kRunning;
        break;
      case Mode::kBraking:
        e.mode = StationMode::kStopping;
        break;
      default:
        e.mode = StationMode::kFault;
    }
  }
  book_.Notify([&](LineObserver& o) { o.OnStationState(e); });
}

}  // namespace sampleline::plant
