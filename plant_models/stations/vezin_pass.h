#pragma once

// The vezin's passes through the falling stream: each pass records the cutter's motion,
// takes what fell into the stream during it from the vezin feed, hands it to the cutter
// pass model (geometric or particle stage) and routes the model's sample to the
// collector and the rest to the reject return, closing the balance exactly. What falls
// between passes goes to the rejects; what falls while the vezin is parked is lost to
// the rejects, except what falls into a cutter parked in the stream.

#include <optional>
#include <vector>

#include "kernel/simulator.h"
#include "plant_models/config.h"
#include "plant_models/cutter_pass.h"
#include "plant_models/mass_balance.h"
#include "plant_models/stations/collector.h"
#include "plant_models/stations/reject_return.h"
#include "plant_models/stations/vezin_feed.h"
#include "plant_models/vezin_geometry.h"

namespace sampleline::plant {

class CycleBook;
struct CycleRecord;

/// The request for one vezin pass, its one builder (the line's passes; compare-pass's
/// variants, twin/cli/compare_pass_command.h): the cutter and the stream's footprint and
/// drop from `vezin`, the belt that throws it (`feed_belt`, belt 2), the material, the
/// window and the cutter's motion. The caller sets the stream's segments (and bed layers),
/// the cycle, the increment and the seed.
CutterPassRequest VezinPassRequest(const VezinConfig& vezin, const BeltConfig& feed_belt,
                                   const MaterialConfig& material, double window_start_s,
                                   double window_end_s, std::vector<MotionSample> motion);

class VezinPasses {
 public:
  /// Registers "vezin.motion_sample". The rotor `rotor` is read for motion samples.
  VezinPasses(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book,
              VezinFeed& feed, CutterPassModel& pass_model, Collector& collector,
              RejectReturn& rejects);

  void set_rotor(kernel::SubsystemId rotor) { rotor_ = rotor; }
  bool in_pass() const { return in_pass_; }
  /// The leading lip's outer edge is in the stream at `theta_rad` (at or just past
  /// `geometry.enter_angle_rad()`).
  void Begin(double theta_rad, double omega_rad_per_s, const VezinGeometry& geometry);
  /// The trailing edge has left the stream (or the rotor stopped in it); `cycle` is the
  /// vezin's current cycle (-1: none yet).
  void Finish(double theta_rad, double omega_rad_per_s, int cycle);
  /// Resolves the feed up to `t` outside a pass. `parked_coverage`: set while the vezin
  /// stands (the fraction of the stream its parked cutter catches).
  void ResolveTo(kernel::SimTime t, std::optional<double> parked_coverage);
  /// The vezin has finished with `cycle` (parked, or restarted for the next one): what the
  /// pass model still holds drains into that cycle's sample or reject, or is carried over
  /// (CycleRecord::carried_out_kg; the next cycle that uses the model books it as
  /// carried_in_kg).
  void EndCycle(int cycle);

  void AddTo(MassBalance& balance) const;

 private:
  void SampleMotion();
  CutterPassRequest Request(int cycle, int increment, const VezinFeed::Taken& taken) const;
  void Deliver(const PerClass& sample_kg, const PerClass& reject_kg, const VezinFeed::Taken& taken,
               int main_cycle);
  /// The cycle that fed most of `taken`: the increment is its.
  static int MainCycle(const VezinFeed::Taken& taken);
  /// The model's result has one entry a class, and its fed mass is the stream's.
  void CheckModelFed(const CutterPassResult& result, const CutterPassRequest& request,
                     double fed_total_kg, double t_end_s) const;
  /// The reject that closes the pass's balance (fed = sample + reject + the change of what
  /// the model holds, `retained` after the pass).
  PerClass RejectOf(const CutterPassResult& result, const VezinFeed::Taken& taken,
                    PerClass* retained) const;
  /// The increment's record in `rec`, and the observers told.
  void RecordIncrement(const CutterPassRequest& request, const VezinFeed::Taken& taken,
                       const PerClass& sample_kg, const PerClass& reject_kg,
                       const VezinGeometry& geometry, CycleRecord& rec);

  const LineConfig& config_;
  /// The cutter's geometry, built once from the configuration (every motion sample and
  /// pass reads its radii).
  const VezinGeometry geometry_;
  kernel::Simulator& sim_;
  CycleBook& book_;
  VezinFeed& feed_;
  CutterPassModel& pass_model_;
  Collector& collector_;
  RejectReturn& rejects_;
  kernel::SubsystemId rotor_ = -1;
  kernel::EventTypeId ev_motion_sample_{};
  std::size_t classes_ = 0;
  bool in_pass_ = false;
  kernel::SimTime enter_;
  double base_rad_ = 0.0;  // unwrapped enter angle of this turn
  std::vector<MotionSample> motion_;
  kernel::EventId motion_event_;
  PerClass model_retained_kg_;  // what the pass model holds (resting or in flight)
  PerClass carried_kg_;         // of which carried over from an ended cycle, not yet booked
  int retained_cycle_ = -1;     // the cycle whose books hold model_retained_kg_
};

}  // namespace sampleline::plant
