#include "dem/liggghts/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace sampleline::dem::liggghts {
namespace {

// posix_spawn's C handles, released however RunChild leaves.
struct SpawnHandles {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  SpawnHandles() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
  }
  ~SpawnHandles() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnHandles(const SpawnHandles&) = delete;
  SpawnHandles& operator=(const SpawnHandles&) = delete;
};

std::vector<std::string> ChildEnvironment(const ChildOptions& o) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    bool drop = false;
    for (const auto& p : o.drop_prefixes) drop = drop || entry.rfind(p, 0) == 0;
    for (const auto& s : o.set_env) {
      const auto eq = s.find('=');
      drop = drop || entry.rfind(s.substr(0, eq + 1), 0) == 0;
    }
    if (!drop) env.push_back(entry);
  }
  for (const auto& s : o.set_env) env.push_back(s);
  return env;
}

}  // namespace

std::string ChildOutcome::Describe() const {
  if (timed_out) return "killed after " + std::to_string(wall_s) + " s (time limit)";
  if (signal != 0)
    return std::string("ended by signal ") + std::to_string(signal) + " (" + strsignal(signal) +
           ")";
  return "exit code " + std::to_string(exit_code);
}

ChildProcess::ChildProcess(const ChildOptions& o)
    : max_wall_s_(o.max_wall_s),
      forward_signal_(o.forward_signal),
      start_(std::chrono::steady_clock::now()) {
  if (o.argv.empty()) throw std::invalid_argument("ChildProcess: no program");
  SpawnHandles h;
  posix_spawn_file_actions_addopen(&h.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (!o.log_file.empty()) {
    posix_spawn_file_actions_addopen(&h.actions, STDOUT_FILENO, o.log_file.c_str(),
                                     O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&h.actions, STDOUT_FILENO, STDERR_FILENO);
  }
  if (!o.cwd.empty()) posix_spawn_file_actions_addchdir_np(&h.actions, o.cwd.c_str());
  // A process group of its own: a time-out ends mpirun and every rank it started.
  posix_spawnattr_setflags(&h.attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&h.attr, 0);

  std::vector<char*> argv;
  for (const auto& a : o.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::vector<std::string> env_strings = ChildEnvironment(o);
  std::vector<char*> envp;
  for (const auto& e : env_strings) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, argv[0], &h.actions, &h.attr, argv.data(), envp.data());
  if (rc != 0) throw std::runtime_error("cannot start " + o.argv[0] + ": " + std::strerror(rc));
}

ChildProcess::~ChildProcess() {
  if (pid_ <= 0) return;
  // Never waited for (an exception on the way): end it and reap it, leaving no zombie.
  kill(-pid_, SIGKILL);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

ChildOutcome ChildProcess::Wait() {
  if (pid_ <= 0) throw std::logic_error("ChildProcess::Wait: already waited for");
  ChildOutcome out;
  int status = 0;
  bool forwarded = false;
  for (;;) {
    const pid_t w = waitpid(pid_, &status, WNOHANG);
    if (w == pid_) break;
    if (w < 0 && errno != EINTR)
      throw std::runtime_error("waitpid: " + std::string(std::strerror(errno)));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed > max_wall_s_ && !out.timed_out) {
      out.timed_out = true;
      kill(-pid_, SIGKILL);  // the group we made for it
    }
    const int forward = forward_signal_ != nullptr ? forward_signal_->load() : 0;
    if (forward != 0 && !forwarded) {
      forwarded = true;
      kill(-pid_, forward);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pid_ = 0;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  return out;
}

ChildOutcome RunChild(const ChildOptions& o) { return ChildProcess(o).Wait(); }

}  // namespace sampleline::dem::liggghts
