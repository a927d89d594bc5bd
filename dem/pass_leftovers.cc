#include "dem/pass_leftovers.h"

#include <cmath>

namespace sampleline::dem {

std::string CutterPlaceName(CutterPlace place) {
  switch (place) {
    case CutterPlace::kKnifeEdge:
      return "knife edge";
    case CutterPlace::kLip:
      return "blade top";
    case CutterPlace::kThroat:
      return "throat";
    case CutterPlace::kChute:
      return "chute";
    case CutterPlace::kAbove:
      return "above";
    case CutterPlace::kElsewhere:
      break;
  }
  return "elsewhere";
}

CutterPlace PlaceOf(const CutterModel& cutter, const btVector3& local, double radius_m) {
  const auto x = static_cast<double>(local.x());
  const auto y = static_cast<double>(local.y());
  const auto z = static_cast<double>(local.z());
  const double h = cutter.blade_height_m();
  const bool throat = cutter.InThroat(local);
  if (z < -h) return throat ? CutterPlace::kChute : CutterPlace::kElsewhere;
  // Each lip's knife edge: how far ahead of it (away from the aperture) and where along it.
  double ahead[2] = {0.0, 0.0};
  double along[2] = {0.0, 0.0};
  if (cutter.kind() == plant::CutterKind::kVezinRotary) {
    // Lip 0 lies on the ray at angle 0, lip 1 on the ray at -beta (bevel behind it): turned
    // by +beta, lip 1 lies on angle 0 with its bevel at negative y.
    const double c = cutter.geometry().centre_radius_m;
    const double b = cutter.sector_rad();
    ahead[0] = y;
    along[0] = x - c;
    ahead[1] = -(x * std::sin(b) + y * std::cos(b));
    along[1] = x * std::cos(b) - y * std::sin(b) - c;
  } else {
    const double a = cutter.geometry().aperture_m;  // lip 0 at x = 0, lip 1 at x = -A
    ahead[0] = x;
    ahead[1] = -a - x;
    along[0] = along[1] = y;
  }
  const double half = cutter.half_length_m();
  const double reach = cutter.geometry().lip_width_m + radius_m;
  bool on_edge = false;
  bool over_lip = false;
  for (int i = 0; i < 2; ++i) {
    // Touching its end faces at most (0.1 mm: Bullet's hull margin is 10 um, LIGGGHTS'
    // resting overlaps are microns).
    if (std::fabs(along[i]) > half + radius_m + 1e-4) continue;
    // The knife edge is the lip's highest line: a sphere whose centre is above the knife
    // plane and within its radius of the edge across it rests on the edge, if on anything.
    on_edge = on_edge || (z >= 0.0 && std::fabs(ahead[i]) <= radius_m);
    over_lip = over_lip || (ahead[i] >= 0.0 && ahead[i] <= reach);
  }
  if (on_edge) return CutterPlace::kKnifeEdge;
  if (throat) return z < 0.0 ? CutterPlace::kThroat : CutterPlace::kAbove;
  return over_lip ? CutterPlace::kLip : CutterPlace::kElsewhere;
}

void PlaceLeftovers(const CutterModel& cutter, const std::vector<double>& radius_of_class_m,
                    std::vector<LeftParticle>* left) {
  for (LeftParticle& p : *left) {
    const btVector3 local(static_cast<btScalar>(p.local[0]), static_cast<btScalar>(p.local[1]),
                          static_cast<btScalar>(p.local[2]));
    p.place = PlaceOf(cutter, local, radius_of_class_m.at(static_cast<std::size_t>(p.class_index)));
  }
}

}  // namespace sampleline::dem
