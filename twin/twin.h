#pragma once

// The composition root: a scenario in, a finished run out. Builds, per replicate, the
// simulator, the sampling line, the cutter pass model and the bus publisher, runs them,
// and collects the results.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "plant_models/cutter_pass.h"
#include "plant_models/stations/line.h"
#include "scenarios/scenario.h"
#include "twin/interrupt.h"
#include "twin/run_results.h"

namespace sampleline::twin {

struct TwinOptions {
  int replicates = 0;                 // 0: the scenario's
  std::optional<std::uint64_t> seed;  // base seed; default: the scenario's
  std::string pass_model;             // "" : the scenario's; "geometric", "dem", "liggghts"
  int cycles = 0;                     // 0: the scenario's
  double realtime_factor = 0.0;       // 0: as fast as possible; K: paced at K x real time
  std::string lcm_url;                // "" : no live bus (the log is still written)
  std::string channel_prefix = "SAMPLELINE_";
  /// On udpm:// (a network), at most this many messages per wall second, in bursts of at
  /// most 10: lcm-logger and other LCM listeners keep a 30-message queue and lose the
  /// rest of a burst (messaging/rate_limited_bus.h). 0: no limit.
  double network_rate_limit_hz = 1000.0;
  std::filesystem::path log_dir;  // "" : no LCM log
  /// Called as each cycle of a replicate is summarised: (replicate, cycle, cycles), all
  /// 0-based but `cycles`; from the simulation thread (progress output).
  std::function<void(int, int, int)> on_cycle;
  /// Particle stage only: VTK frames of every pass under vtk_dir/replicate_N/.
  std::filesystem::path vtk_dir;
  /// Run-time caps over all replicates (0: none): past them a replicate stops where it is,
  /// keeps what it recorded and says why (twin/run_budget.h; checked before the run too).
  double max_events = 0.0;
  double max_log_bytes = 0.0;
  /// Called after every kernel event with the line (the soak's mass balance checks);
  /// must outlive the run. Null: none.
  plant::LineProbe* probe = nullptr;
  /// Also told of every replicate's line events (must outlive the run).
  std::vector<plant::LineObserver*> observers;
  /// Where each replicate's per-cycle detail goes as its cycles retire (twin/cycle_spool.h;
  /// the writers copy it into results.json, increments.csv and report.html): memory then
  /// does not grow with the cycles. "" : the cycles are kept in memory.
  std::filesystem::path spool_dir;
  /// When it is requested, the replicate running stops before its next event (or paced
  /// sleep) and keeps the cycles it completed, no further replicate starts, and the
  /// results say what was missed (run_partial.h). Null: runs to the end. Must outlive the run.
  const StopRequest* stop = nullptr;
  /// The burdens' trips reuse the outcomes of this cache and add theirs (window.h: the
  /// settings of a window share one; pile_trip_cache.h). Results are the same bits with or
  /// without it. Null: every trip is computed. Must outlive the run.
  plant::PileTripCache* pile_trips = nullptr;
};

/// Called after each replicate (index, replicates, its record).
using ReplicateCallback = std::function<void(int, int, const ReplicateRecord&)>;

/// The cutter pass model a scenario asks for (`vtk_dir`: VTK frames of the particle
/// stage's passes; for "liggghts", the folder of its passes' files). @throws std::invalid_argument
/// for an unknown model, bad model settings (scenario.dem) or a VTK folder with the geometric
/// model.
std::unique_ptr<plant::CutterPassModel> MakePassModel(const scenarios::Scenario& scenario,
                                                      const std::string& model,
                                                      const std::filesystem::path& vtk_dir = {});

/// The scenario as RunScenario runs it: `options`' replicates, seed, pass model and cycles
/// applied (what results.json's parameters and fingerprint describe).
scenarios::Scenario ScenarioAsRun(const scenarios::Scenario& scenario, const TwinOptions& options);
/// Whether a run with `options` is live: someone may watch it (a bus, or paced).
bool LiveRun(const TwinOptions& options);
/// The fingerprint of `scenario` run with `options` (run_fingerprint.h), as results.json
/// will carry it.
std::string RunFingerprintOf(const scenarios::Scenario& scenario, const TwinOptions& options);

/// Runs every replicate of `scenario`. A replicate that fails midway keeps what it had
/// recorded, with `error` set; the others still run. On `options.stop` the run ends early
/// with `interrupted` set (TwinOptions::stop). Replicate i runs with seed
/// RandomStreams::ReplicateSeed(base seed, i).
RunResults RunScenario(const scenarios::Scenario& scenario, const TwinOptions& options,
                       const ReplicateCallback& on_replicate = {});

}  // namespace sampleline::twin
