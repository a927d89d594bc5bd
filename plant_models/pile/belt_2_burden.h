#pragma once

// Where the nominal burden lies on belt 2 when it reaches the head pulley: what the timing
// geometry (checks.h, PredictCycle) and the run budget take for the increment's discharge
// into the vezin feed.
//
// A rigid transfer stretches the burden by v2 / v1, so its discharge lasts as long as it
// took to leave belt 1 (length / v1). With the transfer's landing kernel
// (segregation_landing.h) the burden lands spread out: the line takes its head at the body's
// front (pile_body_front.h, Belts::RecordHead), and its end, by the same rule from the other
// side, at the body's back. This predicts both from the burden's shape with the feed's
// make-up in every column (the prediction has no segregation: the kernel's reach differs by
// class, the make-up along the pile hardly changes where the body ends).

#include "plant_models/config.h"
#include "plant_models/pile/pile_shape.h"

namespace sampleline::plant {

struct Belt2Burden {
  /// The body's front behind the rigid stream's front (m; negative: ahead of it).
  double body_front_behind_rigid_m = 0.0;
  /// From the body's front to its back (m): the discharge lasts this / v2.
  double body_length_m = 0.0;
  /// The landed pile, from its first mass to its last (the body and the kernel's thin tails,
  /// which still feed the vezin): its front behind the rigid stream's (m) and its length.
  double landed_front_behind_rigid_m = 0.0;
  double landed_length_m = 0.0;
};

/// The burden of `shape` holding `increment_kg` with the feed's make-up, on belt 2.
/// @throws std::invalid_argument on non-positive belt speeds.
Belt2Burden PredictBelt2Burden(const LineConfig& config, const BurdenShape& shape,
                               double increment_kg);

}  // namespace sampleline::plant
