#include "kernel/simulator.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>

namespace sampleline::kernel {
namespace {

bool StopRequested(const RunOptions& options) {
  return options.stop != nullptr && options.stop->load(std::memory_order_relaxed);
}

}  // namespace

struct Simulator::Subsystem {
  const ContinuousSystem* system = nullptr;
  std::vector<Witness> witnesses;
  std::vector<EventTypeId> witness_types;
  std::vector<WitnessHandler> handlers;
  std::unique_ptr<CvodeIntegrator> integrator;
  std::vector<double> last_state;  // readable after Deactivate
  double last_time_s = 0.0;
  bool active = false;
  // Continuous phase scratch: the state at the phase's start, for a redo.
  double snapshot_t_s = 0.0;
  std::vector<double> snapshot_x;
  AdvanceResult last_advance;
};

Simulator::Simulator(std::uint64_t seed) : random_(seed) {}
Simulator::~Simulator() = default;

EventTypeId Simulator::RegisterEventType(std::string name, int priority) {
  return queue_.RegisterType({std::move(name), priority});
}

EventId Simulator::Schedule(SimTime time, EventTypeId type, EventHandler handler) {
  if (time < now_) {
    throw std::invalid_argument("Simulator::Schedule: event '" + queue_.type(type).name + "' at " +
                                ToString(time) + " is before now (" + ToString(now_) + ")");
  }
  return queue_.Schedule(time, type, std::move(handler));
}

EventId Simulator::ScheduleAfter(SimTime delay, EventTypeId type, EventHandler handler) {
  return Schedule(now_ + delay, type, std::move(handler));
}

bool Simulator::Reschedule(EventId id, SimTime time) {
  if (time < now_) {
    throw std::invalid_argument("Simulator::Reschedule: " + ToString(time) + " is before now (" +
                                ToString(now_) + ")");
  }
  return queue_.Reschedule(id, time);
}

Simulator::Subsystem& Simulator::subsystem(SubsystemId id) {
  if (id < 0 || static_cast<std::size_t>(id) >= subsystems_.size()) {
    throw std::invalid_argument("Simulator: unknown subsystem " + std::to_string(id));
  }
  return *subsystems_[static_cast<std::size_t>(id)];
}
const Simulator::Subsystem& Simulator::subsystem(SubsystemId id) const {
  if (id < 0 || static_cast<std::size_t>(id) >= subsystems_.size()) {
    throw std::invalid_argument("Simulator: unknown subsystem " + std::to_string(id));
  }
  return *subsystems_[static_cast<std::size_t>(id)];
}

SubsystemId Simulator::AddSubsystem(const ContinuousSystem& system, int witness_priority) {
  auto s = std::make_unique<Subsystem>();
  s->system = &system;
  s->witnesses = system.witnesses();
  for (const Witness& w : s->witnesses) {
    s->witness_types.push_back(RegisterEventType(system.name() + "." + w.name, witness_priority));
  }
  s->handlers.resize(s->witnesses.size());
  s->last_state.assign(static_cast<std::size_t>(system.state_size()), 0.0);
  subsystems_.push_back(std::move(s));
  return static_cast<SubsystemId>(subsystems_.size() - 1);
}

void Simulator::OnWitness(SubsystemId id, int witness, WitnessHandler handler) {
  Subsystem& s = subsystem(id);
  if (witness < 0 || static_cast<std::size_t>(witness) >= s.handlers.size()) {
    throw std::invalid_argument("Simulator::OnWitness: subsystem '" + s.system->name() +
                                "' has no witness " + std::to_string(witness));
  }
  s.handlers[static_cast<std::size_t>(witness)] = std::move(handler);
}

void Simulator::Activate(SubsystemId id, std::span<const double> x0) {
  Subsystem& s = subsystem(id);
  const double t = now_.seconds();
  if (s.integrator) {
    s.integrator->Reset(t, x0);
  } else {
    s.integrator = std::make_unique<CvodeIntegrator>(*s.system, t, x0);
  }
  s.last_state.assign(x0.begin(), x0.end());
  s.last_time_s = t;
  s.active = true;
}

void Simulator::Deactivate(SubsystemId id) {
  Subsystem& s = subsystem(id);
  if (!s.active) return;
  const auto x = s.integrator->state();
  s.last_state.assign(x.begin(), x.end());
  s.last_time_s = s.integrator->time_s();
  s.active = false;
}

bool Simulator::IsActive(SubsystemId id) const { return subsystem(id).active; }

std::span<const double> Simulator::State(SubsystemId id) const {
  const Subsystem& s = subsystem(id);
  return s.active ? s.integrator->state() : std::span<const double>(s.last_state);
}

double Simulator::SubsystemTime(SubsystemId id) const {
  const Subsystem& s = subsystem(id);
  return s.active ? s.integrator->time_s() : s.last_time_s;
}

void Simulator::SetState(SubsystemId id, std::span<const double> x) {
  Subsystem& s = subsystem(id);
  if (s.active) {
    s.integrator->Reset(s.integrator->time_s(), x);
  } else {
    if (x.size() != s.last_state.size()) {
      throw std::invalid_argument("Simulator::SetState: wrong state size for '" + s.system->name() +
                                  "'");
    }
    s.last_state.assign(x.begin(), x.end());
  }
}

EventTypeId Simulator::WitnessEventType(SubsystemId id, int witness) const {
  return subsystem(id).witness_types.at(static_cast<std::size_t>(witness));
}

long Simulator::CvodeSteps(SubsystemId id) const {
  const Subsystem& s = subsystem(id);
  return s.integrator ? s.integrator->steps_taken() : 0;
}

void Simulator::AddObserver(SimulatorObserver* observer) { observers_.push_back(observer); }

void Simulator::RemoveObserver(SimulatorObserver* observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), observer), observers_.end());
}

void Simulator::AdvanceContinuous(SimTime target) {
  double t_target = target.seconds();
  std::vector<Subsystem*> active;
  for (auto& s : subsystems_) {
    if (s->active && s->integrator->time_s() < t_target) active.push_back(s.get());
  }
  if (active.empty()) return;
  for (Subsystem* s : active) {
    s->snapshot_t_s = s->integrator->time_s();
    const auto x = s->integrator->state();
    s->snapshot_x.assign(x.begin(), x.end());
    s->last_advance = {};
  }
  // Bring everyone to the earliest crossing (or the target). A subsystem that already
  // went past a crossing found later in another one is redone from its snapshot: CVODE
  // cannot step backwards, and handlers of the crossing may change any subsystem.
  for (;;) {
    for (Subsystem* s : active) {
      if (s->integrator->time_s() < t_target) {
        s->last_advance = s->integrator->Advance(t_target);
        if (s->last_advance.root_found && s->last_advance.t_s < t_target) {
          t_target = s->last_advance.t_s;
        }
      }
    }
    bool all_there = true;
    for (Subsystem* s : active) {
      if (s->integrator->time_s() > t_target) {
        s->integrator->Reset(s->snapshot_t_s, s->snapshot_x);
        s->last_advance = {};
        all_there = false;
      }
    }
    if (all_there) break;
  }
  const SimTime floor_time = now_;
  for (std::size_t i = 0; i < active.size(); ++i) {
    Subsystem* s = active[i];
    if (!s->last_advance.root_found) continue;
    const double t_root = s->last_advance.t_s;
    // The event sits at the crossing rounded down to the microsecond (never before now):
    // the subsystem is then never integrated past the crossing before its handler runs,
    // which receives the state at exactly t_root.
    const SimTime at = std::max(
        floor_time, SimTime::FromMicros(static_cast<std::int64_t>(std::floor(t_root * 1e6))));
    const SubsystemId id =
        static_cast<SubsystemId>(std::find_if(subsystems_.begin(), subsystems_.end(),
                                              [s](const auto& p) { return p.get() == s; }) -
                                 subsystems_.begin());
    for (const int w : s->last_advance.roots) {
      const std::size_t wi = static_cast<std::size_t>(w);
      queue_.Schedule(at, s->witness_types[wi], [this, id, wi, t_root]() {
        Subsystem& sub = subsystem(id);
        current_witness_ = {id, static_cast<int>(wi), t_root};
        if (sub.handlers[wi] && sub.active) {
          std::vector<double> x(sub.integrator->state().begin(), sub.integrator->state().end());
          const std::vector<double> before = x;
          sub.handlers[wi](t_root, x);
          // The handler's changes apply even if it also deactivated the subsystem.
          if (x != before) {
            if (sub.active) {
              sub.integrator->Reset(sub.integrator->time_s(), x);
            } else {
              sub.last_state = x;
            }
          }
        }
      });
    }
    s->last_advance = {};
  }
}

void Simulator::PaceTo(SimTime t, const RunOptions& options, RunStats* stats) {
  const double sim_elapsed_s = (t - sim_start_).seconds();
  const auto wall_due =
      wall_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(sim_elapsed_s / options.realtime_factor));
  const auto wall_now = std::chrono::steady_clock::now();
  if (wall_now < wall_due) {
    // In slices, so that a stop request (a signal) is seen within one slice however far
    // away the next event is.
    while (!StopRequested(options) && std::chrono::steady_clock::now() < wall_due) {
      std::this_thread::sleep_until(
          std::min(wall_due, std::chrono::steady_clock::now() + RunOptions::kStopPollPeriod));
    }
    return;
  }
  const double lag_s = std::chrono::duration<double>(wall_now - wall_due).count();
  stats->max_lag_s = std::max(stats->max_lag_s, lag_s);
  if (lag_s > options.lag_threshold_s) {
    ++stats->lag_reports;
    for (SimulatorObserver* o : observers_) o->OnLag(t, lag_s);
  }
}

RunStats Simulator::RunUntil(SimTime end, const RunOptions& options) {
  if (running_) throw std::logic_error("Simulator::RunUntil: already running");
  if (options.pacing == RunOptions::Pacing::kRealTime && !(options.realtime_factor > 0.0)) {
    throw std::invalid_argument("Simulator::RunUntil: real-time factor must be > 0");
  }
  running_ = true;
  stop_requested_ = false;
  RunStats stats;
  wall_start_ = std::chrono::steady_clock::now();
  sim_start_ = now_;
  DueEvent due;
  const EventType* current_type = nullptr;
  try {
    while (!stop_requested_ && !StopRequested(options)) {
      const SimTime t_next = std::min(queue_.NextTime(), end);
      current_type = nullptr;
      AdvanceContinuous(t_next);
      if (queue_.NextTime() > end) {
        now_ = std::max(now_, end);
        break;
      }
      queue_.PopNext(&due);
      current_type = &queue_.type(due.type);
      if (options.pacing == RunOptions::Pacing::kRealTime) PaceTo(due.time, options, &stats);
      now_ = due.time;
      current_witness_ = {};
      due.handler();
      ++stats.events_dispatched;
      current_type = &queue_.type(due.type);  // types live in a deque: stable addresses
      EventRecord record;
      record.time = due.time;
      record.type = due.type;
      record.name = &current_type->name;
      record.priority = current_type->priority;
      record.sequence = due.sequence;
      record.exact_time_s = due.time.seconds();
      if (current_witness_.subsystem >= 0) {
        ++stats.witness_events;
        record.subsystem = current_witness_.subsystem;
        record.witness = current_witness_.witness;
        record.exact_time_s = current_witness_.t_s;
      }
      for (SimulatorObserver* o : observers_) o->OnEvent(record);
    }
  } catch (const std::exception& e) {
    running_ = false;
    const std::string where =
        current_type ? "event '" + current_type->name + "'" : std::string("continuous integration");
    throw SimulationError(
        "simulation stopped at " + ToString(now_) + " in " + where + ": " + e.what(), now_);
  }
  running_ = false;
  stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  stats.end_time = now_;
  for (SimulatorObserver* o : observers_) o->OnRunEnd(stats);
  return stats;
}

}  // namespace sampleline::kernel
