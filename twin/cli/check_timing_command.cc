#include "twin/cli/check_timing_command.h"

#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "messaging/replay.h"
#include "plant_models/checks/checks.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "scenarios/scenario.h"
#include "twin/cli/command_support.h"
#include "twin/timeline.h"

namespace sampleline::twin {
namespace {

struct CheckTimingOptions {
  std::string file;
  std::string log;
  std::vector<std::string> sets;
};

void PrintChecks(const std::vector<plant::CheckResult>& checks, std::ostream& out) {
  for (const auto& c : checks) {
    out << "  " << std::left << std::setw(5) << plant::ToString(c.verdict) << " " << std::setw(28)
        << c.rule << std::right;
    if (c.cycle >= 0) out << " cycle " << c.cycle + 1 << ":";
    out << " " << c.text << "\n";
  }
}

// The checks of a recorded log (the twin's, or plant instrumentation's with our types); the
// scenario file, when given, supplies the geometry and timing figures. `incomplete` hears
// why a recording is not whole.
std::vector<plant::CheckResult> CheckLog(const CheckTimingOptions& o,
                                         const std::vector<scenarios::Override>& overrides,
                                         std::string* incomplete) {
  plant::LineConfig config;
  config = o.file.empty() ? scenarios::DefaultScenario(overrides).line
                          : scenarios::LoadScenario(o.file, overrides).line;
  const LogTimelines read = TimelinesFromLog(o.log);
  std::cout << "Timing of " << read.timelines.size() << " recorded cycle(s) in " << o.log << " ("
            << read.reading << "):\n";
  for (int c : read.unchecked_cycles) {
    std::cout << "  cycle " << c + 1 << " not checked: the recording ends before its summary\n";
  }
  if (read.recording.state == messaging::RecordingState::kIncomplete) {
    *incomplete = read.recording.text;
  }
  std::vector<plant::CheckResult> checks =
      plant::CheckTiming(read.timelines, plant::TimingGeometry::FromConfig(config));
  PrintChecks(checks, std::cout);
  return checks;
}

// The rule and timing checks of a simulated run (no particle stage: timing needs no DEM).
std::vector<plant::CheckResult> CheckRun(const CheckTimingOptions& o,
                                         const std::vector<scenarios::Override>& overrides) {
  const scenarios::Scenario sc = scenarios::LoadScenario(o.file, overrides);
  plant::GeometricPassModel geometric(sc.geometric);
  const plant::LineResults r = plant::RunLine(sc.line, geometric);
  std::cout << "Sampling rules of " << sc.line.name << ":\n";
  PrintChecks(r.rule_checks, std::cout);
  std::cout << "Timing (" << r.cycles.size() << " cycle(s), geometric pass model):\n";
  std::vector<plant::CheckResult> checks = r.rule_checks;
  checks.insert(checks.end(), r.timing_checks.begin(), r.timing_checks.end());
  PrintChecks(r.timing_checks, std::cout);
  return checks;
}

int RunCheckTiming(const CheckTimingOptions& o) {
  if (o.file.empty() && o.log.empty()) {
    std::cerr << "check-timing: give a scenario FILE or --log LOG\n";
    return kExitBadInput;
  }
  const auto overrides = scenarios::ParseOverrides(o.sets);
  std::string incomplete;  // why a recording is not whole; then the verdict is not "pass"
  const std::vector<plant::CheckResult> checks =
      o.log.empty() ? CheckRun(o, overrides) : CheckLog(o, overrides, &incomplete);
  if (!incomplete.empty()) {
    std::cout << "Overall: recording incomplete: " << incomplete << "\n";
    return kExitFailed;
  }
  const plant::Verdict worst = plant::WorstVerdict(checks);
  std::cout << "Overall: " << plant::ToString(worst) << "\n";
  return worst == plant::Verdict::kFail ? kExitFailed : kExitOk;
}

}  // namespace

Command AddCheckTimingCommand(CLI::App& app) {
  auto o = std::make_shared<CheckTimingOptions>();
  auto* check =
      app.add_subcommand("check-timing", "Timing and sampling-rule verdicts (no particle stage)");
  check->add_option("FILE", o->file, "Scenario file (with --log: optional, gives the geometry)")
      ->check(CLI::ExistingFile);
  check
      ->add_option("--log", o->log,
                   "Check a recorded LCM log of cut events instead of a simulated run")
      ->check(CLI::ExistingFile);
  check->add_option("--set", o->sets, kSetHelp)->type_name("KEY=VALUE");
  return {check, [o] { return RunCheckTiming(*o); }};
}

}  // namespace sampleline::twin
