#pragma once

// Runs another program (LIGGGHTS, mpirun) as a child process with its output in a log file:
// LIGGGHTS ends its whole process on an input error, so it never runs inside ours.

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace sampleline::dem::liggghts {

struct ChildOptions {
  std::vector<std::string> argv;  // argv[0] is looked up on PATH
  std::filesystem::path cwd;
  std::filesystem::path log_file;  // stdout and stderr, appended; empty: ours
  /// Set in the child's environment (NAME=VALUE), after dropping every variable whose name
  /// starts with one of `drop_prefixes` (an MPI rank's own Open MPI variables must not leak
  /// into a job it starts).
  std::vector<std::string> set_env;
  std::vector<std::string> drop_prefixes;
  double max_wall_s = 3600.0;  // then the child's process group is killed
  /// While Wait()s, a signal number stored here (nonzero) is sent once to the child's
  /// process group: a sweep's SIGINT reaches its --jobs children, which have a group of
  /// their own (twin/sweep_shards.h). Null: none. Must outlive Wait().
  const std::atomic<int>* forward_signal = nullptr;
};

struct ChildOutcome {
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it
  bool timed_out = false;
  double wall_s = 0.0;
  bool ok() const { return exit_code == 0 && signal == 0 && !timed_out; }
  std::string Describe() const;
};

/// A started child; Wait() for it (a child never waited for is killed and reaped).
class ChildProcess {
 public:
  /// @throws std::runtime_error if the program cannot be started at all.
  explicit ChildProcess(const ChildOptions& options);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildOutcome Wait();

 private:
  pid_t pid_ = 0;
  double max_wall_s_;
  const std::atomic<int>* forward_signal_;
  std::chrono::steady_clock::time_point start_;
};

/// Starts it and waits. @throws std::runtime_error if it cannot be started at all.
ChildOutcome RunChild(const ChildOptions& options);

}  // namespace sampleline::dem::liggghts
