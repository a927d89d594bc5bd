#pragma once

// Running the sampleline program from a test as a user would: a shell command in a
// folder, its exit status, stdout and stderr. Env: SAMPLELINE_BINARY_DIR (the build tree),
// SAMPLELINE_SOURCE_DIR (the repository).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sampleline::testing {

inline const std::string& Bin() {
  static const std::string bin = std::string(std::getenv("SAMPLELINE_BINARY_DIR")) + "/sampleline";
  return bin;
}
/// Appended to a command that runs the shipped plant to test something else than its rules:
/// the rule of thumb relaxed to 0.65 m/s. The plant's vezin meets the stream's outer edge at
/// 0.45 x 137.1 / 97.1 = 0.635 m/s and fails the 0.6 m/s rule there (issue 30,
/// docs/scenarios.md), so a clean run of it needs this; kSpeedRuleRelaxedYaml is the same
/// in a scenario file.
inline constexpr const char* kSpeedRuleRelaxed = " --set rules.max_cutter_speed_cm_per_s=65";
inline constexpr const char* kSpeedRuleRelaxedYaml = "rules: {max_cutter_speed_cm_per_s: 65}\n";

inline std::filesystem::path Repo() { return std::getenv("SAMPLELINE_SOURCE_DIR"); }
inline std::filesystem::path BuildDir() { return std::getenv("SAMPLELINE_BINARY_DIR"); }

struct Outcome {
  int status = -1;
  std::string out, err;
};

inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Runs `program` (default: sampleline) with `args` (a shell-quoted string) in `dir`.
inline Outcome RunProgram(const std::string& args, const std::filesystem::path& dir,
                          const std::string& program = Bin()) {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = "cd '" + dir.string() + "' && '" + program + "' " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  Outcome o;
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  o.out = Slurp(out);
  o.err = Slurp(err);
  return o;
}

/// A fresh, empty folder under the temporary directory, unique to this process.
inline std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("sampleline_cli_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace sampleline::testing
