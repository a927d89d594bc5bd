#include "twin/sweep_shards.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "dem/liggghts/child_process.h"
#include "twin/atomic_file.h"

namespace sampleline::twin {
namespace {

constexpr const char* kShardVariable = "SAMPLELINE_SWEEP_SHARD";

int ParseCount(const char* text, const char* what) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 0 || v > 1000000) {
    throw std::runtime_error(std::string("sweep: bad ") + what + " '" + text + "'");
  }
  return static_cast<int>(v);
}

// This program's own arguments (the children repeat them).
std::vector<std::string> OwnArguments() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> args;
  std::string a;
  while (std::getline(in, a, '\0')) args.push_back(a);
  if (args.empty()) throw std::runtime_error("sweep --jobs: cannot read /proc/self/cmdline");
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) args.front() = exe.string();
  return args;
}

std::string Tail(const std::filesystem::path& file, std::size_t max_chars) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return "(no log)";
  std::ifstream in(file, std::ios::binary);
  const std::size_t take = std::min<std::size_t>(size, max_chars);
  in.seekg(static_cast<std::streamoff>(size - take));
  std::string text(take, '\0');
  in.read(text.data(), static_cast<std::streamsize>(take));
  return (take < size ? "..." : "") + text;
}

std::filesystem::path Mark(const std::filesystem::path& dir, const Shard& s, int rank,
                           const char* kind) {
  return dir / (".rank_" + std::to_string(rank) + "_of_" + std::to_string(s.count) + "." + s.token +
                "." + kind);
}

}  // namespace

Shard ShardFromEnvironment() {
  Shard s;
  if (const char* v = std::getenv(kShardVariable)) {
    // index/count/token/sweep, written by RunSweepChildren.
    std::vector<std::string> parts;
    std::stringstream ss(v);
    std::string p;
    while (std::getline(ss, p, '/')) parts.push_back(p);
    if (parts.size() != 4) throw std::runtime_error(std::string("sweep: bad ") + kShardVariable);
    s.index = ParseCount(parts[0].c_str(), kShardVariable);
    s.count = ParseCount(parts[1].c_str(), kShardVariable);
    s.token = parts[2];
    s.sweep = parts[3];
  } else if (const char* size = std::getenv("OMPI_COMM_WORLD_SIZE")) {
    const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
    if (!rank) throw std::runtime_error("sweep: OMPI_COMM_WORLD_SIZE without _RANK");
    s.count = ParseCount(size, "OMPI_COMM_WORLD_SIZE");
    s.index = ParseCount(rank, "OMPI_COMM_WORLD_RANK");
    s.mpi = true;
    // Every rank of one mpirun job shares its PMIx namespace (the job id).
    const char* ns = std::getenv("PMIX_NAMESPACE");
    const char* job = std::getenv("OMPI_MCA_ess_base_jobid");
    s.token = ns ? ns : job ? job : "mpi";
    for (char& c : s.token) {
      if (c == '/' || c == '.') c = '_';
    }
  }
  if (s.count < 1 || s.index >= s.count) throw std::runtime_error("sweep: rank outside its job");
  return s;
}

void RunSweepChildren(const std::string& name, int jobs, const std::filesystem::path& log_dir,
                      const StopRequest* stop) {
  std::filesystem::create_directories(log_dir);
  const std::vector<std::string> args = OwnArguments();
  const std::string token = std::to_string(getpid());
  std::vector<std::unique_ptr<dem::liggghts::ChildProcess>> children;
  std::vector<std::filesystem::path> logs;
  for (int r = 0; r < jobs; ++r) {
    dem::liggghts::ChildOptions o;
    o.argv = args;
    logs.push_back(log_dir / ("job_" + std::to_string(r + 1) + ".log"));
    std::filesystem::remove(logs.back());
    o.log_file = logs.back();
    o.set_env = {std::string(kShardVariable) + "=" + std::to_string(r) + "/" +
                 std::to_string(jobs) + "/" + token + "/" + name};
    o.max_wall_s = 1e9;  // a sweep point has its own caps
    if (stop != nullptr) o.forward_signal = &stop->signal;
    children.push_back(std::make_unique<dem::liggghts::ChildProcess>(o));
  }
  std::string failed;
  for (int r = 0; r < jobs; ++r) {
    const dem::liggghts::ChildOutcome out = children[static_cast<std::size_t>(r)]->Wait();
    if (!out.ok()) {
      failed += "\n  job " + std::to_string(r + 1) + " of " + std::to_string(jobs) + " (" +
                out.Describe() + "), log " + logs[static_cast<std::size_t>(r)].string() + ":\n" +
                Tail(logs[static_cast<std::size_t>(r)], 600);
    }
  }
  // Stopped, the children ended as asked (128 + the signal); their points say what they kept.
  if (!failed.empty() && !(stop != nullptr && stop->stop()))
    throw std::runtime_error("sweep " + name + ": jobs failed:" + failed);
  std::error_code ec;
  std::filesystem::remove_all(log_dir, ec);  // nothing to read when all went well
}

void MarkRankDone(const std::filesystem::path& dir, const Shard& s, const std::string& error) {
  WriteFileAtomically(Mark(dir, s, s.index, error.empty() ? "done" : "failed"), error + "\n");
}

void WaitForRanks(const std::filesystem::path& dir, const Shard& s) {
  std::string failed;
  for (int r = 0; r < s.count; ++r) {
    // A rank that dies ends the whole mpirun job (Open MPI aborts it), so waiting for a
    // mark that never comes does not outlive the job.
    for (;;) {
      if (std::filesystem::exists(Mark(dir, s, r, "done"))) break;
      const auto bad = Mark(dir, s, r, "failed");
      if (std::filesystem::exists(bad)) {
        failed += "\n  rank " + std::to_string(r) + ": " + Tail(bad, 600);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  std::error_code ec;
  for (int r = 0; r < s.count; ++r) {
    std::filesystem::remove(Mark(dir, s, r, "done"), ec);
    std::filesystem::remove(Mark(dir, s, r, "failed"), ec);
  }
  if (!failed.empty()) throw std::runtime_error("sweep: ranks failed:" + failed);
}

}  // namespace sampleline::twin
