#include "dem/lab/belt_transfer_pile.h"

#include <algorithm>
#include <utility>

namespace sampleline::dem {
namespace {

// A stretch of belt this long with no grain centre on it separates the splash from the heap:
// two of the largest grains (2 x 15 mm), 0.3 s of belt 2's travel at 10 cm/s.
constexpr double kSplashGapM = 0.03;

}  // namespace

double PileTop(const StageProfile& stage) {
  double top = 0.0;
  for (const PileColumn& c : stage.columns) top = std::max(top, c.top_m);
  return top;
}

double PileFront(const ParticleWorld& world) {
  double front = -1e300;
  for (int s : world.active()) {
    front =
        std::max(front, static_cast<double>(world.Position(s).x()) + world.particle(s).radius_m);
  }
  return front;
}

std::vector<int> ApartFromTheHeap(const ParticleWorld& world) {
  std::vector<std::pair<double, int>> along;
  for (int s : world.active()) along.emplace_back(static_cast<double>(world.Position(s).x()), s);
  std::sort(along.begin(), along.end());
  std::size_t best_first = 0, best_last = 0, first = 0;
  double best_mass = -1.0, mass = 0.0;
  for (std::size_t i = 0; i < along.size(); ++i) {
    if (i > 0 && along[i].first - along[i - 1].first >= kSplashGapM) {
      first = i;
      mass = 0.0;
    }
    mass += world.particle(along[i].second).mass_kg;
    if (mass > best_mass) {
      best_mass = mass;
      best_first = first;
      best_last = i;
    }
  }
  std::vector<int> apart;
  for (std::size_t i = 0; i < along.size(); ++i) {
    if (i < best_first || i > best_last) apart.push_back(along[i].second);
  }
  return apart;
}

StageProfile ProfileOnBelt(const ParticleWorld& world, const std::string& stage, double belt_top_z,
                           int bins, std::size_t classes) {
  StageProfile out;
  out.stage = stage;
  double back = 1e300;
  const double front = PileFront(world);
  for (int s : world.active()) {
    back = std::min(back, static_cast<double>(world.Position(s).x()) - world.particle(s).radius_m);
  }
  if (world.active().empty()) return out;
  out.length_m = front - back;
  const double dx = out.length_m / bins;
  out.columns.resize(static_cast<std::size_t>(bins));
  std::vector<std::vector<double>> height_sum(static_cast<std::size_t>(bins),
                                              std::vector<double>(classes, 0.0));
  std::vector<std::vector<int>> count(static_cast<std::size_t>(bins), std::vector<int>(classes, 0));
  for (int i = 0; i < bins; ++i) {
    PileColumn& c = out.columns[static_cast<std::size_t>(i)];
    c.x_from_front_m = i * dx;
    c.length_m = dx;
    c.mass_kg.assign(classes, 0.0);
    c.mean_height_m.assign(classes, 0.0);
  }
  for (int s : world.active()) {
    const Particle& p = world.particle(s);
    const btVector3 x = world.Position(s);
    const int i =
        std::clamp(static_cast<int>((front - static_cast<double>(x.x())) / dx), 0, bins - 1);
    const auto ci = static_cast<std::size_t>(p.class_index);
    PileColumn& c = out.columns[static_cast<std::size_t>(i)];
    const double z = static_cast<double>(x.z()) - belt_top_z;
    c.mass_kg[ci] += p.mass_kg;
    c.top_m = std::max(c.top_m, z + p.radius_m);
    height_sum[static_cast<std::size_t>(i)][ci] += z;
    ++count[static_cast<std::size_t>(i)][ci];
  }
  for (std::size_t i = 0; i < out.columns.size(); ++i) {
    for (std::size_t c = 0; c < classes; ++c) {
      if (count[i][c] > 0) out.columns[i].mean_height_m[c] = height_sum[i][c] / count[i][c];
    }
  }
  return out;
}

}  // namespace sampleline::dem
