#pragma once

// Bounded work and output per run (docs/reliability.md): before a run, an estimate of its
// events, state samples, log bytes and ODE work from the scenario's timing, refused when
// it exceeds the caps; during the run, a cap on events (EventCap) and on the log's bytes
// (messaging::LogWriter::set_max_bytes) as a backstop for what the estimate cannot see.
// `run`, `sweep` and `validate` all call CheckRunBudget, so what validates also runs.

#include <cstdint>
#include <filesystem>
#include <string>

#include "kernel/simulator.h"
#include "scenarios/scenario.h"

namespace sampleline::twin {

/// The caps of one run (every replicate together). Defaults: docs/reliability.md.
struct RunCaps {
  double max_events = 1e8;              // --max-events: kernel events
  double max_log_bytes = 1024.0 * 1e6;  // --max-log-mb: LCM log bytes (0: no log is written)
  /// --max-ode-work: CVODE steps of the pile segregation model and the vezin rotor
  /// (stability lower bounds) in default-pile steps: a pile step weighted by its state
  /// size over the default grid's (40 x 10 x 5), a rotor step by its measured cost (1/51).
  /// One default-pile step costs about 0.044 ms here (docs/performance.md).
  double max_ode_work = 3e6;
  bool logging = true;  // the run writes an LCM log (run: yes; sweep: no)
  /// The run publishes live (--lcm-url or --realtime): state samples on by default.
  bool live = false;
};

/// One estimated quantity: its value and the term that dominates it, with the scenario
/// keys that set that term.
struct EstimateTerm {
  double value = 0.0;
  std::string dominant;  // "state samples: 2.5e+03 s simulated / state_sample_period_s ..."
  std::string keys;      // "state_sample_period_s, primary.first_cut_s"
};

/// Per run (all replicates): upper bounds for time, events, samples and bytes (from the
/// scenario's timing), lower bounds for the ODE steps (stability limits of the explicit
/// Adams method both models use; the real count is higher, never lower).
struct RunEstimate {
  double simulated_s = 0.0;  // per replicate, the line's horizon
  int replicates = 1;
  EstimateTerm events;
  double state_samples = 0.0;  // station-state samples (every station counted)
  EstimateTerm log_bytes;
  EstimateTerm ode_work;  // default-pile steps (RunCaps::max_ode_work)
};

/// @throws std::invalid_argument for a configuration the line itself rejects.
RunEstimate EstimateRun(const scenarios::Scenario& scenario, const RunCaps& caps);

/// Refuses, before any work, a run whose estimate exceeds a cap: throws
/// scenarios::ScenarioError (exit 2) naming the keys, the estimate and the cap's flag.
/// `scenario` carries the run's real replicates and cycles (command-line overrides applied).
void CheckRunBudget(const scenarios::Scenario& scenario, const RunCaps& caps);

/// CheckRunBudget for every point of a sweep (its base with the point's value set, the
/// sweep's replicates; a sweep writes no LCM log). @throws scenarios::ScenarioError.
void CheckSweepBudget(const scenarios::SweepSpec& spec, const RunCaps& caps);

/// Refuses (std::runtime_error, exit 1) when `dir`'s file system has less free space than
/// the estimated log bytes (capped at caps.max_log_bytes) plus a margin for the results.
void CheckFreeDisk(const std::filesystem::path& dir, const RunEstimate& estimate,
                   const RunCaps& caps);

/// Thrown when a run reaches a cap while it runs.
class CapReached : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Counts the kernel's events and stops the run (CapReached, which the kernel reports with
/// the simulated time and the event) at the cap: a backstop for the estimate.
class EventCap : public kernel::SimulatorObserver {
 public:
  explicit EventCap(double max_events) : max_events_(max_events) {}
  void OnEvent(const kernel::EventRecord& event) override;
  std::uint64_t events() const { return events_; }

 private:
  double max_events_;
  std::uint64_t events_ = 0;
};

}  // namespace sampleline::twin
