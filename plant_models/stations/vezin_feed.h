#pragma once

// The stream falling from the head of sample belt 2 into the vezin (its feed chute):
// the record of per-class mass flow over time, from which the line hands each cutter
// pass its stream and routes the rest to the rejects.
//
// Sources (discharging burdens) open and close piecewise-constant flows; each flow carries
// the cycle whose primary increment it comes from. Times are whole microseconds, so a
// flow's mass is exactly flow x duration. A cursor marks how far the stream has been
// resolved (sent to a pass, or to the rejects); what lies between the cursor and now is
// still falling (in flight).

#include <map>
#include <vector>

#include "kernel/sim_time.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::plant {

class VezinFeed {
 public:
  explicit VezinFeed(int classes) : classes_(classes) {}

  /// Source `source` delivers `flow_kg_per_s` from `t` on, its layers in the bed as
  /// `layer_flow_kg_per_s`
  /// (StreamDescription::bed_layers_kg_per_s; empty: mixed). @pre it is not open.
  void Open(int source, kernel::SimTime t, int cycle, const PerClass& flow_kg_per_s,
            std::vector<PerClass> layer_flow_kg_per_s = {});
  /// @pre `source` is open and t >= its opening time.
  void Close(int source, kernel::SimTime t);
  bool IsOpen(int source) const { return open_.count(source) > 0; }

  struct Taken {
    kernel::SimTime t0, t1;
    PerClass total_kg;
    std::map<int, PerClass> by_cycle_kg;
    /// The stream over [t0, t1] as consecutive piecewise-constant segments (flows of
    /// concurrent sources added).
    std::vector<StreamSegment> segments;
    /// The bed's layering of each segment (StreamDescription::bed_layers_kg_per_s).
    std::vector<std::vector<PerClass>> bed_layers;
  };
  /// Resolves the stream from the cursor up to `t1` and moves the cursor there.
  /// @pre t1 >= cursor().
  Taken TakeUntil(kernel::SimTime t1);
  kernel::SimTime cursor() const { return cursor_; }

  /// Delivered since the start, and delivered but not yet resolved, at `now`.
  PerClass Delivered(kernel::SimTime now) const;
  PerClass Unresolved(kernel::SimTime now) const;

 private:
  struct Segment {
    kernel::SimTime t0, t1;  // t1 == SimTime::Max() while open
    int cycle = 0;
    PerClass flow;
    std::vector<PerClass> layer_flow;  // empty: mixed
  };
  /// Adds segment `s`'s layers to `layers` (a mixed one spread evenly over them).
  void AddLayers(const Segment& s, std::vector<PerClass>& layers) const;
  int classes_;
  std::vector<Segment> segments_;
  std::map<int, std::size_t> open_;  // source -> index in segments_
  kernel::SimTime cursor_;
  PerClass closed_delivered_;
  PerClass resolved_;
};

}  // namespace sampleline::plant
