#pragma once

// What is left on or in the cutter when a pass ends, in either engine (the Bullet stage,
// bullet_pass_model.h; LIGGGHTS, liggghts/liggghts_pass_model.h): every particle still
// simulated at the last step (Bullet) or frame (LIGGGHTS), where it is in the cutter frame,
// how fast it moves relative to the cutter and whether the rest criterion made it resting.
// A diagnostic: it explains the resting ("blade-top") mass compare-pass reports, and is
// not used by the classification itself.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/cutter.h"

namespace sampleline::dem {

/// Where a particle left at the end of a pass is, from its centre in the cutter frame.
enum class CutterPlace : std::uint8_t {
  kKnifeEdge,  // above the knife plane, within its radius of a knife edge across it
  kLip,        // above the lip bottom, over a lip's bevelled top (the blade top)
  kThroat,     // between the inner walls, between the knife plane and the lip bottom
  kChute,      // below the lip bottom in the throat's footprint: on or over the chute plate
  kAbove,      // over the aperture, above the knife plane
  kElsewhere,  // anywhere else (beside the lips, below them outside the throat)
};

/// "knife edge", "blade top", "throat", "chute", "above", "elsewhere".
std::string CutterPlaceName(CutterPlace place);

/// The place of a sphere of `radius_m` centred at a cutter-frame point (see CutterPlace).
/// Over a lip: within the lip's width (CutterGeometry::lip_width_m) plus the radius ahead of
/// its knife edge, on the side away from the aperture, and within the lips' length plus the
/// radius (a sphere on a lip's end face counts as on the lip).
CutterPlace PlaceOf(const CutterModel& cutter, const btVector3& local, double radius_m);

struct LeftParticle {
  /// The stream particle's id (stream_generator.h); -1 for one held from an earlier pass
  /// (LIGGGHTS does not keep those ids).
  std::int64_t id = -1;
  int class_index = 0;
  std::array<double, 3> local{};  // centre in the cutter frame at the end (m)
  CutterPlace place = CutterPlace::kElsewhere;
  double speed_m_per_s = 0.0;  // relative to the cutter at its centre, at the end
  double slow_s = 0.0;         // how long it had been slower than the rest speed
  bool resting = false;        // the rest criterion held: kept as resting
};

/// Fills `place` from `local` for each particle.
void PlaceLeftovers(const CutterModel& cutter, const std::vector<double>& radius_of_class_m,
                    std::vector<LeftParticle>* left);

}  // namespace sampleline::dem
