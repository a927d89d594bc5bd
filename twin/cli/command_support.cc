#include "twin/cli/command_support.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace sampleline::twin {

std::string DefaultLcmUrl() {
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env ? env : "";
}

void RequireWritableFolder(const std::filesystem::path& dir, const std::string& flag,
                           const std::string& value) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) {
    // Per process: two runs probing one folder must not remove each other's probe.
    const std::filesystem::path probe =
        dir / (".sampleline_write_test." + std::to_string(getpid()));
    std::FILE* f = std::fopen(probe.c_str(), "w");
    if (f) {
      std::fclose(f);
      std::filesystem::remove(probe, ec);
      return;
    }
    ec = std::error_code(errno, std::generic_category());
  }
  throw std::invalid_argument(flag + " " + value + ": cannot write to " + dir.string() + " (" +
                              ec.message() + "); choose a folder you can write with " + flag +
                              " DIR");
}

std::vector<scenarios::Override> Overrides(const std::vector<std::string>& sets, int cycles,
                                           const std::string& pass_model,
                                           const std::optional<std::string>& seed) {
  std::vector<scenarios::Override> o = scenarios::ParseOverrides(sets);
  if (seed) o.push_back({"seed", *seed, "--seed " + *seed});
  if (cycles > 0)
    o.push_back({"cycles", std::to_string(cycles), "--cycles " + std::to_string(cycles)});
  if (!pass_model.empty()) o.push_back({"pass_model", pass_model, "--pass-model " + pass_model});
  return o;
}

void AddCapOptions(CLI::App* command, RunCaps* caps) {
  command
      ->add_option("--max-events", caps->max_events, "Refuse or stop a run past this many events")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command
      ->add_option_function<double>(
          "--max-log-mb", [caps](double mb) { caps->max_log_bytes = mb * 1e6; },
          "Refuse or stop a run whose LCM logs pass this many MB (default 1024)")
      ->check(CLI::PositiveNumber);
  command
      ->add_option(
          "--max-ode-work", caps->max_ode_work,
          "Refuse a run past this much ODE work (default-pile steps, ~0.04 ms of CPU each)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

}  // namespace sampleline::twin
