#pragma once

// Progress of a long job on stderr: one line rewritten in place on a terminal, nothing
// when stderr is not a terminal (a log or a pipe gets only the results). Thread-safe:
// sweep workers report from their own threads.

#include <chrono>
#include <mutex>
#include <string>

namespace sampleline::twin {

/// "8 s", "1 min 05 s", "2 h 03 min".
std::string FormatDuration(double seconds);

class Progress {
 public:
  /// `total` steps; enabled only when `enabled` and stderr is a terminal.
  explicit Progress(int total, bool enabled = true);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// One more step done; `what` says which. Prints "[###...] 3/10 what, ETA 12 s".
  void Step(const std::string& what);
  /// Rewrites the line without counting a step (e.g. a cycle inside a point).
  void Note(const std::string& what);
  /// Ends the line (newline) if anything was printed.
  void Finish();
  bool enabled() const { return enabled_; }
  int done() const { return done_; }

  /// The remaining time at a constant rate: elapsed / done * (total - done); no value
  /// (negative) before the first step.
  static double Eta(int done, int total, double elapsed_s);

 private:
  void Print(const std::string& what);
  int total_;
  bool enabled_;
  int done_ = 0;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace sampleline::twin
