#include "twin/cli/window_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/scenario_error.h"
#include "twin/cli/command_support.h"
#include "twin/interrupt.h"
#include "twin/output_lock.h"
#include "twin/twin.h"
#include "twin/version.h"
#include "twin/window.h"
#include "twin/window_report.h"

namespace sampleline::twin {
namespace {

struct WindowCommandOptions {
  std::string file;
  std::string range;
  std::string out_dir = "results";
  std::vector<std::string> sets;
  std::string seed;
  bool force = false;
  WindowOptions window;
};

// "A:B" in the key's unit. @throws ScenarioError naming the flag.
void ParseRange(const std::string& text, WindowOptions* o) {
  const auto colon = text.find(':');
  auto number = [&text](const std::string& part) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size())
      throw scenarios::ScenarioError("--range", 0, 0, "--range", text, "expected A:B",
                                     "two numbers in the key's unit, A < B: --range 100:130");
    return v;
  };
  if (colon == std::string::npos) number("");
  o->range_low = number(text.substr(0, colon));
  o->range_high = number(text.substr(colon + 1));
}

// What the folder's window answers: the scenario as run (its fingerprint, run_fingerprint.h)
// and the search's own options. A window of another request is never replaced silently.
std::string WindowRequest(const scenarios::Scenario& sc, const WindowOptions& o) {
  std::ostringstream request;
  request << std::setprecision(17) << RunFingerprintOf(sc, WindowRunOptions(o)) << " " << o.key
          << " " << o.range_low.value_or(NAN) << ":" << o.range_high.value_or(NAN) << " "
          << o.max_failure_rate;
  return request.str();
}

// Refuses a folder that holds another request's window unless --force, which clears it;
// the same request's folder is kept, and the window resumes from its finished settings
// (window_folder.h). @throws std::invalid_argument (exit 2) saying what to do.
void ClaimWindowFolder(const std::filesystem::path& dir, const std::string& request, bool force) {
  const std::filesystem::path file = dir / "window.json";
  if (!force) {
    if (!std::filesystem::exists(file)) return;
    std::ifstream in(file);
    const nlohmann::json held = nlohmann::json::parse(in, nullptr, false);
    if (!held.is_discarded() && held.value("request", "") == request) return;
    throw std::invalid_argument(dir.string() +
                                " holds the window of another configuration or search; a window "
                                "never replaces it silently: choose another folder with --out "
                                "DIR, or add --force to replace it");
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename() != ".sampleline.lock") std::filesystem::remove_all(entry.path());
  }
}

int RunWindowCommand(WindowCommandOptions& c) {
  WindowOptions& o = c.window;
  if (!c.range.empty()) ParseRange(c.range, &o);
  if (!c.seed.empty()) o.seed = std::stoull(c.seed);
  const scenarios::Scenario sc =
      scenarios::LoadScenario(c.file, Overrides(c.sets, o.cycles, o.pass_model));
  RequireWritableFolder(c.out_dir, "--out", c.out_dir);
  o.dir = std::filesystem::path(c.out_dir) / (sc.line.name + "_window_" + o.key);
  std::filesystem::create_directories(o.dir);
  const OutputFolderLock lock(o.dir);
  const std::string request = WindowRequest(sc, o);
  ClaimWindowFolder(o.dir, request, c.force);
  // SIGINT and SIGTERM stop the settings running; what finished is kept (interrupt.h).
  const InterruptHandlers interrupt_handlers;
  o.stop = &ProcessStopRequest();
  const WindowResult w = FindWindow(sc, o);
  WriteWindowFiles(w, o, ProgramVersion(), request, o.dir);
  for (const std::string& line : WindowLines(w, o)) std::cout << line << "\n";
  std::cout << "  " << (o.dir / "window.json").string() << "\n  "
            << (o.dir / "report.html").string() << "\n";
  if (!w.interrupted.empty()) {
    std::cerr << "window " << o.key << ": " << w.interrupted
              << "; the finished settings are kept in " << o.dir.string()
              << " (a setting stopped midway has its results.json marked partial); run the same "
                 "command again to resume\n";
    return ProcessStopRequest().ExitStatus();
  }
  // Exit 0 only when some setting holds every check; a check that fails whatever the key,
  // or no window for the others, is a failure of the plant's configuration.
  return w.found && w.independent.empty() ? kExitOk : kExitFailed;
}

}  // namespace

Command AddWindowCommand(CLI::App& app) {
  auto o = std::make_shared<WindowCommandOptions>();
  auto* window = app.add_subcommand(
      "window", "The range of a setting inside which every timing check and sampling rule holds");
  window->add_option("SCENARIO", o->file, "Scenario file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  window->add_option("--key", o->window.key, "The setting (a numeric key of 'describe')")
      ->required();
  window->add_option("--range", o->range,
                     "A:B in the key's unit (default: half to twice its value)");
  window->add_option("--cycles", o->window.cycles, "Cycles simulated at each setting")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  window
      ->add_option("--max-failure-rate", o->window.max_failure_rate,
                   "Largest share of cycles a check may fail in (0.001: 0.1 %)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  window->add_option("--pass-model", o->window.pass_model, "Pass model of the simulations")
      ->capture_default_str()
      ->check(CLI::IsMember({"geometric", "dem", "liggghts"}));
  window->add_option("--seed", o->seed, "Base seed (default: the scenario's)");
  window->add_option("--jobs", o->window.jobs, "2: the two edges side by side")
      ->capture_default_str()
      ->check(CLI::Range(1, 2));
  window->add_option("--set", o->sets, kSetHelp)->type_name("KEY=VALUE");
  window->add_option("--out", o->out_dir, "Output folder")->capture_default_str();
  window->add_flag("--force", o->force, "Replace a window of another configuration in --out");
  return {window, [o] { return RunWindowCommand(*o); }};
}

}  // namespace sampleline::twin
