// sampleline: the command-line program.
//
// Exit status (all subcommands): 0 success; 1 the run or the checks failed (check-timing:
// at least one verdict is "fail"); 2 bad input (scenario, sweep or log file, or flags);
// 3 an internal error.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "messaging/replay.h"
#include "plant_models/checks/checks.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "scenarios/scenario.h"
#include "twin/cli/calibrate_command.h"
#include "twin/cli/compare_pass_cli.h"
#include "twin/cli/dashboard_command.h"
#include "twin/progress.h"
#include "twin/report.h"
#include "twin/results.h"
#include "twin/run_budget.h"
#include "twin/run_summary.h"
#include "twin/sweep.h"
#include "twin/timeline.h"
#include "twin/twin.h"
#include "twin/verdict.h"
#include "twin/version.h"

namespace {

using namespace sampleline;  // NOLINT(google-build-using-namespace): a program's main file

constexpr int kOk = 0, kFailed = 1, kBadInput = 2, kInternal = 3;

std::string DefaultLcmUrl() {
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env ? env : "";
}

void PrintChecks(const std::vector<plant::CheckResult>& checks, std::ostream& out) {
  for (const auto& c : checks) {
    out << "  " << std::left << std::setw(5) << plant::ToString(c.verdict) << " " << std::setw(28)
        << c.rule << std::right;
    if (c.cycle >= 0) out << " cycle " << c.cycle + 1 << ":";
    out << " " << c.text << "\n";
  }
}

// The output folder must be writable before a run starts (a user mistake, exit 2, not a
// failure after minutes of simulation). @throws std::invalid_argument saying what to do.
void RequireWritableFolder(const std::filesystem::path& dir, const std::string& flag,
                           const std::string& value) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) {
    const std::filesystem::path probe = dir / ".sampleline_write_test";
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

// The `--set` flags, then the run's own flags that the cross-field checks depend on, as
// overrides: validated exactly like the file.
std::vector<scenarios::Override> Overrides(const std::vector<std::string>& sets, int cycles,
                                           const std::string& pass_model,
                                           const std::optional<std::string>& seed = {}) {
  std::vector<scenarios::Override> o = scenarios::ParseOverrides(sets);
  if (seed) o.push_back({"seed", *seed, "--seed " + *seed});
  if (cycles > 0)
    o.push_back({"cycles", std::to_string(cycles), "--cycles " + std::to_string(cycles)});
  if (!pass_model.empty()) o.push_back({"pass_model", pass_model, "--pass-model " + pass_model});
  return o;
}

// The caps of docs/reliability.md, on every command that runs or validates a scenario.
void AddCapOptions(CLI::App* command, twin::RunCaps* caps) {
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
      ->add_option("--max-ode-work", caps->max_ode_work,
                   "Refuse a run past this much ODE work (default-pile steps, ~1.5 ms each)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

int Run(const std::string& file, int replicates, const std::optional<std::string>& seed,
        const std::string& out_dir, const std::string& pass_model, double realtime, int cycles,
        const std::string& lcm_url, const std::string& prefix, double lcm_rate,
        const std::vector<std::string>& sets, const std::string& vtk_dir,
        const twin::RunCaps& caps) {
  const scenarios::Scenario sc =
      scenarios::LoadScenario(file, Overrides(sets, cycles, pass_model, seed));
  // The budget of the run as it will run (command-line overrides applied), before any work.
  scenarios::Scenario planned = sc;
  if (replicates > 0) planned.replicates = replicates;
  twin::RunCaps run_caps = caps;
  run_caps.live = !lcm_url.empty() || realtime > 0.0;  // as RunScenario decides it
  twin::CheckRunBudget(planned, run_caps);
  const std::filesystem::path dir = std::filesystem::path(out_dir) / sc.line.name;
  RequireWritableFolder(dir, "--out", out_dir);
  if (!vtk_dir.empty()) {
    if (sc.pass_model != "dem") {  // --pass-model is already applied as an override
      throw std::invalid_argument("--vtk " + vtk_dir +
                                  ": the geometric pass model has no particles to write; add "
                                  "--pass-model dem");
    }
    RequireWritableFolder(vtk_dir, "--vtk", vtk_dir);
  }
  try {
    twin::CheckFreeDisk(dir, twin::EstimateRun(planned, run_caps), run_caps);
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kFailed;
  }
  twin::TwinOptions options;
  options.max_events = caps.max_events;
  options.max_log_bytes = caps.max_log_bytes;
  options.replicates = replicates;
  // --seed is the scenario's seed (an override, checked strictly like the file's).
  options.pass_model = pass_model;
  options.realtime_factor = realtime;
  options.cycles = cycles;
  options.lcm_url = lcm_url;
  options.channel_prefix = prefix;
  options.network_rate_limit_hz = lcm_rate;
  options.log_dir = dir;
  options.spool_dir = dir;  // the cycles go to disk as they retire (flat memory)
  options.vtk_dir = vtk_dir;
  // Progress per cycle on a terminal (quiet otherwise).
  const int n_replicates = replicates > 0 ? replicates : sc.replicates;
  const int n_cycles = sc.line.cycles;  // --cycles is already applied as an override
  twin::Progress progress(n_replicates * n_cycles);
  options.on_cycle = [&](int replicate, int cycle, int of) {
    progress.Step("replicate " + std::to_string(replicate + 1) + "/" +
                  std::to_string(n_replicates) + ", cycle " + std::to_string(cycle + 1) + "/" +
                  std::to_string(of));
  };
  const twin::RunResults r =
      twin::RunScenario(sc, options, [&](int i, int n, const twin::ReplicateRecord& rep) {
        if (rep.error.empty()) return;
        progress.Finish();
        std::fprintf(stderr, "replicate %d/%d FAILED after %zu cycle(s): %s\n", i + 1, n,
                     static_cast<std::size_t>(rep.digest.cycles()), rep.error.c_str());
      });
  progress.Finish();
  twin::WriteResultsJson(r, dir / "results.json");
  twin::WriteIncrementsCsv(r, dir / "increments.csv");
  twin::WriteReport(r, dir / "report.html");
  const twin::RunVerdict verdict = twin::JudgeRun(r);
  twin::PrintRunSummary(r, verdict, std::cout);
  std::cout << "\nResults: " << (dir / "results.json").string() << "\n         "
            << (dir / "increments.csv").string() << "\n         " << (dir / "report.html").string()
            << "\nLCM logs: " << dir.string() << "/replicate_*.lcmlog\n";
  if (!vtk_dir.empty()) std::cout << "VTK frames: " << vtk_dir << "/replicate_*/\n";
  std::cout << "\n";
  twin::PrintOverall(verdict, std::cout);
  return verdict.failed() ? kFailed : kOk;
}

int Sweep(const std::string& file, const std::string& out_dir, int jobs,
          const std::string& pass_model, const std::vector<std::string>& sets,
          const twin::RunCaps& caps) {
  const auto specs = scenarios::LoadSweeps(file, Overrides(sets, 0, pass_model));
  for (const auto& spec : specs) twin::CheckSweepBudget(spec, caps);
  RequireWritableFolder(out_dir, "--out", out_dir);
  twin::SweepOptions options;
  options.out_dir = out_dir;
  options.jobs = jobs;
  options.pass_model = pass_model;
  for (const auto& spec : specs) {
    const twin::SweepOutcome o = twin::RunSweep(spec, options);
    std::cout << "sweep " << o.name << ": " << o.points.size() << " points (" << o.ran << " run, "
              << o.resumed << " resumed) in " << o.wall_seconds << " s\n  "
              << (o.dir / "sweep.json").string() << "\n  " << (o.dir / "sweep.csv").string()
              << "\n  " << (o.dir / "report.html").string() << "\n";
  }
  return kOk;
}

int CheckTiming(const std::string& file, const std::string& log,
                const std::vector<std::string>& sets) {
  const auto overrides = scenarios::ParseOverrides(sets);
  std::vector<plant::CheckResult> checks;
  std::string incomplete;  // why a recording is not whole; then the verdict is not "pass"
  if (!log.empty()) {
    // Cut sequences from a log (the twin's, or plant instrumentation's with our types);
    // the scenario file, when given, supplies the geometry and timing figures.
    plant::LineConfig config;
    config = file.empty() ? scenarios::DefaultScenario(overrides).line
                          : scenarios::LoadScenario(file, overrides).line;
    const twin::LogTimelines read = twin::TimelinesFromLog(log);
    std::cout << "Timing of " << read.timelines.size() << " recorded cycle(s) in " << log << " ("
              << read.reading << "):\n";
    for (int c : read.unchecked_cycles) {
      std::cout << "  cycle " << c + 1 << " not checked: the recording ends before its summary\n";
    }
    if (read.recording.state == messaging::RecordingState::kIncomplete) {
      incomplete = read.recording.text;
    }
    checks = plant::CheckTiming(read.timelines, plant::TimingGeometry::FromConfig(config));
  } else {
    const scenarios::Scenario sc = scenarios::LoadScenario(file, overrides);
    plant::GeometricPassModel geometric(sc.geometric);  // no particle stage: timing needs no DEM
    const plant::LineResults r = plant::RunLine(sc.line, geometric);
    std::cout << "Sampling rules of " << sc.line.name << ":\n";
    PrintChecks(r.rule_checks, std::cout);
    std::cout << "Timing (" << r.cycles.size() << " cycle(s), geometric pass model):\n";
    checks = r.rule_checks;
    checks.insert(checks.end(), r.timing_checks.begin(), r.timing_checks.end());
    PrintChecks(r.timing_checks, std::cout);
  }
  if (!log.empty()) PrintChecks(checks, std::cout);
  if (!incomplete.empty()) {
    std::cout << "Overall: recording incomplete: " << incomplete << "\n";
    return kFailed;
  }
  const plant::Verdict worst = plant::WorstVerdict(checks);
  std::cout << "Overall: " << plant::ToString(worst) << "\n";
  return worst == plant::Verdict::kFail ? kFailed : kOk;
}

int Describe() {
  std::cout << "Scenario parameters (plant units; SI inside the twin):\n\n";
  for (const auto& p : scenarios::DescribeParameters()) {
    std::cout << p.key << (p.required ? "  (required)" : "") << "\n    " << p.meaning
              << "\n    type " << p.type << (p.unit.empty() ? "" : ", unit " + p.unit)
              << ", default " << p.default_text << "\n    allowed: " << p.allowed << "\n";
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sampleline: digital twin of a mining plant's feed sampling line"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("sampleline ") + twin::ProgramVersion());
  app.footer("Exit status: 0 success, 1 run or checks failed, 2 bad input, 3 internal error.");

  std::string file, out_dir = "results", pass_model, lcm_url = DefaultLcmUrl(),
                    prefix = "SAMPLELINE_", log;
  int replicates = 0, cycles = 0, jobs = 1, port = 8080;
  std::string seed_text;
  double realtime = 0.0, speed = 1.0;
  std::vector<std::string> sets;
  const std::string set_help =
      "Set a scenario key over the file, validated like the file (repeatable): "
      "--set vezin.aperture_mm=45";

  auto* run = app.add_subcommand("run", "Run a configuration and print the per-class summary");
  run->add_option("FILE", file, "Scenario file (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("--replicates", replicates, "Replicates (default: the scenario's)")
      ->check(CLI::Range(1, 1000));
  auto* seed_opt = run->add_option("--seed", seed_text, "Base seed (default: the scenario's)");
  run->add_option("--out", out_dir, "Output folder (results/<name>/ below it)")
      ->capture_default_str();
  run->add_option("--pass-model", pass_model,
                  "geometric, dem or liggghts (default: the scenario's)")
      ->check(CLI::IsMember({"geometric", "dem", "liggghts"}));
  run->add_option("--realtime", realtime, "Pace at K x real time (default: as fast as possible)")
      ->check(CLI::PositiveNumber);
  run->add_option("--cycles", cycles, "Cycles (default: the scenario's)")
      ->check(CLI::Range(1, 100000));
  run->add_option("--lcm-url", lcm_url,
                  "Publish live on this LCM URL (default: $LCM_DEFAULT_URL, else none)");
  run->add_option("--channel-prefix", prefix, "Prefix of every LCM channel")->capture_default_str();
  double lcm_rate = 1000.0;
  run->add_option("--lcm-rate", lcm_rate,
                  "On udpm://, at most this many messages per second (listeners keep a "
                  "30-message queue); 0: no limit")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  run->add_option("--set", sets, set_help)->type_name("KEY=VALUE");
  std::string vtk_dir;
  run->add_option("--vtk", vtk_dir,
                  "Write VTK frames of every particle-stage pass under DIR/replicate_N/ "
                  "(ParaView; needs --pass-model dem)");

  twin::RunCaps caps;
  AddCapOptions(run, &caps);

  auto* sweep = app.add_subcommand("sweep", "Run every point and replicate of a sweep (resumable)");
  sweep->add_option("FILE", file, "Sweep or study file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("--out", out_dir, "Output folder")->capture_default_str();
  sweep->add_option("--jobs", jobs, "Points run in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sweep->add_option("--pass-model", pass_model, "Override the sweep's pass model")
      ->check(CLI::IsMember({"geometric", "dem", "liggghts"}));
  sweep->add_option("--set", sets, set_help + " (on every sweep's base)")->type_name("KEY=VALUE");
  AddCapOptions(sweep, &caps);

  auto* check =
      app.add_subcommand("check-timing", "Timing and sampling-rule verdicts (no particle stage)");
  check->add_option("FILE", file, "Scenario file (with --log: optional, gives the geometry)")
      ->check(CLI::ExistingFile);
  check
      ->add_option("--log", log,
                   "Check a recorded LCM log of cut events instead of a simulated run")
      ->check(CLI::ExistingFile);
  check->add_option("--set", sets, set_help)->type_name("KEY=VALUE");

  auto* validate =
      app.add_subcommand("validate", "Check a scenario or sweep file against the schema");
  validate->add_option("FILE", file, "Scenario or sweep file")
      ->required()
      ->check(CLI::ExistingFile);
  validate->add_option("--set", sets, set_help)->type_name("KEY=VALUE");
  AddCapOptions(validate, &caps);

  app.add_subcommand("describe",
                     "List every scenario parameter with unit, default, range and meaning");

  auto* replay = app.add_subcommand("replay", "Republish an LCM log");
  replay->add_option("LOG", log, "LCM log file")->required()->check(CLI::ExistingFile);
  replay->add_option("--speed", speed, "Replay speed factor (0: as fast as possible)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  replay->add_option("--lcm-url", lcm_url, "Where to publish (default: $LCM_DEFAULT_URL)");
  replay->add_option("--channel-prefix", prefix, "Prefix of the recorded twin's channels")
      ->capture_default_str();

  twin::ComparePassOptions compare_options;
  auto* compare = twin::AddComparePassCommand(app, &compare_options);
  auto* dash = app.add_subcommand("dashboard", "Serve the live dashboard (127.0.0.1 by default)");
  std::string bind = "127.0.0.1";
  dash->add_option("--lcm-url", lcm_url, "LCM URL to listen on (default: $LCM_DEFAULT_URL)");
  dash->add_option("--port", port, "HTTP port")->capture_default_str()->check(CLI::Range(1, 65535));
  dash->add_option("--bind", bind, "Address to listen on")->capture_default_str();
  dash->add_option("--channel-prefix", prefix, "Prefix of the twin's channels")
      ->capture_default_str();

  const twin::CalibrateCommand calibrate(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }

  try {
    if (*run) {
      return Run(file, replicates, *seed_opt ? std::optional(seed_text) : std::nullopt, out_dir,
                 pass_model, realtime, cycles, lcm_url, prefix, lcm_rate, sets, vtk_dir, caps);
    }
    if (*sweep) return Sweep(file, out_dir, jobs, pass_model, sets, caps);
    if (*check) {
      if (file.empty() && log.empty()) {
        std::cerr << "check-timing: give a scenario FILE or --log LOG\n";
        return kBadInput;
      }
      return CheckTiming(file, log, sets);
    }
    if (*validate) {
      // A sweep file has a base or an include; anything else is a scenario.
      if (scenarios::IsSweepFile(file)) {
        const auto specs = scenarios::LoadSweeps(file, scenarios::ParseOverrides(sets));
        for (const auto& spec : specs) twin::CheckSweepBudget(spec, caps);
        std::cout << file << ": valid sweep file (" << specs.size() << " sweep(s))\n";
      } else {
        const auto sc = scenarios::LoadScenario(file, scenarios::ParseOverrides(sets));
        twin::CheckRunBudget(sc, caps);
        std::cout << file << ": valid scenario '" << sc.line.name << "'\n";
      }
      return kOk;
    }
    if (app.got_subcommand("describe")) return Describe();
    if (*replay) {
      // Read the log once before sending anything: refuse what is not a recording.
      const auto scan = messaging::ReadRecordedLog(log, prefix, /*keep_messages=*/false);
      const auto recording = messaging::AssessRecording(scan, log, prefix);
      if (recording.state == messaging::RecordingState::kNotARecording) {
        throw std::invalid_argument(recording.text);
      }
      const auto stats = messaging::ReplayLog(log, speed, lcm_url);
      std::cout << "replayed " << stats.messages << " message(s) from " << log << " ("
                << messaging::DescribeReading(scan) << ")\n";
      if (recording.state == messaging::RecordingState::kIncomplete) {
        std::cout << "recording incomplete: " << recording.text << "\n";
        return kFailed;
      }
      return kOk;
    }
    if (*compare) return twin::ComparePassCommand(compare_options);
    if (*dash) return twin::RunDashboardCommand(lcm_url, bind, port, prefix);
    if (calibrate.parsed()) return calibrate.Run();
  } catch (const scenarios::ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kInternal;
  }
  return kInternal;
}
