#include "plant_models/stations/feeders.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "plant_models/per_class.h"
#include "plant_models/stations/cycle_book.h"

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("feed: " + what);
}

double UniformPhase(kernel::RandomEngine engine) {
  // A phase from the raw engine output: bit-identical on every conforming library
  // (std::uniform_real_distribution is not).
  return 2.0 * std::numbers::pi * static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

}  // namespace

Feeders::Feeders(const FeedConfig& feed, const MaterialConfig& material,
                 const kernel::RandomStreams& random)
    : feed_(feed), material_(material) {
  Require(!feed_.feeders.empty(), "at least one feeder is needed");
  Require(feed_.total_rate_kg_per_s >= 0.0, "total_rate must be >= 0");
  Require(feed_.rate_fluctuation >= 0.0 && feed_.rate_fluctuation < 1.0,
          "rate_fluctuation must be in [0, 1), got " + std::to_string(feed_.rate_fluctuation));
  Require(feed_.rate_fluctuation_period_s > 0.0, "rate_fluctuation_period must be > 0");
  Require(feed_.composition_drift_period_s > 0.0, "composition_drift_period must be > 0");
  Require(!material_.classes.empty(), "the material has no size classes");
  const double fines = material_.classes.front().mass_fraction;
  Require(feed_.composition_drift >= 0.0 &&
              (feed_.composition_drift == 0.0 ||
               (feed_.composition_drift < fines && fines + feed_.composition_drift < 1.0)),
          "composition_drift must keep the fines fraction in (0, 1), got " +
              std::to_string(feed_.composition_drift));
  double share = 0.0;
  for (const auto& f : feed_.feeders) {
    Require(f.share >= 0.0, "feeder " + f.name + ": share must be >= 0");
    share += f.share;
    phase_rad_.push_back(UniformPhase(random.Stream("feeder." + f.name)));
  }
  Require(std::abs(share - 1.0) < 1e-9,
          "feeder shares must sum to 1, got " + std::to_string(share));
  composition_phase_rad_ = UniformPhase(random.Stream("feed.composition"));
  tripped_.assign(feed_.feeders.size(), false);
}

int Feeders::Index(const std::string& name) const {
  for (int i = 0; i < count(); ++i) {
    if (feed_.feeders[i].name == name) return i;
  }
  throw std::invalid_argument("feed: no feeder named '" + name + "'");
}

PerClass Feeders::Composition(double t_s) const {
  PerClass c;
  for (const auto& k : material_.classes) c.push_back(k.mass_fraction);
  if (feed_.composition_drift > 0.0 && c.size() > 1) {
    const double f0 = c[0];
    const double f = f0 + feed_.composition_drift * std::sin(2.0 * std::numbers::pi * t_s /
                                                                 feed_.composition_drift_period_s +
                                                             composition_phase_rad_);
    const double scale = (1.0 - f) / (1.0 - f0);
    c[0] = f;
    for (std::size_t j = 1; j < c.size(); ++j) c[j] *= scale;
  }
  return c;
}

PerClass Feeders::FeederFlow(int i, double t_s) const {
  PerClass flow = Composition(t_s);
  double rate = 0.0;
  if (!tripped_.at(i)) {
    rate = feed_.total_rate_kg_per_s * feed_.feeders[i].share *
           (1.0 + feed_.rate_fluctuation *
                      std::sin(2.0 * std::numbers::pi * t_s / feed_.rate_fluctuation_period_s +
                               phase_rad_[i]));
  }
  for (double& f : flow) f *= rate;
  return flow;
}

PerClass Feeders::Flow(double t_s) const {
  PerClass total(material_.classes.size(), 0.0);
  for (int i = 0; i < count(); ++i) {
    const PerClass f = FeederFlow(i, t_s);
    for (std::size_t j = 0; j < total.size(); ++j) total[j] += f[j];
  }
  return total;
}

// ---- The feed station ---------------------------------------------------------------

FeedStation::FeedStation(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book)
    : config_(config),
      sim_(simulator),
      book_(book),
      feeders_(config.feed, config.material, simulator.random()),
      fed_(Zeros(config.material.classes.size())),
      mill_(Zeros(config.material.classes.size())) {
  if (!(config.feed.feed_update_period_s > 0.0)) {
    throw std::logic_error("feed station: feed_update_period must be > 0");
  }
  ev_step_ = sim_.RegisterEventType("feed.step", -10);
}

void FeedStation::Start() {
  bank_time_ = sim_.now();
  step_mid_s_ = sim_.now().seconds() + 0.5 * config_.feed.feed_update_period_s;
  flow_ = feeders_.Flow(step_mid_s_);
  sim_.ScheduleAfter(kernel::SimTime::StepFromSeconds(config_.feed.feed_update_period_s), ev_step_,
                     [this] { Step(); });
}

void FeedStation::Bank() {
  const double dt = (sim_.now() - bank_time_).seconds();
  const double dc = cut_ != nullptr ? cut_->TakeInterceptedSeconds() : 0.0;
  PerClass taken(flow_.size(), 0.0);
  for (std::size_t j = 0; j < flow_.size(); ++j) {
    const double delivered = flow_[j] * dt;
    taken[j] = flow_[j] * dc;
    fed_[j] += delivered;
    mill_[j] += delivered - taken[j];
  }
  if (cut_ != nullptr) cut_->Receive(taken);
  bank_time_ = sim_.now();
}

void FeedStation::Step() {
  Bank();
  step_mid_s_ = sim_.now().seconds() + 0.5 * config_.feed.feed_update_period_s;
  flow_ = feeders_.Flow(step_mid_s_);
  sim_.ScheduleAfter(kernel::SimTime::StepFromSeconds(config_.feed.feed_update_period_s), ev_step_,
                     [this] { Step(); });
}

void FeedStation::ReturnToMainStream(const PerClass& kg) {
  for (std::size_t j = 0; j < kg.size(); ++j) mill_[j] += kg[j];
}

void FeedStation::SetTripped(int feeder, bool tripped) {
  if (feeders_.tripped(feeder) == tripped) return;
  Bank();
  feeders_.SetTripped(feeder, tripped);
  flow_ = feeders_.Flow(step_mid_s_);
  if (tripped) {
    book_.Alarm("feeder_trip", Severity::kAlarm, feeders_.name(feeder) + " tripped",
                {{"feeder", feeder}});
  } else {
    book_.Alarm("feeder_restart", Severity::kInfo, feeders_.name(feeder) + " running again",
                {{"feeder", feeder}});
  }
}

void FeedStation::AddTo(MassBalance& b) const {
  const double dt = (sim_.now() - bank_time_).seconds();
  const double dc = cut_ != nullptr ? cut_->InterceptedSeconds() : 0.0;
  for (std::size_t j = 0; j < flow_.size(); ++j) {
    b.fed_kg[j] += fed_[j] + flow_[j] * dt;
    b.mill_feed_kg[j] += mill_[j] + (flow_[j] * dt - flow_[j] * dc);
  }
}

}  // namespace sampleline::plant
