#pragma once

// The two feeders discharging at one common point (the study's station 1; docs/plant_model.md,
// "Stations").
//
// Each feeder delivers share * total rate, modulated by a sinusoidal rate fluctuation of
// random phase (per feeder, from its own random stream); the size make-up drifts slowly
// (the fines fraction moves by +-composition_drift, the other classes take up the
// difference in proportion). The line samples these at the midpoint of each feed step
// (FeedConfig::feed_update_period_s) and holds them constant over the step, so that every
// mass the line accounts for is an exact sum of rate x duration.

#include <string>
#include <vector>

#include "kernel/random.h"
#include "kernel/simulator.h"
#include "plant_models/config.h"
#include "plant_models/mass_balance.h"

namespace sampleline::plant {

class Feeders {
 public:
  /// @throws std::invalid_argument on a bad configuration (naming the field).
  Feeders(const FeedConfig& feed, const MaterialConfig& material,
          const kernel::RandomStreams& random);

  int count() const { return static_cast<int>(feed_.feeders.size()); }
  const std::string& name(int i) const { return feed_.feeders.at(i).name; }
  /// Index of the feeder called `name`. @throws std::invalid_argument if there is none.
  int Index(const std::string& name) const;

  void SetTripped(int i, bool tripped) { tripped_.at(i) = tripped; }
  bool tripped(int i) const { return tripped_.at(i); }

  /// Size make-up of the feed at time t (fractions summing to 1).
  PerClass Composition(double t_s) const;
  /// Mass flow of feeder i per class at time t (0 while tripped).
  PerClass FeederFlow(int i, double t_s) const;
  /// Combined flow of all feeders per class at time t.
  PerClass Flow(double t_s) const;

 private:
  FeedConfig feed_;
  MaterialConfig material_;
  std::vector<double> phase_rad_;
  double composition_phase_rad_ = 0.0;
  std::vector<bool> tripped_;
};

class CycleBook;

/// What cuts into the main stream between the feeders and the mill (the primary cutter):
/// the stream it intercepts, as seconds of the whole stream (its c, primary_cutter.h).
class StreamCut {
 public:
  virtual ~StreamCut() = default;
  /// Intercepted since the last call (0 while not cutting); the next call counts from now.
  virtual double TakeInterceptedSeconds() = 0;
  /// Intercepted since the last TakeInterceptedSeconds, without taking it.
  virtual double InterceptedSeconds() const = 0;
  /// Receives the mass of what it intercepted.
  virtual void Receive(const PerClass& kg) = 0;
};

/// The feed station: the feeders' combined flow, held constant over each feed step, the
/// mass they have fed and the mill feed (the main stream past the cutter, with any
/// cutter spill). Flows are banked (rate x duration) whenever they change, so every
/// mass is an exact sum of rate x whole microseconds.
class FeedStation {
 public:
  /// Registers "feed.step". `random`, `simulator` and `book` must outlive the station.
  FeedStation(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book);

  /// The cutter in the stream (must outlive the station).
  void Connect(StreamCut* cut) { cut_ = cut; }
  const Feeders& feeders() const { return feeders_; }

  /// Starts the feed steps at the simulator's current time.
  void Start();
  /// Books the feed up to now: fed and mill feed, and the cutter's share to the cutter.
  void Bank();
  /// The current combined flow per class (kg/s).
  const PerClass& flow() const { return flow_; }
  /// Material returned to the main stream upstream of the mill (a cutter's spill).
  void ReturnToMainStream(const PerClass& kg);
  /// Feeder trip fault: `feeder` stops (true) or runs again (false), with an alarm.
  void SetTripped(int feeder, bool tripped);

  /// Adds fed and mill feed at the current time (unbanked flow included).
  void AddTo(MassBalance& balance) const;

 private:
  void Step();

  const LineConfig& config_;
  kernel::Simulator& sim_;
  CycleBook& book_;
  Feeders feeders_;
  StreamCut* cut_ = nullptr;
  kernel::EventTypeId ev_step_{};
  PerClass flow_;
  double step_mid_s_ = 0.0;
  kernel::SimTime bank_time_;
  PerClass fed_, mill_;
};

}  // namespace sampleline::plant
