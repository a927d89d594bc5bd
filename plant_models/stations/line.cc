// The sampling line: the stations wired together, and the cycle book they write to.
//
// The event chain of one cycle (each step is the station's own event or witness):
//   1. cut      PrimaryCutter: cut command; the cutter crosses the main stream (CVODE,
//               witnesses enter/leave/full speed/braking/park) and parks.
//   2. lay      PrimaryCutter -> Belts::Lay: the increment, discharged through the chute,
//               is laid on sample belt 1 as a burden (pile_shape.h).
//   3. belt 1   Belts: the burden travels to belt 1's head (stops and restarts with it).
//   4. transfer Belts: it falls through the transfer point, stretched by the speed ratio.
//   5. belt 2   Belts: it travels to belt 2's head.
//   6. columns  Belts -> VezinFeed::Open/Close: it discharges column by column into the
//               vezin feed stream.
//   7. passes   Vezin: started 'start_delay' after the cut, the rotor turns through the
//               stream; each pass goes to the cutter pass model, its sample to
//               Collector::Add, the rest to RejectReturn::Add; stop, sensor, park.
//   8. complete CycleBook: burden gone, vezin parked, feed resolved past the tail: the
//               cycle is summarised.
// The feed station (feeders.h) runs throughout; faults act on the station they name.

#include "plant_models/stations/line.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "plant_models/per_class.h"
#include "plant_models/stations/belts.h"
#include "plant_models/stations/collector.h"
#include "plant_models/stations/feeders.h"
#include "plant_models/stations/primary_cutter.h"
#include "plant_models/stations/reject_return.h"
#include "plant_models/stations/vezin.h"
#include "plant_models/stations/vezin_feed.h"

namespace sampleline::plant {
namespace {

using kernel::SimTime;

void Invariant(bool ok, const std::string& what) {
  if (!ok) throw std::logic_error("SamplingLine invariant violated: " + what);
}

/// What every station relies on; the scenario schema refuses anything else.
const LineConfig& CheckedLineInvariants(const LineConfig& c) {
  Invariant(!c.material.classes.empty(), "material.classes must not be empty");
  for (const SizeClass& k : c.material.classes) {
    Invariant(k.diameter_m > 0.0, "material.classes[].diameter must be > 0");
  }
  Invariant(c.material.bulk_density_kg_per_m3 > 0.0, "material.bulk_density must be > 0");
  Invariant(c.cycles >= 0, "cycles must be >= 0");
  Invariant(c.state_sample_period_s >= 0.0, "state_sample_period must be >= 0");
  return c;
}

}  // namespace

struct SamplingLine::Impl {
  Impl(const LineConfig& cfg, kernel::Simulator& simulator, CutterPassModel& model);

  /// A fault with its target resolved (feeder index or belt 1/2).
  struct Fault {
    FaultConfig config;
    int target = -1;
  };
  std::vector<Fault> ResolveFaults() const;
  void Start();
  SimTime Horizon() const;
  MassBalance Balance() const;
  void SampleStates();

  LineConfig config;
  kernel::Simulator& sim;
  CutterPassModel& pass_model;
  VezinFeed vezin_feed;
  CycleBook book;
  FeedStation feed;
  PrimaryCutter primary;
  Belts belts;
  RejectReturn rejects;
  Collector collector;
  Vezin vezin;
  std::vector<Fault> faults;
  kernel::EventTypeId ev_fault{}, ev_state_sample{};
  bool started = false;
};

SamplingLine::Impl::Impl(const LineConfig& cfg, kernel::Simulator& simulator,
                         CutterPassModel& model)
    : config(CheckedLineInvariants(cfg)),
      sim(simulator),
      pass_model(model),
      vezin_feed(static_cast<int>(cfg.material.classes.size())),
      book(config, simulator, vezin_feed),
      feed(config, simulator, book),
      primary(config, simulator, book, feed),
      belts(config, simulator, book, vezin_feed),
      rejects(config, simulator, book),
      collector(config, book, rejects),
      vezin(config, simulator, book, vezin_feed, model, collector, rejects) {
  faults = ResolveFaults();
  // Subsystems are integrated in the order added: the primary cutter, then the vezin.
  feed.Connect(&primary);
  primary.ConnectDischarge([this](int cycle, const PerClass& kg) { belts.Lay(cycle, kg); });
  belts.ConnectTail([this](int /*cycle*/) { vezin.ResolveTo(sim.now()); });
  ev_fault = sim.RegisterEventType("line.fault");
  ev_state_sample = sim.RegisterEventType("line.state_sample", 100);
}

// The scenario schema checks the faults (times, durations, counts, and that a target
// names one of the line's feeders or belts: scenarios/validate.cc); here each target is
// resolved once to the station's index, and anything else is an invariant violated.
std::vector<SamplingLine::Impl::Fault> SamplingLine::Impl::ResolveFaults() const {
  std::vector<Fault> out;
  for (std::size_t i = 0; i < config.faults.size(); ++i) {
    const FaultConfig& f = config.faults[i];
    const std::string where = "faults[" + std::to_string(i) + "]";
    const bool timed = f.kind != FaultConfig::Kind::kSensorMiss;
    Invariant(f.time_s >= 0.0 && (!timed || f.duration_s > 0.0) &&
                  (f.kind != FaultConfig::Kind::kSensorMiss || f.count >= 1),
              where + ": time >= 0, duration > 0 (trip, stop, stall), count >= 1 (sensor miss)");
    Fault r{f, -1};
    try {
      if (f.kind == FaultConfig::Kind::kFeederTrip) r.target = feed.feeders().Index(f.target);
      if (f.kind == FaultConfig::Kind::kBeltStop) r.target = belts.Index(f.target);
    } catch (const std::invalid_argument& e) {
      Invariant(false, where + ".target: " + e.what());
    }
    out.push_back(r);
  }
  return out;
}

void SamplingLine::Impl::Start() {
  Invariant(!started, "Start called twice");
  started = true;
  feed.Start();
  belts.Start();
  for (int k = 0; k < config.cycles; ++k) {
    const SimTime t = sim.now() + SimTime::FromSecondsRounded(config.primary.first_cut_s +
                                                              k * config.primary.cut_interval_s);
    primary.ScheduleCut(t, k);
    vezin.ScheduleStart(t + SimTime::FromSecondsRounded(config.vezin.start_delay_s), k);
  }
  for (const Fault& fault : faults) {
    const FaultConfig& f = fault.config;
    const SimTime t = sim.now() + SimTime::FromSecondsRounded(f.time_s);
    const SimTime end = t + SimTime::FromSecondsRounded(f.duration_s);
    const int target = fault.target;
    switch (f.kind) {
      case FaultConfig::Kind::kSensorMiss:
        sim.Schedule(t, ev_fault, [this, f] { vezin.AddSensorMisses(f.count); });
        break;
      case FaultConfig::Kind::kFeederTrip:
        sim.Schedule(t, ev_fault, [this, target] { feed.SetTripped(target, true); });
        sim.Schedule(end, ev_fault, [this, target] { feed.SetTripped(target, false); });
        break;
      case FaultConfig::Kind::kBeltStop:
        sim.Schedule(t, ev_fault, [this, target] { belts.Stop(target); });
        sim.Schedule(end, ev_fault, [this, target] { belts.Restart(target); });
        break;
      case FaultConfig::Kind::kPrimaryStall:
        sim.Schedule(t, ev_fault, [this, f] { primary.ArmStall(f.duration_s); });
        break;
    }
  }
  if (config.state_sample_period_s > 0.0 && book.observed()) {
    sim.ScheduleAfter(SimTime::Zero(), ev_state_sample, [this] { SampleStates(); });
  }
}

SimTime SamplingLine::Impl::Horizon() const {
  double tail_s = config.vezin.start_delay_s + config.vezin.run_duration_s;
  try {
    tail_s = std::max(tail_s, PredictCycle(config).tail_after_cut_s);
  } catch (const std::invalid_argument&) {
    // No prediction for this configuration: the window alone bounds it.
  }
  double faults_s = 0.0;
  for (const auto& f : config.faults) faults_s += f.duration_s;
  const double last_cut =
      config.primary.first_cut_s + std::max(0, config.cycles - 1) * config.primary.cut_interval_s;
  return SimTime::FromSecondsRounded(last_cut + tail_s + config.vezin.sensor_timeout_s + faults_s +
                                     config.reject_return.transit_s + 300.0);
}

void SamplingLine::Impl::SampleStates() {
  primary.PublishState();
  vezin.PublishState();
  belts.PublishStates();
  if (!book.AllComplete()) {
    sim.ScheduleAfter(SimTime::StepFromSeconds(config.state_sample_period_s), ev_state_sample,
                      [this] { SampleStates(); });
  }
}

MassBalance SamplingLine::Impl::Balance() const {
  MassBalance b = MassBalance::Empty(sim.now(), config.material.classes.size());
  // In this order: in flight is the vezin feed, the pass model's hold, then the transfer.
  feed.AddTo(b);
  primary.AddTo(b);
  vezin.AddTo(b);
  belts.AddTo(b);
  collector.AddTo(b);
  rejects.AddTo(b);
  return b;
}

// ---- Public interface --------------------------------------------------------------------

SamplingLine::SamplingLine(const LineConfig& config, kernel::Simulator& simulator,
                           CutterPassModel& pass_model)
    : impl_(std::make_unique<Impl>(config, simulator, pass_model)) {}

SamplingLine::~SamplingLine() = default;

void SamplingLine::set_stop_when_done(bool stop) { impl_->book.set_stop_when_done(stop); }

void SamplingLine::AddObserver(LineObserver* observer) {
  if (observer == nullptr) throw std::invalid_argument("SamplingLine::AddObserver: null");
  impl_->book.AddObserver(observer);
}

void SamplingLine::Start() { impl_->Start(); }
bool SamplingLine::done() const { return impl_->book.AllComplete(); }
kernel::SimTime SamplingLine::Horizon() const { return impl_->Horizon(); }
MassBalance SamplingLine::Balance() const { return impl_->Balance(); }
const LineConfig& SamplingLine::config() const { return impl_->config; }
void SamplingLine::set_cycle_sink(CycleSink* sink) { impl_->book.set_sink(sink); }
void SamplingLine::set_pile_trip_cache(PileTripCache* trips) { impl_->belts.set_trip_cache(trips); }
const std::vector<AlarmEvent>& SamplingLine::alarms() const { return impl_->book.alarms(); }

void SamplingLine::Finish() {
  Impl& m = *impl_;
  m.vezin.ResolveTo(m.sim.now());
  for (int k = 0; k < m.config.cycles; ++k) {
    if (m.book.complete(k)) continue;
    m.book.Alarm("cycle_incomplete", Severity::kWarning,
                 "cycle " + std::to_string(k) + " had not finished when the run ended",
                 {{"cycle", k}});
    m.book.at(k).cut_short = true;
    m.book.TryComplete(k, /*force=*/true);
  }
}

LineResults SamplingLine::TakeResults() {
  LineResults r = ResultsExceptCycles();
  r.cycles = impl_->book.TakeKeptRecords();
  r.timing_checks = impl_->book.TakeKeptTimingChecks();
  return r;
}

LineResults SamplingLine::ResultsExceptCycles() const {
  const Impl& m = *impl_;
  LineResults r;
  r.config_name = m.config.name;
  r.pass_model = m.pass_model.name();
  r.seed = m.config.seed;
  r.balance = m.Balance();
  r.lab_composites = m.collector.Composites(m.sim.now());
  r.alarms = m.book.alarms();
  r.rule_checks = CheckSamplingRules(m.config);
  return r;
}

// ---- Running a replicate -----------------------------------------------------------------

namespace {

class ProbeAdapter final : public kernel::SimulatorObserver {
 public:
  ProbeAdapter(LineProbe& probe, const SamplingLine& line) : probe_(probe), line_(line) {}
  void OnEvent(const kernel::EventRecord& event) override { probe_.OnEvent(event, line_); }

 private:
  LineProbe& probe_;
  const SamplingLine& line_;
};

}  // namespace

ReplicateRun RunReplicate(const LineConfig& config, CutterPassModel& pass_model,
                          const ReplicateHooks& hooks) {
  kernel::Simulator sim(config.seed);
  SamplingLine line(config, sim, pass_model);
  for (LineObserver* o : hooks.observers) line.AddObserver(o);
  for (kernel::SimulatorObserver* o : hooks.kernel_observers) sim.AddObserver(o);
  std::unique_ptr<ProbeAdapter> adapter;
  if (hooks.probe != nullptr) {
    adapter = std::make_unique<ProbeAdapter>(*hooks.probe, line);
    sim.AddObserver(adapter.get());
  }
  if (hooks.on_start) hooks.on_start(sim.now());
  line.set_stop_when_done(true);
  if (hooks.cycle_sink != nullptr) line.set_cycle_sink(hooks.cycle_sink);
  if (hooks.pile_trips != nullptr) line.set_pile_trip_cache(hooks.pile_trips);
  ReplicateRun run;
  kernel::RunStats stats;
  try {
    line.Start();
    stats = sim.RunUntil(line.Horizon(), hooks.options);
  } catch (const std::exception& e) {
    // Keep what the line recorded up to the failure; say where it stopped.
    run.error = e.what();
    run.failure = std::current_exception();
    stats.end_time = sim.now();
  }
  line.Finish();
  run.results = line.TakeResults();
  run.results.stats = stats;
  return run;
}

namespace {

LineResults RunOrThrow(const LineConfig& config, CutterPassModel& pass_model, LineProbe* probe,
                       const std::vector<LineObserver*>& observers,
                       const kernel::RunOptions& options) {
  ReplicateHooks hooks;
  hooks.observers = observers;
  hooks.probe = probe;
  hooks.options = options;
  ReplicateRun run = RunReplicate(config, pass_model, hooks);
  if (run.failure) std::rethrow_exception(run.failure);
  return std::move(run.results);
}

}  // namespace

LineResults RunLine(const LineConfig& config, CutterPassModel& pass_model,
                    const std::vector<LineObserver*>& observers,
                    const kernel::RunOptions& options) {
  return RunOrThrow(config, pass_model, nullptr, observers, options);
}

LineResults RunLineWithProbe(const LineConfig& config, CutterPassModel& pass_model,
                             LineProbe& probe, const std::vector<LineObserver*>& observers,
                             const kernel::RunOptions& options) {
  return RunOrThrow(config, pass_model, &probe, observers, options);
}

}  // namespace sampleline::plant
