#include "twin/sweep.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "twin/atomic_file.h"
#include "twin/increments_csv.h"
#include "twin/labels.h"
#include "twin/output_lock.h"
#include "twin/progress.h"
#include "twin/report.h"
#include "twin/results_json.h"
#include "twin/run_fingerprint.h"
#include "twin/sweep_point.h"
#include "twin/sweep_report.h"
#include "twin/sweep_shards.h"
#include "twin/sweep_tables.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

TwinOptions PointOptions(const scenarios::SweepSpec& spec, const SweepOptions& options) {
  TwinOptions to;
  to.replicates = spec.replicates;
  to.seed = spec.seed;
  to.pass_model = options.pass_model;
  to.stop = options.stop;
  return to;
}

// What a point's results.json must say to stand for the request.
struct PointRequest {
  std::string fingerprint;
  std::vector<scenarios::ResolvedParameter> parameters;  // for the message when it differs
};

PointRequest RequestOf(const scenarios::SweepSpec& spec, const SweepOptions& options,
                       std::size_t k) {
  const scenarios::Scenario sc = PointScenario(spec, k);
  const TwinOptions to = PointOptions(spec, options);
  return {RunFingerprintOf(sc, to), scenarios::ResolveParameters(ScenarioAsRun(sc, to))};
}

enum class PointState { kAbsent, kDone, kOther };

// kDone when the point's results.json parses, its fingerprint is the request's and every
// replicate ran to its end (then read into `out`); kOther when it holds another
// configuration (`other` says how). A replicate stopped midway (a run-time cap, an error)
// is no result to keep: the point runs again, under the caps given now.
PointState LoadFinishedPoint(const std::filesystem::path& file, const scenarios::SweepSpec& spec,
                             double value, const PointRequest& request, RunResults* out,
                             std::string* other = nullptr) {
  if (!std::filesystem::exists(file)) return PointState::kAbsent;
  try {
    RunResults r = ReadResultsJson(file);
    if (r.fingerprint != request.fingerprint || r.sweep_parameter != spec.parameter ||
        r.sweep_value != value) {
      if (other)
        *other = DescribeDifference({true, r.fingerprint, r.parameters, ""}, request.parameters);
      return PointState::kOther;
    }
    // An interrupted point (run_partial.h) is no result either, even when it stopped
    // between replicates and none of those it ran has an error.
    if (!r.interrupted.empty()) return PointState::kAbsent;
    for (const ReplicateRecord& rep : r.replicates) {
      if (!rep.error.empty()) return PointState::kAbsent;
    }
    *out = std::move(r);
    return PointState::kDone;
  } catch (const std::exception&) {
    return PointState::kAbsent;  // unreadable (not a results.json this program finished)
  }
}

// Every point from its results.json, as a resumed sweep takes them (after other processes
// ran them). @throws std::runtime_error naming the points that are missing.
void GatherPoints(const scenarios::SweepSpec& spec, const SweepOptions& options,
                  SweepOutcome* outcome) {
  std::string missing;
  for (std::size_t k = 0; k < spec.PointCount(); ++k) {
    const auto file = outcome->dir / PointDirName(spec, k) / "results.json";
    if (LoadFinishedPoint(file, spec, spec.Value(k), RequestOf(spec, options, k),
                          &outcome->points[k]) != PointState::kDone) {
      missing += (missing.empty() ? "" : ", ") + PointDirName(spec, k);
    }
  }
  if (!missing.empty()) {
    throw std::runtime_error("sweep " + spec.name + ": no complete results for " + missing);
  }
}

// One point: the base with the swept value, run and written into its folder under
// `sweep_dir`; results.json last, as its presence marks the point done (an earlier
// configuration's is removed first: the folder never shows it beside this run's files).
RunResults RunPoint(const scenarios::SweepSpec& spec, const SweepOptions& options, std::size_t k,
                    const std::filesystem::path& sweep_dir, Progress& progress,
                    const std::string& resumed_note) {
  const scenarios::Scenario sc = PointScenario(spec, k);
  TwinOptions to = PointOptions(spec, options);
  // Inside a point, the cycle being run (a particle-stage point takes minutes).
  const std::string point = PointDirName(spec, k);
  to.on_cycle = [&progress, &spec, &resumed_note, point](int rep, int cycle, int cycles) {
    progress.Note("sweep " + spec.name + resumed_note + ": " + point + ", replicate " +
                  std::to_string(rep + 1) + "/" + std::to_string(spec.replicates) + ", cycle " +
                  std::to_string(cycle + 1) + "/" + std::to_string(cycles));
  };
  const auto dir = sweep_dir / point;
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "results.json");
  RunResults r = RunScenario(sc, to);
  r.sweep_parameter = spec.parameter;
  r.sweep_value = spec.Value(k);
  WriteIncrementsCsv(r, dir / "increments.csv");
  WriteReport(r, dir / "report.html");
  WriteResultsJson(r, dir / "results.json");  // last: its presence marks the point done
  return r;
}

// The points a previous run finished for this very request (their results.json is there
// with the request's fingerprint) are read back and counted as resumed; the rest are to
// run. @throws std::invalid_argument when points hold another configuration's results,
// unless --force (then they run again).
std::vector<bool> ResumeFinishedPoints(const scenarios::SweepSpec& spec,
                                       const SweepOptions& options, SweepOutcome* outcome) {
  const std::size_t n = spec.PointCount();
  outcome->points.resize(n);
  std::vector<bool> done(n, false);
  std::string others;
  int other_count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::string point = PointDirName(spec, k);
    std::string how;
    const PointState state =
        LoadFinishedPoint(outcome->dir / point / "results.json", spec, spec.Value(k),
                          RequestOf(spec, options, k), &outcome->points[k], &how);
    done[k] = state == PointState::kDone;
    if (done[k]) ++outcome->resumed;
    if (state == PointState::kOther && ++other_count == 1) others = point + ": " + how;
  }
  if (other_count > 0 && !options.force) {
    throw std::invalid_argument(
        "sweep " + spec.name + ": " + outcome->dir.string() + " holds " +
        std::to_string(other_count) + " point(s) of another configuration (" + others +
        (other_count > 1 ? "; and " + std::to_string(other_count - 1) + " more" : "") +
        "); a sweep resumes only its own points: choose another folder with --out DIR, or add "
        "--force to run them again");
  }
  return done;
}

// One writer per folder: the sweep's own process; its --jobs children and mpirun ranks
// share the folder with it by design (rank 0 holds it). Null: shared.
std::unique_ptr<OutputFolderLock> LockSweepFolder(const Shard& shard,
                                                  const std::filesystem::path& dir) {
  if (shard.child() || shard.index != 0) return nullptr;
  return std::make_unique<OutputFolderLock>(dir);
}

// A point's failure as the sweep reports it: a write error keeps its type (a full disk is
// exit 1, not an internal error).
[[noreturn]] void ThrowSweepFailure(const std::string& message, const std::exception_ptr& cause) {
  try {
    if (cause) std::rethrow_exception(cause);
  } catch (const std::system_error&) {
    throw;
  } catch (...) {
  }
  throw std::runtime_error(message);
}

bool Stopped(const SweepOptions& options) {
  return options.stop != nullptr && options.stop->stop();
}

// Whether a stopped sweep left points to a rerun (stopped midway, their results.json
// marked partial, or not run: those without a finished results.json); if it did, says so
// in `outcome`. A stop after the last point finished leaves none.
bool LeftUnfinished(const scenarios::SweepSpec& spec, const SweepOptions& options,
                    SweepOutcome* outcome) {
  if (!Stopped(options)) return false;
  for (std::size_t k = 0; k < spec.PointCount(); ++k) {
    const std::string point = PointDirName(spec, k);
    RunResults finished;
    if (LoadFinishedPoint(outcome->dir / point / "results.json", spec, spec.Value(k),
                          RequestOf(spec, options, k), &finished) != PointState::kDone)
      outcome->unfinished.push_back(point);
  }
  if (outcome->unfinished.empty()) return false;
  outcome->interrupted = options.stop->Reason();
  outcome->ran =
      static_cast<int>(spec.PointCount() - outcome->unfinished.size()) - outcome->resumed;
  return true;
}

// The first failure of the points a process ran: its message and its exception (to keep
// a write error's type); an empty message: none failed.
struct PointsFailure {
  std::string message;
  std::exception_ptr cause;
};

// Runs this process's points (its shard's, not done) `jobs` at a time, with progress per
// point and an ETA from the points run so far (resumed points took no time, so they are
// not counted in the rate; on a terminal only).
PointsFailure RunPointsHere(const scenarios::SweepSpec& spec, const SweepOptions& options,
                            const Shard& shard, const std::vector<bool>& done, int jobs,
                            bool progress_on, SweepOutcome* outcome) {
  const std::size_t n = spec.PointCount();
  Progress progress(static_cast<int>(n) - outcome->resumed, progress_on);
  const std::string resumed_note =
      outcome->resumed > 0 ? " (" + std::to_string(outcome->resumed) + " resumed)" : "";
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  PointsFailure failure;
  auto worker = [&] {
    for (;;) {
      const std::size_t k = next++;
      if (k >= n || Stopped(options)) return;  // a stopped sweep starts no point
      if (done[k] || !shard.Mine(k)) continue;
      try {
        outcome->points[k] = RunPoint(spec, options, k, outcome->dir, progress, resumed_note);
        progress.Step("sweep " + spec.name + resumed_note + ": " + PointDirName(spec, k));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!failure.cause) failure.cause = std::current_exception();
        if (failure.message.empty()) {
          failure.message =
              "sweep " + spec.name + " failed at " + PointDirName(spec, k) + ": " + e.what();
        }
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  progress.Finish();
  return failure;
}

// Each point's name, values and verdict, the verdict from its results.json (as every way of
// running the sweep leaves it).
void DescribePoints(const scenarios::SweepSpec& spec, SweepOutcome* outcome) {
  outcome->parameter = spec.parameter;
  outcome->parameter_2 = spec.parameter_2;
  for (std::size_t k = 0; k < spec.PointCount(); ++k) {
    outcome->point_names.push_back(PointDirName(spec, k));
    outcome->values.push_back(spec.Value(k));
    if (spec.grid()) outcome->values_2.push_back(spec.Value2(k));
    outcome->verdicts.push_back(
        ReadPointVerdict(outcome->dir / outcome->point_names.back() / "results.json"));
  }
}

}  // namespace

SweepOutcome RunSweep(const scenarios::SweepSpec& spec, const SweepOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Shard shard = ShardFromEnvironment();
  SweepOutcome outcome;
  outcome.name = spec.name;
  outcome.dir = options.out_dir / spec.name;
  if (shard.child() && shard.sweep != spec.name) return outcome;  // another child's sweep
  std::filesystem::create_directories(outcome.dir);
  const std::unique_ptr<OutputFolderLock> folder_lock = LockSweepFolder(shard, outcome.dir);
  const std::size_t n = spec.PointCount();
  const std::vector<bool> done = ResumeFinishedPoints(spec, options, &outcome);
  const std::string model = options.pass_model.empty() ? spec.base.pass_model : options.pass_model;
  const bool particles = model == "dem" || model == "liggghts";
  const bool progress_on = options.progress && shard.count == 1;
  // The end of every way of running: the tables from all points.
  auto finish = [&] {
    outcome.ran = static_cast<int>(n) - outcome.resumed;
    DescribePoints(spec, &outcome);
    outcome.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    WriteSweepTables(outcome, outcome.dir);
    WriteSweepReport(outcome, outcome.dir / "report.html");
    return outcome;
  };
  if (particles && options.jobs > 1 && shard.count == 1) {
    // Bullet keeps process-wide state (contact thresholds, the contact callback, the task
    // scheduler): particle-engine points run in parallel as processes (sweep_shards.h).
    if (progress_on) {
      std::fprintf(stderr, "sweep %s: %d points in %d processes\n", spec.name.c_str(),
                   static_cast<int>(n) - outcome.resumed, options.jobs);
    }
    RunSweepChildren(spec.name, options.jobs, outcome.dir / ".jobs", options.stop);
    if (LeftUnfinished(spec, options, &outcome)) return outcome;
    GatherPoints(spec, options, &outcome);
    return finish();
  }
  // Threads only for the geometric model: two particle-engine runs cannot share a process
  // (above); a rank or a child runs its points one after another.
  const int jobs = particles || shard.count > 1 ? 1 : std::max(1, options.jobs);
  const PointsFailure failure =
      RunPointsHere(spec, options, shard, done, jobs, progress_on, &outcome);
  if (LeftUnfinished(spec, options, &outcome)) {
    // Each rank (or child) keeps its own points and waits for no other. A rank marks
    // nothing: mpirun sends the signal to every rank, and ends the job when one exits
    // with a status other than 0 (docs/sweeps.md).
    if (!failure.message.empty()) std::fprintf(stderr, "%s\n", failure.message.c_str());
    return outcome;
  }
  if (shard.mpi) {
    MarkRankDone(outcome.dir, shard, failure.message);
    if (!failure.message.empty()) ThrowSweepFailure(failure.message, failure.cause);
    if (shard.index != 0) return outcome;  // rank 0 gathers
    WaitForRanks(outcome.dir, shard);
  }
  if (!failure.message.empty()) ThrowSweepFailure(failure.message, failure.cause);
  if (shard.child()) return outcome;  // the parent gathers
  if (shard.count > 1) GatherPoints(spec, options, &outcome);
  return finish();
}

}  // namespace sampleline::twin
