#include "twin/cli/sweep_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "twin/cli/command_support.h"
#include "twin/interrupt.h"
#include "twin/run_budget.h"
#include "twin/sweep.h"
#include "twin/sweep_summary.h"

namespace sampleline::twin {
namespace {

struct SweepCommandOptions {
  std::string file;
  std::string out_dir = "results";
  int jobs = 1;
  std::string pass_model;
  std::vector<std::string> sets;
  bool force = false;
  RunCaps caps;
};

// A stopped sweep's word on stderr, and its exit status: 128 + the signal.
int ReportInterruptedSweep(const SweepOutcome& out) {
  std::string left;
  for (const std::string& point : out.unfinished) left += (left.empty() ? "" : ", ") + point;
  std::cerr << "sweep " << out.name << " " << out.interrupted << ": "
            << out.points.size() - out.unfinished.size() << " of " << out.points.size()
            << " points done (" << out.resumed << " resumed), kept in " << out.dir.string()
            << "; not done: " << left
            << " (a point stopped midway has its files marked partial); run the same command "
               "again to resume\n";
  return ProcessStopRequest().ExitStatus();
}

int RunSweepCommand(const SweepCommandOptions& o) {
  const auto specs = scenarios::LoadSweeps(o.file, Overrides(o.sets, 0, o.pass_model));
  for (const auto& spec : specs) CheckSweepBudget(spec, o.caps);
  RequireWritableFolder(o.out_dir, "--out", o.out_dir);
  SweepOptions options;
  options.out_dir = o.out_dir;
  options.jobs = o.jobs;
  options.pass_model = o.pass_model;
  options.force = o.force;
  // SIGINT and SIGTERM stop the points running; what completed is kept (interrupt.h).
  const InterruptHandlers interrupt_handlers;
  options.stop = &ProcessStopRequest();
  // Exit 1 when any point of any sweep failed (its timing checks, sampling rules, alarms or
  // increments: the point's own verdict), after every sweep has run.
  int status = kExitOk;
  for (const auto& spec : specs) {
    const SweepOutcome out = RunSweep(spec, options);
    if (!out.interrupted.empty()) return ReportInterruptedSweep(out);
    std::cout << "sweep " << out.name << ": " << out.points.size() << " points (" << out.ran
              << " run, " << out.resumed << " resumed) in " << out.wall_seconds << " s\n  "
              << (out.dir / "sweep.json").string() << "\n  " << (out.dir / "sweep.csv").string()
              << "\n  " << (out.dir / "report.html").string() << "\n";
    // A --jobs child or an mpirun rank other than 0 gathers nothing: its parent (rank 0)
    // reports the points' verdicts and exits with them.
    if (out.verdicts.empty()) continue;
    const std::vector<std::string> verdict = SweepVerdictLines(out);
    std::cout << "sweep " << out.name << ": " << verdict.front() << "\n";
    for (std::size_t i = 1; i < verdict.size(); ++i) std::cout << verdict[i] << "\n";
    if (out.FailedPoints() > 0) status = kExitFailed;
  }
  return status;
}

}  // namespace

Command AddSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepCommandOptions>();
  auto* sweep = app.add_subcommand("sweep", "Run every point and replicate of a sweep (resumable)");
  sweep->add_option("FILE", o->file, "Sweep or study file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("--out", o->out_dir, "Output folder")->capture_default_str();
  sweep->add_option("--jobs", o->jobs, "Points run in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sweep->add_option("--pass-model", o->pass_model, "Override the sweep's pass model")
      ->check(CLI::IsMember({"geometric", "dem", "liggghts"}));
  sweep->add_option("--set", o->sets, std::string(kSetHelp) + " (on every sweep's base)")
      ->type_name("KEY=VALUE");
  sweep->add_flag("--force", o->force,
                  "Run again the points whose results in --out hold another configuration");
  AddCapOptions(sweep, &o->caps);
  return {sweep, [o] { return RunSweepCommand(*o); }};
}

}  // namespace sampleline::twin
