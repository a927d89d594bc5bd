#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/continuous.h"
#include "kernel/cvode_integrator.h"
#include "kernel/event_queue.h"
#include "kernel/random.h"
#include "kernel/sim_time.h"

namespace sampleline::kernel {

/// Handle of a continuous subsystem added to a Simulator.
using SubsystemId = int;

/// What observers see of each dispatched event.
struct EventRecord {
  SimTime time;
  EventTypeId type = 0;
  const std::string* name = nullptr;  // the type's name; valid while the Simulator lives
  int priority = 0;
  std::uint64_t sequence = 0;
  /// For witness events: the crossing time located by CVODE (s), finer than `time`,
  /// which is that instant rounded down to the microsecond. Otherwise time.seconds().
  double exact_time_s = 0.0;
  SubsystemId subsystem = -1;  // witness events only
  int witness = -1;            // witness events only
};

/// Run statistics, also passed to observers at the end of a run.
struct RunStats {
  std::uint64_t events_dispatched = 0;
  std::uint64_t witness_events = 0;
  double wall_seconds = 0.0;
  double max_lag_s = 0.0;  // paced mode: the furthest the run fell behind the clock
  std::uint64_t lag_reports = 0;
  SimTime end_time;
};

/// Sees every event (the bus, recorders, a progress display). Called after the event's
/// handler has run, in dispatch order, on the simulation thread.
class SimulatorObserver {
 public:
  virtual ~SimulatorObserver() = default;
  virtual void OnEvent(const EventRecord& /*event*/) {}
  /// Paced mode only: the run is `lag_s` behind the wall clock at simulated time `now`.
  virtual void OnLag(SimTime /*now*/, double /*lag_s*/) {}
  virtual void OnRunEnd(const RunStats& /*stats*/) {}
};

/// Called at a witness crossing with the located time and the subsystem's state there.
/// It may change the state (a discrete jump: the kernel restarts CVODE from it).
using WitnessHandler = std::function<void(double t_s, std::span<double> state)>;

/// How the run loop relates simulated time to the wall clock.
struct RunOptions {
  enum class Pacing { kAsFastAsPossible, kRealTime };
  Pacing pacing = Pacing::kAsFastAsPossible;
  double realtime_factor = 1.0;   // with kRealTime: simulated seconds per wall second
  double lag_threshold_s = 0.05;  // behind the clock by more than this is reported
  /// When it turns true (from any thread, or a signal handler: it is lock-free), RunUntil
  /// returns before the next event as after RequestStop(), and a paced sleep ends within
  /// kStopPollPeriod. Null: never. Must outlive the run.
  const std::atomic<bool>* stop = nullptr;
  /// How long a paced sleep goes without looking at `stop`.
  static constexpr std::chrono::milliseconds kStopPollPeriod{50};
};

/// Thrown when an event handler or a subsystem fails; says where the run stopped.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& what, SimTime at) : std::runtime_error(what), at_(at) {}
  SimTime at() const { return at_; }

 private:
  SimTime at_;
};

/// The hybrid simulator: a discrete-event queue with continuous subsystems integrated by
/// CVODE between events.
///
/// Step order of RunUntil(end), as pseudocode:
///
///     loop while no stop is requested (RequestStop, RunOptions::stop):
///       t_next = min(queue.next_time, end)
///       # Continuous phase: bring every active subsystem to t_next, or to the earliest
///       # witness crossing before it, whichever comes first.
///       snapshot every active subsystem's (t, x)
///       t_target = t_next
///       repeat:
///         for each active subsystem s (in order of addition) behind t_target:
///           s.Advance(t_target)        # CVODE, stop time t_target, root finding on
///           if s stopped at a crossing at t_r < t_target: t_target = t_r
///         for each subsystem that went past t_target:
///           restore its snapshot, Advance(t_target) again
///       until every active subsystem is at t_target
///       for each crossing at t_target: schedule a witness event at floor_us(t_target)
///       # Discrete phase.
///       if no event is due at or before t_next: now = end; stop
///       pop the next event e (time, priority, insertion order)
///       if paced: sleep until the wall clock reaches e.time / K (report lag if behind;
///                 a stop request ends the sleep early)
///       now = e.time; run e's handler; notify observers
///       for each subsystem whose state the handler changed: CVodeReInit from it
///
/// A witness event's handler receives the exact located time; the event itself sits at
/// that time rounded down to the microsecond, ordered among other events at that microsecond
/// by its type's priority. Handlers may schedule, cancel and reschedule events, activate
/// and deactivate subsystems and change their states.
class Simulator {
 public:
  explicit Simulator(std::uint64_t seed);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  SimTime now() const { return now_; }
  const RandomStreams& random() const { return random_; }

  // ---- Discrete events ---------------------------------------------------------------
  EventTypeId RegisterEventType(std::string name, int priority = 0);
  const EventType& event_type(EventTypeId id) const { return queue_.type(id); }
  /// @throws std::invalid_argument if `time` is before now().
  EventId Schedule(SimTime time, EventTypeId type, EventHandler handler);
  EventId ScheduleAfter(SimTime delay, EventTypeId type, EventHandler handler);
  bool Cancel(EventId id) { return queue_.Cancel(id); }
  /// @throws std::invalid_argument if `time` is before now().
  bool Reschedule(EventId id, SimTime time);
  bool IsPending(EventId id) const { return queue_.IsPending(id); }
  std::size_t pending_events() const { return queue_.size(); }

  // ---- Continuous subsystems ---------------------------------------------------------
  /// Adds an (inactive) subsystem. `system` must outlive the Simulator. Each witness gets
  /// an event type named "<system name>.<witness name>" with `witness_priority`.
  SubsystemId AddSubsystem(const ContinuousSystem& system, int witness_priority = 0);
  /// Sets the handler of witness `witness` (by index in system.witnesses()).
  void OnWitness(SubsystemId id, int witness, WitnessHandler handler);
  /// Starts integrating from `x0` at the current time.
  void Activate(SubsystemId id, std::span<const double> x0);
  /// Stops integrating; the last state stays readable.
  void Deactivate(SubsystemId id);
  bool IsActive(SubsystemId id) const;
  /// State at the subsystem's own time (equal to now() between events).
  std::span<const double> State(SubsystemId id) const;
  double SubsystemTime(SubsystemId id) const;
  /// Discrete jump: replaces the state now; CVODE restarts from it.
  void SetState(SubsystemId id, std::span<const double> x);
  EventTypeId WitnessEventType(SubsystemId id, int witness) const;
  long CvodeSteps(SubsystemId id) const;

  // ---- Observers and running ---------------------------------------------------------
  /// `observer` must outlive the runs it observes.
  void AddObserver(SimulatorObserver* observer);
  void RemoveObserver(SimulatorObserver* observer);

  /// Runs until simulated time `end`, RequestStop() or RunOptions::stop. Events at exactly `end`
  /// are dispatched. @throws SimulationError (naming the event and time) if a handler or a
  /// subsystem fails; the simulator then stays at the failing event's time.
  RunStats RunUntil(SimTime end, const RunOptions& options = {});
  /// Called from a handler or observer: RunUntil returns after the current event.
  void RequestStop() { stop_requested_ = true; }

 private:
  struct Subsystem;
  void AdvanceContinuous(SimTime target);
  void PaceTo(SimTime t, const RunOptions& options, RunStats* stats);
  Subsystem& subsystem(SubsystemId id);
  const Subsystem& subsystem(SubsystemId id) const;

  RandomStreams random_;
  EventQueue queue_;
  std::vector<std::unique_ptr<Subsystem>> subsystems_;
  std::vector<SimulatorObserver*> observers_;
  SimTime now_;
  bool stop_requested_ = false;
  bool running_ = false;
  std::chrono::steady_clock::time_point wall_start_;
  SimTime sim_start_;
  struct WitnessContext {
    SubsystemId subsystem = -1;
    int witness = -1;
    double t_s = 0.0;
  };
  WitnessContext current_witness_;  // set while a witness event's handler runs
};

}  // namespace sampleline::kernel
