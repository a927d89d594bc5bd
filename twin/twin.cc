#include "twin/twin.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>

#include "kernel/simulator.h"
#include "messaging/lcm_bus.h"
#include "messaging/log_file.h"
#include "messaging/publisher.h"
#include "messaging/rate_limited_bus.h"
#include "plant_models/checks/checks.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "twin/dem_factory.h"
#include "twin/labels.h"
#include "twin/run_budget.h"
#include "twin/run_fingerprint.h"
#include "twin/state_sampling.h"
#include "twin/version.h"

namespace sampleline::twin {
namespace {

// Tells the caller as each cycle of a replicate is summarised (progress output).
class CycleProgress final : public plant::LineObserver {
 public:
  CycleProgress(const std::function<void(int, int, int)>& callback, int replicate, int cycles)
      : callback_(callback), replicate_(replicate), cycles_(cycles) {}
  void OnCycleSummary(const plant::CycleSummaryEvent& event) override {
    if (callback_) callback_(replicate_, event.cycle, cycles_);
  }

 private:
  const std::function<void(int, int, int)>& callback_;
  int replicate_, cycles_;
};

// Between the line and the streamer: notes the cycles kept and, once a stop is requested,
// drops the cycles the stop cut short (they are missed, not results: run_partial.h).
class KeptCycles final : public plant::CycleSink {
 public:
  KeptCycles(plant::CycleSink& next, const StopRequest* stop) : next_(next), stop_(stop) {}
  void OnCycleRetired(plant::CycleRecord record,
                      std::vector<plant::CheckResult> timing_checks) override {
    if (record.cut_short && stop_ != nullptr && stop_->stop()) return;
    kept_.Add(record.cycle);
    next_.OnCycleRetired(std::move(record), std::move(timing_checks));
  }
  const CycleRanges& kept() const { return kept_; }

 private:
  plant::CycleSink& next_;
  const StopRequest* stop_;
  CycleRanges kept_;
};

// A replicate the stop cut short keeps only what completed: its kept cycles (and their
// checks), and none of the "cycle_incomplete" warnings the line gives every cycle it had
// not finished (the results' `partial` lists them).
void DropWhatTheStopCutShort(plant::LineResults* line) {
  CycleRanges cut;
  for (const plant::CycleRecord& c : line->cycles)
    if (c.cut_short) cut.Add(c.cycle);
  std::erase_if(line->cycles, [](const plant::CycleRecord& c) { return c.cut_short; });
  std::erase_if(line->timing_checks,
                [&cut](const plant::CheckResult& c) { return cut.Contains(c.cycle); });
  std::erase_if(line->alarms,
                [](const plant::AlarmEvent& a) { return a.rule == "cycle_incomplete"; });
}

}  // namespace

std::unique_ptr<plant::CutterPassModel> MakePassModel(const scenarios::Scenario& scenario,
                                                      const std::string& model,
                                                      const std::filesystem::path& vtk_dir) {
  if (model == "geometric") {
    if (!vtk_dir.empty()) {
      throw std::invalid_argument(
          "--vtk: the geometric pass model has no particles to write; use --pass-model dem");
    }
    return std::make_unique<plant::GeometricPassModel>(scenario.geometric);
  }
  if (model == "dem") return MakeDemPassModel(scenario, vtk_dir);
  if (model == "liggghts") return MakeLiggghtsPassModel(scenario, vtk_dir);
  throw std::invalid_argument("unknown pass model '" + model +
                              "' (allowed: geometric, dem, liggghts)");
}

scenarios::Scenario ScenarioAsRun(const scenarios::Scenario& scenario, const TwinOptions& options) {
  scenarios::Scenario ran = scenario;
  if (options.replicates > 0) ran.replicates = options.replicates;
  ran.line.seed = options.seed.value_or(scenario.line.seed);
  if (!options.pass_model.empty()) ran.pass_model = options.pass_model;
  if (options.cycles > 0) ran.line.cycles = options.cycles;
  return ran;
}

bool LiveRun(const TwinOptions& options) {
  return !options.lcm_url.empty() || options.realtime_factor > 0.0;
}

std::string RunFingerprintOf(const scenarios::Scenario& scenario, const TwinOptions& options) {
  return RunFingerprint(ScenarioAsRun(scenario, options),
                        StateSamplesOn(scenario, LiveRun(options)));
}

namespace {

// The run's header: what ran (the scenario with the overrides applied), its classes and
// its sampling rules; no replicate yet.
RunResults ResultsHeader(const scenarios::Scenario& scenario, const TwinOptions& options,
                         std::uint64_t base_seed) {
  RunResults results;
  results.scenario = scenario.line.name;
  results.source = scenario.source;
  results.pass_model = options.pass_model.empty() ? scenario.pass_model : options.pass_model;
  for (const auto& c : scenario.line.material.classes) {
    results.class_sizes_mm.push_back(c.diameter_m * 1e3);
    results.class_feed_pct.push_back(c.mass_fraction * 100.0);
  }
  results.rules = plant::CheckSamplingRules(scenario.line);
  results.cutters = {plant::PrimaryAtStream(scenario.line.primary),
                     plant::VezinAtStream(scenario.line.vezin)};
  results.cutter_lines = plant::CutterAtStreamLines(scenario.line);
  // What ran, for results.json and the report: the scenario with the overrides applied.
  const scenarios::Scenario ran = ScenarioAsRun(scenario, options);
  results.version = ProgramVersion();
  results.base_seed = base_seed;
  results.cycles = ran.line.cycles;
  results.parameters = scenarios::ResolveParameters(ran);
  results.fingerprint = RunFingerprintOf(scenario, options);
  return results;
}

// The LCM bus the run publishes on (none without --lcm-url); on a network URL, rate
// limited (listeners keep a 30-message queue).
struct LiveBus {
  std::unique_ptr<messaging::LcmBus> lcm;
  std::unique_ptr<messaging::RateLimitedBus> limited;
  messaging::Bus* bus = nullptr;
};

void OpenBus(const TwinOptions& options, LiveBus* live) {
  if (options.lcm_url.empty()) return;
  live->lcm = std::make_unique<messaging::LcmBus>(options.lcm_url);
  live->bus = live->lcm.get();
  const bool network =
      options.lcm_url.rfind("udpm://", 0) == 0 || options.lcm_url.rfind("mpudpm://", 0) == 0;
  if (network && options.network_rate_limit_hz > 0.0) {
    live->limited = std::make_unique<messaging::RateLimitedBus>(live->lcm.get(),
                                                                options.network_rate_limit_hz, 10);
    live->bus = live->limited.get();
  }
}

// Where a replicate's pass model writes its files: LIGGGHTS's passes (kept when one
// fails) beside the replicate's log, else the VTK frames; empty: none.
std::filesystem::path PassFilesDir(const TwinOptions& options, const std::string& pass_model,
                                   int replicate) {
  const std::string replicate_dir = "replicate_" + std::to_string(HumanNumber(replicate));
  if (pass_model == "liggghts") {
    return options.log_dir.empty() ? options.log_dir
                                   : options.log_dir / ("liggghts_" + replicate_dir);
  }
  return options.vtk_dir.empty() ? options.vtk_dir : options.vtk_dir / replicate_dir;
}

// The replicate's LCM log (null without a log folder), capped at what the earlier
// replicates left of the cap; at least one byte, so that a spent cap stops this replicate
// at its first event instead of lifting the cap.
std::unique_ptr<messaging::LogWriter> OpenLog(const TwinOptions& options, int replicate,
                                              double log_bytes_used, std::string* log_path) {
  if (options.log_dir.empty()) return nullptr;
  *log_path = (options.log_dir / ReplicateLogName(replicate)).string();
  auto log = std::make_unique<messaging::LogWriter>(*log_path);
  if (options.max_log_bytes > 0.0) {
    log->set_max_bytes(static_cast<std::uint64_t>(
        std::max(1.0, std::min(options.max_log_bytes - log_bytes_used, 1e18))));
  }
  return log;
}

messaging::BusPublisherOptions PublisherOptions(const scenarios::Scenario& scenario,
                                                const TwinOptions& options,
                                                const plant::LineConfig& config, bool live,
                                                int replicate, int replicates,
                                                const std::vector<double>& class_sizes_mm) {
  messaging::BusPublisherOptions po;
  po.channel_prefix = options.channel_prefix;
  po.target_realtime_factor = options.realtime_factor;
  po.status_period_s = StatusPeriodS(scenario, live);
  po.replicate = replicate;
  po.replicates = replicates;
  po.class_sizes_mm = class_sizes_mm;
  po.belts = {{config.belts.belt_1.name, config.belts.belt_1.length_m},
              {config.belts.belt_2.name, config.belts.belt_2.length_m}};
  return po;
}

// What the run spent of its caps so far, over the replicates.
struct CapsUsed {
  double events = 0.0;
  double log_bytes = 0.0;
};

// One replicate: its pass model, log, publisher, spool and hooks, then the run.
ReplicateRecord RunOneReplicate(const scenarios::Scenario& scenario, const TwinOptions& options,
                                const plant::LineConfig& line_config, const RunResults& results,
                                messaging::Bus* bus, bool live, int i, int replicates,
                                const ReplicateCallback& on_replicate, CapsUsed* used) {
  plant::LineConfig config = line_config;
  config.seed = kernel::RandomStreams::ReplicateSeed(results.base_seed, i);
  if (options.cycles > 0) config.cycles = options.cycles;
  // A fresh pass model per replicate: the particle stage keeps material on the blades
  // from pass to pass, which must not leak between replicates.
  std::unique_ptr<plant::CutterPassModel> pass_model =
      MakePassModel(scenario, results.pass_model, PassFilesDir(options, results.pass_model, i));
  std::string log_path;
  std::unique_ptr<messaging::LogWriter> log = OpenLog(options, i, used->log_bytes, &log_path);
  std::optional<messaging::BusPublisher> publisher;
  if (bus || log) {
    publisher.emplace(
        bus, log.get(),
        PublisherOptions(scenario, options, config, live, i, replicates, results.class_sizes_mm));
  }
  plant::ReplicateHooks hooks;
  hooks.probe = options.probe;
  hooks.pile_trips = options.pile_trips;
  CycleDigest digest;
  std::shared_ptr<CycleSpool> spool;
  if (!options.spool_dir.empty()) spool = std::make_shared<CycleSpool>(options.spool_dir, i);
  CycleStreamer streamer(digest, spool.get());
  KeptCycles kept(streamer, options.stop);
  if (spool) hooks.cycle_sink = &kept;
  if (options.stop != nullptr) hooks.options.stop = &options.stop->requested;
  CycleProgress progress(options.on_cycle, i, config.cycles);
  if (options.on_cycle) hooks.observers.push_back(&progress);
  for (plant::LineObserver* o : options.observers) hooks.observers.push_back(o);
  std::optional<EventCap> event_cap;
  if (options.max_events > 0.0) {
    event_cap.emplace(std::max(0.0, options.max_events - used->events));
    hooks.kernel_observers.push_back(&*event_cap);
  }
  if (publisher) {
    hooks.observers.push_back(&*publisher);
    hooks.kernel_observers.push_back(&*publisher);
    hooks.on_start = [&publisher](kernel::SimTime start) { publisher->Start(start); };
  }
  if (options.realtime_factor > 0.0) {
    hooks.options.pacing = kernel::RunOptions::Pacing::kRealTime;
    hooks.options.realtime_factor = options.realtime_factor;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  plant::ReplicateRun run = plant::RunReplicate(config, *pass_model, hooks);
  if (spool) spool->Finish();
  const bool stopped = options.stop != nullptr && options.stop->stop() && run.error.empty();
  if (stopped) DropWhatTheStopCutShort(&run.results);
  ReplicateRecord rep = MakeReplicate(i, std::move(run.results), std::move(digest), spool);
  if (spool) rep.completed_cycles = kept.kept();
  rep.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  rep.error = run.error;
  rep.interrupted = stopped && rep.completed_cycles.count() < config.cycles;
  if (rep.interrupted) {
    rep.error = options.stop->Reason() + " at " + kernel::ToString(rep.line.stats.end_time) +
                " simulated, after " + std::to_string(rep.completed_cycles.count()) + " of " +
                std::to_string(config.cycles) + " cycle(s)";
  }
  if (log && log->events_dropped() > 0) {
    rep.error +=
        " (" + std::to_string(log->events_dropped()) + " message(s) not logged past the log's cap)";
  }
  rep.log_file = log_path;
  if (publisher) rep.bus_messages = publisher->stats().messages;
  if (log) {
    log->Flush();
    used->log_bytes += static_cast<double>(log->bytes_written());
  }
  if (event_cap) used->events += static_cast<double>(event_cap->events());
  // Told while the replicate's log and publisher are still open.
  if (on_replicate) on_replicate(i, replicates, rep);
  return rep;
}

// The increments the cycles took, beside the predicted count among the sampling rules: a
// prediction of 15.78 says nothing about a cycle that took none.
void AddIncrementsTaken(RunResults* r, int min_increments) {
  int cycles = 0, fewest = 0, fewest_cycle = -1;
  for (const auto& rep : r->replicates) {
    const CycleDigest& d = rep.digest;
    if (d.cycles() == 0) continue;
    const int n = static_cast<int>(d.increments_min());
    if (cycles == 0 || n < fewest) {
      fewest = n;
      fewest_cycle = d.fewest_increments_cycle();
    }
    cycles += d.cycles();
  }
  const plant::CheckResult taken =
      plant::CheckIncrementsTaken(fewest, fewest_cycle, cycles, min_increments);
  auto at = std::find_if(r->rules.begin(), r->rules.end(), [](const plant::CheckResult& c) {
    return c.rule == "min_increments_per_primary_predicted";
  });
  r->rules.insert(at == r->rules.end() ? at : std::next(at), taken);
}

}  // namespace

RunResults RunScenario(const scenarios::Scenario& scenario, const TwinOptions& options,
                       const ReplicateCallback& on_replicate) {
  const int replicates = options.replicates > 0 ? options.replicates : scenario.replicates;
  const std::uint64_t base_seed = options.seed.value_or(scenario.line.seed);
  RunResults results = ResultsHeader(scenario, options, base_seed);
  LiveBus bus;
  OpenBus(options, &bus);
  // Live: someone may watch (a bus, or paced); else the run is only logged.
  const bool live = LiveRun(options);
  const plant::LineConfig line_config = WithStateSampling(scenario, live).line;
  CapsUsed used;
  results.replicates_planned = replicates;
  bool interrupted = false;
  for (int i = 0; i < replicates; ++i) {
    if (options.stop != nullptr && options.stop->stop()) {
      interrupted = true;  // this replicate and the rest never start
      break;
    }
    ReplicateRecord rep = RunOneReplicate(scenario, options, line_config, results, bus.bus, live, i,
                                          replicates, on_replicate, &used);
    interrupted = interrupted || rep.interrupted;
    results.replicates.push_back(std::move(rep));
  }
  if (interrupted) results.interrupted = options.stop->Reason();
  AddIncrementsTaken(&results, scenario.line.rules.min_increments);
  ComputeStatistics(&results);
  return results;
}

}  // namespace sampleline::twin
