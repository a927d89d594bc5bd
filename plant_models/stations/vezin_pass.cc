#include "plant_models/stations/vezin_pass.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "plant_models/expected_counts.h"
#include "plant_models/extraction.h"
#include "plant_models/number_text.h"
#include "plant_models/per_class.h"
#include "plant_models/stations/cycle_book.h"
#include "plant_models/stations/vezin_state.h"
#include "plant_models/vezin_geometry.h"

namespace sampleline::plant {
namespace {

using kernel::SimTime;

void Invariant(bool ok, const std::string& what) {
  if (!ok) throw std::logic_error("vezin pass: " + what);
}

/// A mass for a message, in significant digits (std::to_string prints 1e-15 kg as 0.000000).
std::string Kg(double kg) { return Significant(kg, 6) + " kg"; }

}  // namespace

VezinPasses::VezinPasses(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book,
                         VezinFeed& feed, CutterPassModel& pass_model, Collector& collector,
                         RejectReturn& rejects)
    : config_(config),
      geometry_(VezinGeometry::FromConfig(config.vezin)),
      sim_(simulator),
      book_(book),
      feed_(feed),
      pass_model_(pass_model),
      collector_(collector),
      rejects_(rejects),
      classes_(config.material.classes.size()),
      model_retained_kg_(Zeros(config.material.classes.size())),
      carried_kg_(Zeros(config.material.classes.size())) {
  if (!(config.vezin.pass_motion_sample_period_s > 0.0 && config.vezin.stream_depth_m > 0.0)) {
    throw std::logic_error("vezin: pass_motion_sample_period and stream_depth must be > 0");
  }
  ev_motion_sample_ = sim_.RegisterEventType("vezin.motion_sample", 5);
}

void VezinPasses::Begin(double theta, double omega, const VezinGeometry& geometry) {
  // Unwrapped enter angle of this turn: the leading edge is at or just past it.
  const double enter = geometry.enter_angle_rad();
  const double nearest =
      enter + 2.0 * std::numbers::pi * std::round((theta - enter) / (2.0 * std::numbers::pi));
  // The path coordinate is 0 where the leading knife edge meets the stream, a lip's width
  // after the window opens (cutter_pass.h: the stream starts at 0).
  base_rad_ =
      (nearest <= theta + 1e-9 ? nearest : nearest - 2.0 * std::numbers::pi) + geometry.lip_rad();
  in_pass_ = true;
  enter_ = sim_.now();
  const double r = geometry.centre_radius_m();  // the path coordinate's radius (cutter_pass.h)
  motion_ = {{sim_.now().seconds(), r * (theta - base_rad_), r * omega}};
  motion_event_ =
      sim_.ScheduleAfter(SimTime::StepFromSeconds(config_.vezin.pass_motion_sample_period_s),
                         ev_motion_sample_, [this] { SampleMotion(); });
}

void VezinPasses::SampleMotion() {
  if (!in_pass_ || !sim_.IsActive(rotor_)) return;
  const RotorState x = RotorState::Of(sim_.State(rotor_));
  const double r = geometry_.centre_radius_m();
  motion_.push_back({sim_.now().seconds(), r * (x.theta_rad - base_rad_), r * x.omega_rad_per_s});
  motion_event_ =
      sim_.ScheduleAfter(SimTime::StepFromSeconds(config_.vezin.pass_motion_sample_period_s),
                         ev_motion_sample_, [this] { SampleMotion(); });
}

CutterPassRequest VezinPassRequest(const VezinConfig& vezin, const BeltConfig& feed_belt,
                                   const MaterialConfig& material, double window_start_s,
                                   double window_end_s, std::vector<MotionSample> motion) {
  CutterPassRequest request;
  request.window_start_s = window_start_s;
  request.window_end_s = window_end_s;
  request.geometry = VezinCutterGeometry(vezin);
  request.motion = std::move(motion);
  request.stream.start_m = 0.0;
  request.stream.width_m = vezin.stream_width_m;
  request.stream.depth_m = vezin.stream_depth_m;
  request.stream.drop_height_m = vezin.drop_height_m;
  request.stream.belt_speed_m_per_s = feed_belt.speed_m_per_s;
  request.stream.belt_width_m = feed_belt.width_m;
  request.material = material;
  return request;
}

CutterPassRequest VezinPasses::Request(int cycle, int increment,
                                       const VezinFeed::Taken& taken) const {
  CutterPassRequest request =
      VezinPassRequest(config_.vezin, config_.belts.belt_2, config_.material, enter_.seconds(),
                       sim_.now().seconds(), motion_);
  request.cycle = cycle;
  request.increment = increment;
  request.seed = sim_.random().StreamSeed("vezin.pass." + std::to_string(cycle) + "." +
                                          std::to_string(increment));
  request.stream.segments = taken.segments;
  request.stream.bed_layers_kg_per_s = taken.bed_layers;
  return request;
}

void VezinPasses::Finish(double theta, double omega, int vezin_cycle) {
  const double r = geometry_.centre_radius_m();
  const double t_end = sim_.now().seconds();
  if (motion_.empty() || motion_.back().t_s < t_end) {
    motion_.push_back({t_end, r * (theta - base_rad_), r * omega});
  }
  if (motion_.size() < 2) motion_.push_back(motion_.back());
  sim_.Cancel(motion_event_);
  in_pass_ = false;
  const VezinFeed::Taken taken = feed_.TakeUntil(sim_.now());
  if (vezin_cycle >= 0) ++book_.at(vezin_cycle).passes;
  const double fed_total = Sum(taken.total_kg);
  if (fed_total <= 0.0) {
    for (const auto& [c, kg] : taken.by_cycle_kg) book_.TryComplete(c);
    return;
  }

  const int cycle = MainCycle(taken);
  CycleRecord& rec = book_.at(cycle);
  const CutterPassRequest request = Request(cycle, static_cast<int>(rec.increments.size()), taken);
  // What an ended cycle left in the model is released into this pass: an input of its cycle.
  plant::AddTo(rec.carried_in_kg, carried_kg_);
  carried_kg_ = Zeros(classes_);

  const CutterPassResult result = pass_model_.Pass(request);
  CheckModelFed(result, request, fed_total, t_end);
  PerClass retained;
  const PerClass reject_kg = RejectOf(result, taken, &retained);
  model_retained_kg_ = retained;
  retained_cycle_ = cycle;
  Deliver(result.sample_kg, reject_kg, taken, cycle);

  RecordIncrement(request, taken, result.sample_kg, reject_kg, geometry_, rec);
  for (const auto& [c, kg] : taken.by_cycle_kg) book_.TryComplete(c);
}

int VezinPasses::MainCycle(const VezinFeed::Taken& taken) {
  // The increment belongs to the cycle that fed most of it.
  int cycle = taken.by_cycle_kg.begin()->first;
  double most = -1.0;
  for (const auto& [c, kg] : taken.by_cycle_kg) {
    if (Sum(kg) > most) {
      most = Sum(kg);
      cycle = c;
    }
  }
  return cycle;
}

void VezinPasses::CheckModelFed(const CutterPassResult& result, const CutterPassRequest& request,
                                double fed_total, double t_end) const {
  const std::string model = pass_model_.name();
  Invariant(result.sample_kg.size() == classes_ && result.fed_kg.size() == classes_,
            "pass model '" + model + "' returned the wrong number of classes");
  const double model_fed = Sum(result.fed_kg);
  // The stream reaches the pass model with its segment times as seconds in doubles; at
  // t seconds each is off by up to half an ulp of t, so a model integrating flow x
  // duration differs from the feed's exact microsecond sums by up to flow x ulp(t) per
  // segment: 5e-10 s at a month (2.6e6 s), 1e-8 of a 0.01 s segment's mass.
  double stream_flow = 0.0;
  for (const auto& seg : request.stream.segments) stream_flow += Sum(seg.flow_kg_per_s);
  const double time_ulp_s = std::nextafter(t_end, 2.0 * t_end + 1.0) - t_end;
  Invariant(
      std::abs(model_fed - fed_total) <= 1e-9 * fed_total + 1e-15 + 4.0 * time_ulp_s * stream_flow,
      "pass model '" + model + "' reports " + std::to_string(model_fed) +
          " kg fed, the stream carried " + std::to_string(fed_total) + " kg");
}

PerClass VezinPasses::RejectOf(const CutterPassResult& result, const VezinFeed::Taken& taken,
                               PerClass* retained) const {
  const std::string model = pass_model_.name();
  *retained = Zeros(classes_);
  if (result.resting_kg.size() == classes_) plant::AddTo(*retained, result.resting_kg);
  if (result.in_flight_kg.size() == classes_) plant::AddTo(*retained, result.in_flight_kg);
  const PerClass& sample_kg = result.sample_kg;
  PerClass reject_kg = Zeros(classes_);
  for (std::size_t j = 0; j < classes_; ++j) {
    Invariant(sample_kg[j] >= 0.0, "pass model '" + model + "' returned a negative sample");
    // The reject closes the balance exactly: fed = sample + reject + retained change.
    reject_kg[j] = taken.total_kg[j] - sample_kg[j] - ((*retained)[j] - model_retained_kg_[j]);
    // Round-off scales with the largest term: a landing kernel's tail feeds 1e-15 kg to a
    // pass while the model holds a remainder of 1e-3 kg (an ulp of it is 2e-19 kg).
    const double scale_kg =
        std::max({taken.total_kg[j], (*retained)[j], model_retained_kg_[j], 1e-12});
    Invariant(reject_kg[j] >= -1e-9 * scale_kg,
              "pass model '" + model + "' sampled more than it was fed: class " +
                  std::to_string(j) + ", fed " + Kg(taken.total_kg[j]) + ", sampled " +
                  Kg(sample_kg[j]) + ", held " + Kg(model_retained_kg_[j]) + " before and " +
                  Kg((*retained)[j]) + " after");
  }
  return reject_kg;
}

void VezinPasses::RecordIncrement(const CutterPassRequest& request, const VezinFeed::Taken& taken,
                                  const PerClass& sample_kg, const PerClass& reject_kg,
                                  const VezinGeometry& vg, CycleRecord& rec) {
  IncrementRecord inc;
  inc.model = pass_model_.name();
  VezinIncrementEvent& e = inc.event;
  e.time = sim_.now();
  e.cycle = request.cycle;
  e.index = request.increment;
  e.enter_s = request.window_start_s;
  e.leave_s = request.window_end_s;
  const auto& m0 = motion_.front();
  const auto& m1 = motion_.back();
  // The path coordinate is arc length at the stream centre; the cutter's speed is quoted at
  // the effective cutting radius (config.h, as vezin.cutter_speed_cm_per_s).
  e.speed_m_per_s =
      (m1.t_s > m0.t_s ? (m1.position_m - m0.position_m) / (m1.t_s - m0.t_s) : m0.speed_m_per_s) *
      vg.inner_radius_m() / vg.centre_radius_m();
  e.fed_kg = taken.total_kg;
  e.sample_kg = sample_kg;
  e.reject_kg = reject_kg;
  inc.extraction = ComputeExtraction(sample_kg, rec.lot_kg);
  inc.pass_extraction = ComputeExtraction(sample_kg, taken.total_kg);
  inc.expected_count = ExpectedPassCounts(taken.total_kg, ClassParticleMasses(config_.material),
                                          vg.sector_share_of_window());
  plant::AddTo(rec.expected_count, inc.expected_count);
  e.extraction_pct = ExtractionOrNaN(inc.extraction);
  e.has_extraction = HasExtraction(inc.extraction);
  rec.increments.push_back(inc);
  book_.Notify([&](LineObserver& o) { o.OnVezinIncrement(e); });
}

void VezinPasses::Deliver(const PerClass& sample_kg, const PerClass& reject_kg,
                          const VezinFeed::Taken& taken, int main_cycle) {
  // Every other cycle gets its share of the sample (at most what it fed) and the rest of
  // what it fed as reject; the main cycle gets the remainder, which includes the change of
  // what the model holds (booked to it). So each cycle's books close exactly.
  PerClass main_sample = sample_kg;
  PerClass main_reject = reject_kg;
  for (const auto& [c, kg] : taken.by_cycle_kg) {
    if (c == main_cycle) continue;
    PerClass s = Zeros(classes_), rj = Zeros(classes_);
    for (std::size_t j = 0; j < classes_; ++j) {
      const double share = taken.total_kg[j] > 0.0 ? kg[j] / taken.total_kg[j] : 0.0;
      s[j] = std::clamp(sample_kg[j] * share, 0.0, kg[j]);
      rj[j] = kg[j] - s[j];
      main_sample[j] -= s[j];
      main_reject[j] -= rj[j];
    }
    collector_.Add(c, s);
    rejects_.Add(c, rj);
  }
  collector_.Add(main_cycle, main_sample);
  rejects_.Add(main_cycle, main_reject);
}

void VezinPasses::EndCycle(int vezin_cycle) {
  const CycleEndResult end = pass_model_.EndCycle(CutterKind::kVezinRotary, classes_);
  const std::string model = pass_model_.name();
  Invariant(end.sample_kg.size() == classes_ && end.reject_kg.size() == classes_ &&
                end.carried_kg.size() == classes_,
            "pass model '" + model + "' ended a cycle with the wrong number of classes");
  for (std::size_t j = 0; j < classes_; ++j) {
    const double held = model_retained_kg_[j];
    const double out = end.sample_kg[j] + end.reject_kg[j] + end.carried_kg[j];
    Invariant(end.sample_kg[j] >= 0.0 && end.reject_kg[j] >= 0.0 && end.carried_kg[j] >= 0.0 &&
                  std::abs(out - held) <= 1e-9 * std::max(held, 1e-12),
              "pass model '" + model + "' ended a cycle with " + std::to_string(out) +
                  " kg of class " + std::to_string(j) + ", it held " + std::to_string(held) +
                  " kg");
  }
  // The books that hold the model's material: the cycle of the last pass that used it (or,
  // if none did since the last end, the vezin's cycle, which then released nothing).
  const int cycle = retained_cycle_ >= 0 ? retained_cycle_ : vezin_cycle;
  if (cycle < 0) return;
  CycleRecord& rec = book_.at(cycle);
  plant::AddTo(rec.carried_in_kg, carried_kg_);  // carried through a cycle without a pass
  collector_.Add(cycle, end.sample_kg);
  rejects_.Add(cycle, end.reject_kg);
  plant::AddTo(rec.carried_out_kg, end.carried_kg);
  carried_kg_ = end.carried_kg;
  model_retained_kg_ = end.carried_kg;
  retained_cycle_ = -1;
}

void VezinPasses::ResolveTo(SimTime t, std::optional<double> parked_coverage) {
  if (in_pass_ || t <= feed_.cursor()) return;
  const VezinFeed::Taken taken = feed_.TakeUntil(t);
  for (const auto& [c, kg] : taken.by_cycle_kg) {
    if (parked_coverage) {
      // Reached the vezin while it stood: lost to the rejects, except what falls into a
      // cutter parked in the stream.
      const PerClass into_cutter = Scaled(kg, *parked_coverage);
      PerClass lost = kg;
      for (std::size_t j = 0; j < classes_; ++j) lost[j] -= into_cutter[j];
      CycleRecord& rec = book_.at(c);
      plant::AddTo(rec.lost_kg, lost);
      plant::AddTo(rec.parked_sample_kg, into_cutter);
      if (Sum(into_cutter) > 0.0) collector_.Add(c, into_cutter);
      rejects_.Add(c, lost);
    } else {
      rejects_.Add(c, kg);  // fell between passes: the divider's normal reject
    }
  }
  for (const auto& [c, kg] : taken.by_cycle_kg) book_.TryComplete(c);
}

void VezinPasses::AddTo(MassBalance& b) const {
  plant::AddTo(b.in_flight_kg, feed_.Unresolved(sim_.now()));
  plant::AddTo(b.in_flight_kg, model_retained_kg_);
}

}  // namespace sampleline::plant
