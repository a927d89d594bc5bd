#pragma once

// Stopping a run early on SIGINT or SIGTERM (docs/outputs.md, "An interrupted run"). The
// handlers only store the signal in lock-free atomics; the run loop reads them between
// events and in its paced sleep (kernel::RunOptions::stop), the twin keeps every replicate
// and cycle that completed and marks the results partial (run_partial.h), and `run` and
// `sweep` exit 128 + the signal's number (130 SIGINT, 143 SIGTERM). A second signal while
// the files are written ends the process at once by the signal's default action; the
// folder's earlier results are then as they were (run_staging.h, atomic_file.h).

#include <signal.h>

#include <atomic>
#include <string>

namespace sampleline::twin {

/// A request to stop a run early: set by a signal handler (InterruptHandlers) or a test.
struct StopRequest {
  std::atomic<bool> requested{false};
  std::atomic<int> signal{0};  // the signal that asked; 0: asked by code

  /// Async-signal-safe.
  void Request(int signal_number);
  bool stop() const { return requested.load(std::memory_order_relaxed); }
  /// "interrupted by SIGINT" ("interrupted" when no signal asked).
  std::string Reason() const;
  /// The exit status of a command that stopped on it: 128 + the signal (130, 143).
  int ExitStatus() const;
};

/// The process's request, which the handlers set.
StopRequest& ProcessStopRequest();

/// While it lives, SIGINT and SIGTERM set ProcessStopRequest() (the first of them; a
/// second signal ends the process with the default action). The previous handlers come
/// back when it ends.
class InterruptHandlers {
 public:
  InterruptHandlers();
  ~InterruptHandlers();
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace sampleline::twin
