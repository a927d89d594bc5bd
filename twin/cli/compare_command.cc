#include "twin/cli/compare_command.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "scenarios/scenario.h"
#include "twin/atomic_file.h"
#include "twin/comparison.h"
#include "twin/comparison_json.h"
#include "twin/comparison_report.h"
#include "twin/comparison_table.h"
#include "twin/cycle_figures.h"
#include "twin/interrupt.h"
#include "twin/output_lock.h"
#include "twin/run_fingerprint.h"

namespace sampleline::twin {
namespace {

namespace fs = std::filesystem;

// "results/cds_original_vs_cds_improved" below `parent`.
fs::path DefaultFolder(const fs::path& parent, const std::string& base, const std::string& whatif) {
  return parent / (fs::path(base).stem().string() + "_vs_" + fs::path(whatif).stem().string());
}

// Both scenarios as they will run: the what-if takes the baseline's seed and cycles unless
// the command line sets them, so that replicate i of both draws the same numbers.
struct Pair {
  scenarios::Scenario base, whatif;
  int replicates = 0;
  std::vector<std::string> notes;  // where the what-if's own seed, cycles, replicates differ
};

// The what-if file's own seed, cycles and replicates, where the pairing replaced them.
std::vector<std::string> PairingNotes(const CompareCommandOptions& o, const Pair& p) {
  const RunCommandOptions& r = o.run;
  const scenarios::Scenario own =
      scenarios::LoadScenario(o.whatif_file, Overrides(r.sets, r.cycles, r.pass_model, r.seed));
  std::vector<std::string> notes;
  const auto note = [&](const std::string& what, const std::string& mine,
                        const std::string& theirs) {
    if (mine != theirs) {
      notes.push_back(o.whatif_file + ": its " + what + " " + mine +
                      " replaced by the baseline's " + theirs + " (common random numbers)");
    }
  };
  note("seed", std::to_string(own.line.seed), std::to_string(p.whatif.line.seed));
  note("cycles", std::to_string(own.line.cycles), std::to_string(p.whatif.line.cycles));
  if (r.replicates == 0)
    note("replicates", std::to_string(own.replicates), std::to_string(p.replicates));
  return notes;
}
Pair LoadPair(const CompareCommandOptions& o) {
  const RunCommandOptions& r = o.run;
  Pair p;
  p.base = scenarios::LoadScenario(o.base_file, Overrides(r.sets, r.cycles, r.pass_model, r.seed));
  const std::string seed = r.seed.value_or(std::to_string(p.base.line.seed));
  const int cycles = r.cycles > 0 ? r.cycles : p.base.line.cycles;
  p.whatif = scenarios::LoadScenario(o.whatif_file, Overrides(r.sets, cycles, r.pass_model, seed));
  p.replicates = r.replicates > 0 ? r.replicates : p.base.replicates;
  std::vector<double> a, b;
  for (const auto& k : p.base.line.material.classes) a.push_back(k.diameter_m * 1e3);
  for (const auto& k : p.whatif.line.material.classes) b.push_back(k.diameter_m * 1e3);
  if (!SameClassSizes(a, b)) {
    throw std::invalid_argument(o.whatif_file + ": material.classes: other size classes than " +
                                o.base_file +
                                "; a paired difference per class needs the same "
                                "classes in both (allowed: the baseline's sizes)");
  }
  p.notes = PairingNotes(o, p);
  return p;
}

// Another configuration's results in either folder are refused before anything runs.
void RequireBothFolders(const Pair& p, const fs::path& dir, bool force) {
  TwinOptions t;
  t.replicates = p.replicates;
  RequireSameConfiguration(dir / "base", RunFingerprintOf(p.base, t),
                           scenarios::ResolveParameters(ScenarioAsRun(p.base, t)), force);
  RequireSameConfiguration(dir / "whatif", RunFingerprintOf(p.whatif, t),
                           scenarios::ResolveParameters(ScenarioAsRun(p.whatif, t)), force);
}

// One of the two runs into dir/<side>, its cycles recorded by `recorder`.
FolderRun RunSideInto(const CompareCommandOptions& o, const scenarios::Scenario& sc, int replicates,
                      const fs::path& folder, CycleFigureRecorder* recorder) {
  RunCommandOptions r = o.run;
  r.replicates = replicates;
  r.out_dir = folder.string();
  RunAdditions additions;
  additions.observers.push_back(recorder);
  additions.on_replicate = [recorder](int, int, const ReplicateRecord&) {
    recorder->EndReplicate();
  };
  return RunIntoFolder(r, sc, folder, additions);
}

}  // namespace

int RunComparison(const CompareCommandOptions& o) {
  if (!o.run.vtk_dir.empty())
    throw std::invalid_argument("--vtk: compare writes no VTK frames; run the scenario alone");
  if (o.run.resume)
    throw std::invalid_argument("--resume: compare runs both scenarios; give it no --resume");
  const Pair p = LoadPair(o);
  const fs::path dir = o.out_dir.empty() ? DefaultFolder("results", o.base_file, o.whatif_file)
                                         : fs::path(o.out_dir);
  RequireWritableFolder(dir, "--out", dir.string());
  const OutputFolderLock lock(dir);
  RequireBothFolders(p, dir, o.run.force);
  // The earlier comparison goes first: no moment shows it beside other runs' results.
  fs::remove(dir / "compare.json");
  fs::remove(dir / "compare.html");
  CycleFigureRecorder base_cycles, whatif_cycles;
  std::optional<RunResults> base, whatif;
  for (auto [sc, folder, recorder, results] :
       {std::tuple{&p.base, dir / "base", &base_cycles, &base},
        std::tuple{&p.whatif, dir / "whatif", &whatif_cycles, &whatif}}) {
    FolderRun run = RunSideInto(o, *sc, p.replicates, folder, recorder);
    if (!run.results) return run.status;
    *results = std::move(run.results);
    // SIGINT or SIGTERM (interrupt.h): the side's files are written, marked partial; a
    // comparison of a partial run would be paired over what happened to complete: none.
    if (const StopRequest& stop = ProcessStopRequest(); stop.stop()) {
      std::cerr << stop.Reason() << ": no comparison written; " << folder.string()
                << " holds what completed, marked partial\n";
      return stop.ExitStatus();
    }
  }
  Comparison c = CompareRuns(*base, base_cycles, *whatif, whatif_cycles, o.resolve_points);
  c.notes = p.notes;
  nlohmann::json j = ComparisonJson(c);
  j["folder"] = dir.string();
  j["base"]["folder"] = (dir / "base").string();
  j["whatif"]["folder"] = (dir / "whatif").string();
  WriteComparisonReport(j, *base, *whatif, dir / "compare.html");
  WriteFileAtomically(dir / "compare.json", j.dump(2) + "\n");
  PrintComparison(c, std::cout);
  std::cout << "\nResults: " << (dir / "compare.json").string() << "\n         "
            << (dir / "compare.html").string() << "\n         " << (dir / "base").string()
            << "/ and " << (dir / "whatif").string() << "/ (each run's results.json, report)\n\n";
  PrintComparisonOverall(c, std::cout);
  return c.failed() ? kExitFailed : kExitOk;
}

int CompareWithBaseline(const RunCommandOptions& o) {
  CompareCommandOptions c;
  c.base_file = o.baseline;
  c.whatif_file = o.file;
  c.out_dir = DefaultFolder(o.out_dir, o.baseline, o.file).string();
  c.resolve_points = o.resolve_points;
  c.run = o;
  return RunComparison(c);
}

Command AddCompareCommand(CLI::App& app) {
  auto o = std::make_shared<CompareCommandOptions>();
  auto seed_text = std::make_shared<std::string>();
  auto* cmd =
      app.add_subcommand("compare",
                         "Run a what-if beside its baseline with common random numbers and compare "
                         "them per size class (paired differences, intervals, significance)");
  cmd->add_option("BASE", o->base_file, "Baseline scenario file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("WHATIF", o->whatif_file, "What-if scenario file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out_dir,
                  "The comparison's folder (default results/<BASE>_vs_<WHATIF>): compare.json, "
                  "compare.html, base/ and whatif/");
  cmd->add_option("--resolve", o->resolve_points,
                  "The difference (percentage points) whose replicates needed are reported")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--replicates", o->run.replicates, "Replicates of both (default: the baseline's)")
      ->check(CLI::Range(1, 1000));
  auto* seed_opt =
      cmd->add_option("--seed", *seed_text, "Base seed of both (default: the baseline's)");
  cmd->add_option("--cycles", o->run.cycles, "Cycles of both (default: the baseline's)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--pass-model", o->run.pass_model,
                  "geometric, dem or liggghts for both (default: each scenario's)")
      ->check(CLI::IsMember({"geometric", "dem", "liggghts"}));
  cmd->add_option("--set", o->run.sets, std::string(kSetHelp) + " (both scenarios)")
      ->type_name("KEY=VALUE");
  cmd->add_option("--lcm-url", o->run.lcm_url,
                  "Publish both runs live on this LCM URL (default: $LCM_DEFAULT_URL, else none)");
  cmd->add_flag("--force", o->run.force,
                "Replace results of another configuration in base/ and whatif/ (else refused)");
  AddCapOptions(cmd, &o->run.caps);
  return {cmd, [o, seed_text, seed_opt] {
            if (*seed_opt) o->run.seed = *seed_text;
            return RunComparison(*o);
          }};
}

}  // namespace sampleline::twin
