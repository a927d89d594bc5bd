#include "dem/liggghts/launcher.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace sampleline::dem::liggghts {
namespace {

// Calls `visit` with each line of the log (long lines cut at 4096), until it returns true.
template <class Visit>
void ScanLog(const std::filesystem::path& log, Visit visit) {
  std::ifstream in(log);
  std::string line;
  char c = 0;
  while (in.get(c)) {
    if (c != '\n') {
      if (line.size() < 4096) line += c;
      continue;
    }
    if (visit(line)) return;
    line.clear();
  }
  if (!line.empty()) visit(line);
}

}  // namespace

ChildOptions LiggghtsCommand(const LiggghtsConfig& config, const std::filesystem::path& script,
                             const std::filesystem::path& dir, const std::filesystem::path& log) {
  if (config.ranks < 1) throw std::invalid_argument("liggghts: ranks must be >= 1");
  ChildOptions o;
  o.cwd = dir;
  o.log_file = log;
  o.max_wall_s = config.max_wall_s;
  // We may be an MPI rank ourselves (`mpirun sampleline sweep`): the job we start is
  // another job, so none of our rank's Open MPI / PMIx variables may reach it.
  o.drop_prefixes = {"OMPI_", "PMIX_", "OPAL_", "PRTE_", "HYDRA_", "PMI_"};
  if (geteuid() == 0) o.set_env = {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"};
  if (config.ranks > 1 || !config.hostfile.empty()) {
    o.argv = {config.mpirun_program, "-np", std::to_string(config.ranks)};
    if (config.hostfile.empty()) {
      o.argv.push_back("--oversubscribe");
    } else {
      o.argv.insert(o.argv.end(), {"--hostfile", config.hostfile});
    }
  }
  o.argv.insert(o.argv.end(), {"stdbuf", "-oL", "-eL", config.liggghts_program, "-in",
                               script.filename().string(), "-log", "none"});
  return o;
}

std::string FirstErrorLine(const std::filesystem::path& log) {
  std::string found;
  ScanLog(log, [&](const std::string& line) {
    if (line.rfind("ERROR", 0) != 0) return false;
    found = line.substr(0, 300);
    return true;
  });
  return found;
}

bool LogHasLine(const std::filesystem::path& log, const std::string& marker) {
  bool found = false;
  ScanLog(log, [&](const std::string& line) { return found = line == marker; });
  return found;
}

void RunLiggghts(const LiggghtsConfig& config, const std::filesystem::path& script,
                 const std::filesystem::path& dir, const std::string& what) {
  const auto log = dir / "liggghts.log";
  const ChildOutcome out = RunChild(LiggghtsCommand(config, script, dir, log));
  if (out.ok()) return;
  const std::string error = FirstErrorLine(log);
  throw std::runtime_error(what + ": LIGGGHTS " + out.Describe() +
                           (error.empty() ? std::string() : ": " + error) +
                           "; log: " + log.string());
}

}  // namespace sampleline::dem::liggghts
