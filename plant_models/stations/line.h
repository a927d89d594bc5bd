#pragma once

// The whole sampling line (the study): feeders, primary cross-cut sampler, sample belt 1,
// transfer point, sample belt 2, vezin sampler with its position sensor, sample collector
// and reject return, wired onto a kernel::Simulator.
//
// Mass is conserved exactly, per class, at every event:
//
//   fed by the feeders = mill feed (uncut main stream, with any cutter overflow)
//                      + in the primary cutter and its discharge chute
//                      + on belt 1 + on belt 2
//                      + in flight (transfer point, vezin feed stream not yet resolved,
//                        material a pass model holds)
//                      + in the sample collector + in the rejects (return system)
//
// Balance() evaluates it at the simulator's current time; every transfer between these
// holdings debits and credits the same number, and every flow is piecewise constant on
// whole microseconds, so the residual is round-off (tests check 1e-9 relative).
//
// Each station lives in its own file (docs/plant_model.md lists them and how data flows);
// line.cc only wires them together. docs/plant_model.md also describes each station's
// parameters and simplifications.

#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kernel/simulator.h"
#include "plant_models/checks/checks.h"
#include "plant_models/config.h"
#include "plant_models/cutter_pass.h"
#include "plant_models/extraction.h"
#include "plant_models/line_events.h"
#include "plant_models/mass_balance.h"
#include "plant_models/pile/pile_trip_cache.h"
#include "plant_models/stations/collector.h"
#include "plant_models/stations/cycle_book.h"

namespace sampleline::plant {

struct LineResults {
  std::string config_name;
  std::string pass_model;
  std::uint64_t seed = 0;
  /// Every cycle, unless a cycle sink took them as they retired (then empty, as
  /// timing_checks).
  std::vector<CycleRecord> cycles;
  MassBalance balance;
  /// The lab composites taken from the collector, the last one still in it at the end.
  std::vector<LabComposite> lab_composites;
  std::vector<AlarmEvent> alarms;
  std::vector<CheckResult> rule_checks;
  std::vector<CheckResult> timing_checks;
  kernel::RunStats stats;
};

class SamplingLine {
 public:
  /// Builds every station and registers its events and subsystems with `simulator`
  /// (seeded streams from simulator.random()). `pass_model` and `simulator` must outlive
  /// the line. @throws std::logic_error on a configuration the scenario schema refuses
  /// (a station's invariant, naming it); std::invalid_argument from a station model.
  SamplingLine(const LineConfig& config, kernel::Simulator& simulator, CutterPassModel& pass_model);
  ~SamplingLine();
  SamplingLine(const SamplingLine&) = delete;
  SamplingLine& operator=(const SamplingLine&) = delete;

  /// `observer` must outlive the run; observers are called in the order added.
  void AddObserver(LineObserver* observer);

  /// Schedules the feed, the `cycles` primary cuts, the faults and the state samples from
  /// the simulator's current time. Call once, before running.
  void Start();

  /// When set, the line asks the simulator to stop once the last cycle is complete.
  void set_stop_when_done(bool stop);
  bool done() const;
  /// A time by which every cycle should be complete (for RunUntil).
  kernel::SimTime Horizon() const;

  /// The mass balance at the simulator's current time.
  MassBalance Balance() const;

  /// Closes the run at the current time: resolves what is still in the vezin feed and
  /// summarises incomplete cycles (flagged incomplete).
  void Finish();

  /// Retired cycles go to `sink` (must outlive the run) instead of being kept by the
  /// line (cycle_book.h): a long run's memory then does not grow with its cycles. Set
  /// before Start.
  void set_cycle_sink(CycleSink* sink);
  /// The burdens' trips reuse and add to `trips` (pile_trip_cache.h; must outlive the run).
  /// Set before Start.
  void set_pile_trip_cache(PileTripCache* trips);

  const LineConfig& config() const;
  const std::vector<AlarmEvent>& alarms() const;
  /// What the line recorded, the kept cycle records moved out (the line has none after).
  LineResults TakeResults();

 private:
  struct Impl;
  /// Everything of TakeResults() but the cycle records and their timing checks.
  LineResults ResultsExceptCycles() const;
  std::unique_ptr<Impl> impl_;
};

/// As RunLine, with `probe` called after every kernel event with the line (for tests
/// and monitors that need the line's state, such as its mass balance).
class LineProbe {
 public:
  virtual ~LineProbe() = default;
  virtual void OnEvent(const kernel::EventRecord& event, const SamplingLine& line) = 0;
};

/// Who watches one replicate run, and how it is paced.
struct ReplicateHooks {
  std::vector<LineObserver*> observers;                      // line events
  std::vector<kernel::SimulatorObserver*> kernel_observers;  // every kernel event
  LineProbe* probe = nullptr;
  /// Takes the cycles as they retire (null: LineResults keeps them).
  CycleSink* cycle_sink = nullptr;
  kernel::RunOptions options;
  /// The burdens' trips reuse the outcomes of this cache and add theirs (pile_trip_cache.h;
  /// null: every trip is computed). Must outlive the run.
  PileTripCache* pile_trips = nullptr;
  /// Called once the line is built, before it starts, with the simulator's start time.
  std::function<void(kernel::SimTime start)> on_start;
};

/// One replicate: what the line recorded, and why it stopped early if it did.
struct ReplicateRun {
  LineResults results;
  std::string error;           // empty: the run completed
  std::exception_ptr failure;  // the exception behind `error`
};

/// The one way to run a line (CLI, sweeps, tests): a fresh simulator seeded with
/// config.seed, the line built on it, run to its horizon (or until every cycle is
/// complete), finished and summarised. A run that fails midway keeps what the line had
/// recorded up to the failure, with `error` set.
/// @throws std::invalid_argument (or std::logic_error) on a bad configuration: the line
/// is never built.
ReplicateRun RunReplicate(const LineConfig& config, CutterPassModel& pass_model,
                          const ReplicateHooks& hooks = {});

/// RunReplicate, rethrowing a failure (kernel::SimulationError if the run failed).
LineResults RunLine(const LineConfig& config, CutterPassModel& pass_model,
                    const std::vector<LineObserver*>& observers = {},
                    const kernel::RunOptions& options = {});
LineResults RunLineWithProbe(const LineConfig& config, CutterPassModel& pass_model,
                             LineProbe& probe, const std::vector<LineObserver*>& observers = {},
                             const kernel::RunOptions& options = {});

}  // namespace sampleline::plant
