#include "twin/interrupt.h"

#include <signal.h>

#include <string>

namespace sampleline::twin {
namespace {

static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "a signal handler may only store to lock-free atomics");

// Constant-initialised (atomics' constructors are constexpr): safe to touch in a handler
// before anything else ran.
StopRequest g_process_stop;

void OnStopSignal(int signal_number) {
  if (g_process_stop.stop()) {
    // The second signal: the default action, at once (signal and raise are
    // async-signal-safe).
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
    return;
  }
  g_process_stop.Request(signal_number);
}

}  // namespace

void StopRequest::Request(int signal_number) {
  signal.store(signal_number, std::memory_order_relaxed);
  requested.store(true, std::memory_order_release);
}

std::string StopRequest::Reason() const {
  switch (signal.load(std::memory_order_relaxed)) {
    case SIGINT:
      return "interrupted by SIGINT";
    case SIGTERM:
      return "interrupted by SIGTERM";
    case 0:
      return "interrupted";
    default:
      return "interrupted by signal " + std::to_string(signal.load());
  }
}

int StopRequest::ExitStatus() const { return 128 + signal.load(std::memory_order_relaxed); }

StopRequest& ProcessStopRequest() { return g_process_stop; }

InterruptHandlers::InterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes carry on; the run loop polls the flag
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

InterruptHandlers::~InterruptHandlers() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

}  // namespace sampleline::twin
