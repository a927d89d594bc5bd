#pragma once

// The line's mass balance at one instant: what the feeders delivered against where it is.
// Every station adds its own holdings (Station::AddTo(MassBalance&) const); line.cc sums
// them. The residual is round-off only (line.h explains why).

#include "kernel/sim_time.h"
#include "plant_models/config.h"

namespace sampleline::plant {

struct MassBalance {
  kernel::SimTime time;
  PerClass fed_kg;
  PerClass mill_feed_kg;
  PerClass primary_cutter_kg;
  PerClass belt_1_kg;
  PerClass belt_2_kg;
  PerClass in_flight_kg;
  PerClass sample_kg;
  PerClass reject_kg;           // all of the reject return
  PerClass reject_returned_kg;  // of which back on the mill feed belt already

  /// Every holding zero for `classes` classes at `time`.
  static MassBalance Empty(kernel::SimTime time, std::size_t classes);
  /// Sum of all holdings (everything but fed), per class.
  PerClass Accounted() const;
  /// fed - accounted, per class.
  PerClass Residual() const;
  /// max over classes of |residual| / fed (0 where nothing was fed).
  double MaxRelativeResidual() const;
};

}  // namespace sampleline::plant
