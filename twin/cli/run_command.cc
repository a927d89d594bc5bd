#include "twin/cli/run_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "scenarios/scenario.h"
#include "twin/increments_csv.h"
#include "twin/interrupt.h"
#include "twin/output_lock.h"
#include "twin/progress.h"
#include "twin/report.h"
#include "twin/results_json.h"
#include "twin/run_fingerprint.h"
#include "twin/run_partial.h"
#include "twin/run_staging.h"
#include "twin/run_summary.h"
#include "twin/twin.h"
#include "twin/verdict.h"

namespace sampleline::twin {
namespace {

// The run's inputs before any work: its budget as it will run (command-line overrides
// applied) and the folders it writes. @throws std::invalid_argument.
void CheckRunInputs(const RunCommandOptions& o, const scenarios::Scenario& sc,
                    const scenarios::Scenario& planned, const RunCaps& run_caps,
                    const std::filesystem::path& dir) {
  CheckRunBudget(planned, run_caps);
  RequireWritableFolder(dir, "--out", o.out_dir);
  if (o.vtk_dir.empty()) return;
  if (sc.pass_model != "dem") {  // --pass-model is already applied as an override
    throw std::invalid_argument("--vtk " + o.vtk_dir +
                                ": the geometric pass model has no particles to write; add "
                                "--pass-model dem");
  }
  RequireWritableFolder(o.vtk_dir, "--vtk", o.vtk_dir);
}

// The run's options but its log and spool folders (the staging folder's, run_staging.h).
TwinOptions MakeTwinOptions(const RunCommandOptions& o) {
  TwinOptions options;
  options.max_events = o.caps.max_events;
  options.max_log_bytes = o.caps.max_log_bytes;
  options.replicates = o.replicates;
  // --seed is the scenario's seed (an override, checked strictly like the file's).
  options.pass_model = o.pass_model;
  options.realtime_factor = o.realtime;
  options.cycles = o.cycles;
  options.lcm_url = o.lcm_url;
  options.channel_prefix = o.channel_prefix;
  options.network_rate_limit_hz = o.lcm_rate_hz;
  options.vtk_dir = o.vtk_dir;
  return options;
}

// Writes the run's files into the staging folder and moves them into `dir`.
void WriteRunFiles(RunResults& r, StagedRunFolder& staged, const std::filesystem::path& dir) {
  // The logs were written into the staging folder; results.json names them where they land.
  for (ReplicateRecord& rep : r.replicates) {
    if (!rep.log_file.empty())
      rep.log_file = (dir / std::filesystem::path(rep.log_file).filename()).string();
  }
  WriteResultsJson(r, staged.staging() / "results.json");
  WriteIncrementsCsv(r, staged.staging() / "increments.csv");
  WriteReport(r, staged.staging() / "report.html");
  staged.Commit();
  // The spooled cycles are in the files now; their spool files go with the staging folder.
  for (ReplicateRecord& rep : r.replicates) rep.spool.reset();
}

// True when dir/results.json is a complete (not partial) run of this fingerprint.
bool HoldsCompleteResults(const std::filesystem::path& dir, const std::string& fingerprint) {
  const RecordedRun recorded = ReadRecordedRun(dir / "results.json");
  return recorded.present && recorded.fingerprint == fingerprint && !recorded.partial &&
         !recorded.overall.empty();
}

// Prints the run's summary and where its files are; returns the exit status.
int Report(const RunResults& r, const std::filesystem::path& dir, const std::string& vtk_dir) {
  const RunVerdict verdict = JudgeRun(r);
  PrintRunSummary(r, verdict, std::cout);
  std::cout << "\nResults: " << (dir / "results.json").string() << "\n         "
            << (dir / "increments.csv").string() << "\n         " << (dir / "report.html").string()
            << "\nLCM logs: " << dir.string() << "/replicate_*.lcmlog\n";
  if (!vtk_dir.empty()) std::cout << "VTK frames: " << vtk_dir << "/replicate_*/\n";
  std::cout << "\n";
  PrintOverall(verdict, std::cout, PartialSummary(r));
  return verdict.failed() ? kExitFailed : kExitOk;
}

// An interrupted run's word on stderr (its files are written and marked partial), and its
// exit status: 128 + the signal, whatever the verdict of what completed.
int InterruptedExit(const RunResults& r, const std::filesystem::path& dir) {
  const StopRequest& stop = ProcessStopRequest();
  if (r.interrupted.empty()) {
    std::fprintf(stderr, "%s after the last replicate completed: the results are complete\n",
                 stop.Reason().c_str());
  } else {
    std::fprintf(stderr, "%s; what completed is in %s, marked partial\n", PartialSummary(r).c_str(),
                 (dir / "results.json").c_str());
  }
  return stop.ExitStatus();
}

// Runs a scenario as `run` does; returns the exit status.
// @throws std::invalid_argument, scenarios::ScenarioError on bad input.
int RunScenarioCommand(const RunCommandOptions& o, const BaselineComparison& compare) {
  if (!o.baseline.empty()) return compare(o);
  const scenarios::Scenario sc =
      scenarios::LoadScenario(o.file, Overrides(o.sets, o.cycles, o.pass_model, o.seed));
  const std::filesystem::path dir = std::filesystem::path(o.out_dir) / sc.line.name;
  FolderRun run = RunIntoFolder(o, sc, dir);
  if (!run.results) return run.status;
  const int status = Report(*run.results, dir, o.vtk_dir);
  return ProcessStopRequest().stop() ? InterruptedExit(*run.results, dir) : status;
}

}  // namespace

FolderRun RunIntoFolder(const RunCommandOptions& o, const scenarios::Scenario& sc,
                        const std::filesystem::path& dir, const RunAdditions& additions) {
  // The budget of the run as it will run (command-line overrides applied), before any work.
  scenarios::Scenario planned = sc;
  if (o.replicates > 0) planned.replicates = o.replicates;
  RunCaps run_caps = o.caps;
  run_caps.live = !o.lcm_url.empty() || o.realtime > 0.0;  // as RunScenario decides it
  CheckRunInputs(o, sc, planned, run_caps, dir);
  // One writer per folder, and one configuration: the folder's results are replaced only
  // by this configuration's (an identical rerun), or with --force.
  const OutputFolderLock lock(dir);
  TwinOptions options = MakeTwinOptions(o);
  options.observers = additions.observers;
  const std::string fingerprint = RunFingerprintOf(sc, options);
  RequireSameConfiguration(dir, fingerprint,
                           scenarios::ResolveParameters(ScenarioAsRun(sc, options)), o.force);
  if (o.resume) {
    // A results.json is written last, into place, when the run ended (staged folder): with
    // this fingerprint and not partial (an interrupted run's, run_partial.h) it is this
    // run's result; its verdict is the exit code. A partial one is run again, whole.
    if (HoldsCompleteResults(dir, fingerprint)) {
      const RecordedRun recorded = ReadRecordedRun(dir / "results.json");
      std::cout << "resumed: " << dir.string() << " holds this configuration's results ("
                << recorded.overall << "); nothing run\n";
      return {std::nullopt, recorded.overall == "pass" ? kExitOk : kExitFailed};
    }
  }
  try {
    CheckFreeDisk(dir, EstimateRun(planned, run_caps), run_caps);
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return {std::nullopt, kExitFailed};
  }
  StagedRunFolder staged(dir);
  options.log_dir = staged.staging();
  options.spool_dir = staged.staging();  // the cycles go to disk as they retire (flat memory)
  // Progress per cycle on a terminal (quiet otherwise).
  const int n_replicates = o.replicates > 0 ? o.replicates : sc.replicates;
  const int n_cycles = sc.line.cycles;  // --cycles is already applied as an override
  Progress progress(n_replicates * n_cycles);
  options.on_cycle = [&](int replicate, int cycle, int of) {
    progress.Step("replicate " + std::to_string(replicate + 1) + "/" +
                  std::to_string(n_replicates) + ", cycle " + std::to_string(cycle + 1) + "/" +
                  std::to_string(of));
  };
  // SIGINT and SIGTERM stop the run where it is; what completed is written (interrupt.h).
  const InterruptHandlers interrupt_handlers;
  options.stop = &ProcessStopRequest();
  RunResults r = RunScenario(sc, options, [&](int i, int n, const ReplicateRecord& rep) {
    if (additions.on_replicate) additions.on_replicate(i, n, rep);
    if (rep.error.empty() || rep.interrupted) return;
    progress.Finish();
    std::fprintf(stderr, "replicate %d/%d FAILED after %zu cycle(s): %s\n", i + 1, n,
                 static_cast<std::size_t>(rep.digest.cycles()), rep.error.c_str());
  });
  progress.Finish();
  if (!r.interrupted.empty() && HoldsCompleteResults(dir, fingerprint)) {
    // The folder's results are this configuration's, complete: the same run again, cut
    // short, would only replace them with less of themselves.
    std::fprintf(stderr, "%s; %s keeps its earlier complete results of this configuration\n",
                 PartialSummary(r).c_str(), dir.c_str());
    return {std::nullopt, ProcessStopRequest().ExitStatus()};
  }
  WriteRunFiles(r, staged, dir);
  return {std::move(r), kExitOk};
}

Command AddRunCommand(CLI::App& app, BaselineComparison compare) {
  auto o = std::make_shared<RunCommandOptions>();
  auto seed_text = std::make_shared<std::string>();
  auto* run = app.add_subcommand("run", "Run a configuration and print the per-class summary");
  run->add_option("FILE", o->file, "Scenario file (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("--replicates", o->replicates, "Replicates (default: the scenario's)")
      ->check(CLI::Range(1, 1000));
  auto* seed_opt = run->add_option("--seed", *seed_text, "Base seed (default: the scenario's)");
  run->add_option("--out", o->out_dir, "Output folder (results/<name>/ below it)")
      ->capture_default_str();
  run->add_option("--pass-model", o->pass_model,
                  "geometric, dem or liggghts (default: the scenario's)")
      ->check(CLI::IsMember({"geometric", "dem", "liggghts"}));
  run->add_option("--realtime", o->realtime,
                  "Pace at K x real time (0, the default: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--cycles", o->cycles, "Cycles (default: the scenario's)")
      ->check(CLI::Range(1, 100000));
  run->add_option("--lcm-url", o->lcm_url,
                  "Publish live on this LCM URL (default: $LCM_DEFAULT_URL, else none)");
  run->add_option("--channel-prefix", o->channel_prefix, "Prefix of every LCM channel")
      ->capture_default_str();
  run->add_option("--lcm-rate", o->lcm_rate_hz,
                  "On udpm://, at most this many messages per second (listeners keep a "
                  "30-message queue); 0: no limit")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  run->add_option("--set", o->sets, kSetHelp)->type_name("KEY=VALUE");
  run->add_option("--vtk", o->vtk_dir,
                  "Write VTK frames of every particle-stage pass under DIR/replicate_N/ "
                  "(ParaView; needs --pass-model dem)");
  run->add_flag("--force", o->force,
                "Replace results of another configuration in the output folder (else refused)");
  run->add_flag("--resume", o->resume,
                "Keep the output folder's results when they are this configuration's (same "
                "fingerprint) and exit with their verdict; else run");
  auto* baseline_opt =
      run->add_option("--baseline", o->baseline,
                      "Compare with this baseline scenario, replicate by replicate (as `compare "
                      "BASELINE FILE`; the folder is --out/<baseline>_vs_<file>)")
          ->check(CLI::ExistingFile);
  run->add_option("--resolve", o->resolve_points,
                  "With --baseline: the difference (percentage points) whose replicates "
                  "needed are reported")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->needs(baseline_opt);
  AddCapOptions(run, &o->caps);
  return {run, [o, seed_text, seed_opt, compare] {
            if (*seed_opt) o->seed = *seed_text;
            return RunScenarioCommand(*o, compare);
          }};
}

}  // namespace sampleline::twin
