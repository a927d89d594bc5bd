#include "dem/lab/belt_transfer_active_zone.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plant_models/config.h"

namespace sampleline::dem {
namespace {

// Added to the reach of a moving grain: contacts are found a little before the surfaces
// touch (the adhesion range, the broadphase's 0.5 mm leaf margin, particle_world.cc), and
// a carried grain's float pose is within a few um of its exact one.
constexpr double kContactMarginM = 5e-4;
// Cells per axis in a key. The grid is over the belt's plane (x, y): the piles are a few
// grains deep, so a cell's column holds few grains.
constexpr std::int64_t kAxis = 1 << 24;

}  // namespace

ActiveZone::ActiveZone(ParticleWorld& world, double v1_m_per_s, double v2_m_per_s,
                       double belt_2_top_z_m, double max_radius_m, const ActiveZoneOptions& options)
    : world_(world),
      belt_2_top_z_m_(belt_2_top_z_m),
      max_radius_m_(max_radius_m),
      cell_m_(4.0 * max_radius_m),
      options_(options) {
  if (!(v1_m_per_s > 0.0) || !(v2_m_per_s > 0.0) || !(max_radius_m > 0.0) ||
      !(options.settle_s > 0.0) || !(options.rest_speed_m_per_s > 0.0) || options.check_steps < 1 ||
      !(belt_2_top_z_m < 0.0)) {
    throw std::invalid_argument(
        "ActiveZone: need belt speeds, the largest radius, the rest speed and the settle time "
        "> 0, check_steps >= 1 and belt 2 below belt 1");
  }
  speed_[0] = v1_m_per_s;
  speed_[1] = v2_m_per_s;
}

double ActiveZone::Now() const {
  return static_cast<double>(world_.stats().steps) * world_.time_step_s();
}

bool ActiveZone::InRegion(int belt, double x, double radius) const {
  // What the belt carries in before the next check, plus the grain's own extent.
  const double reach = radius + speed_[belt] * (options_.check_steps + 1) * world_.time_step_s();
  for (const ActiveRegion& r : regions_) {
    if (r.belt == belt && x + reach > r.x_min_m && x - reach < r.x_max_m) return true;
  }
  return false;
}

std::int64_t ActiveZone::Key(const double xi[2]) const {
  std::int64_t key = 0;
  for (int i = 0; i < 2; ++i) {
    const auto c = static_cast<std::int64_t>(std::floor(xi[i] / cell_m_)) + kAxis / 2;
    key = key * kAxis + std::clamp<std::int64_t>(c, 0, kAxis - 1);
  }
  return key;
}

void ActiveZone::Insert(int slot) {
  if (entries_.size() <= static_cast<std::size_t>(slot)) {
    entries_.resize(static_cast<std::size_t>(slot) + 1);
  }
  Entry& e = entries_[static_cast<std::size_t>(slot)];
  const btVector3 x = world_.Position(slot);
  e.belt = BeltOf(static_cast<double>(x.z()));
  e.xi[0] = static_cast<double>(x.x()) - speed_[e.belt] * Now();
  e.xi[1] = static_cast<double>(x.y());
  e.xi[2] = static_cast<double>(x.z());
  e.key = Key(e.xi);
  cells_[e.belt][e.key].push_back(slot);
}

void ActiveZone::Erase(int slot) {
  const Entry& e = entries_.at(static_cast<std::size_t>(slot));
  auto it = cells_[e.belt].find(e.key);
  if (it == cells_[e.belt].end()) return;
  std::vector<int>& v = it->second;
  v.erase(std::remove(v.begin(), v.end(), slot), v.end());
  if (v.empty()) cells_[e.belt].erase(it);
}

void ActiveZone::Wake(int slot) {
  world_.Release(slot);
  Erase(slot);
  rest_checks_[static_cast<std::size_t>(slot)] = 0;
  ++releases_;
}

// Wakes the carried grains that the moving dynamic grain `slot` could set in motion before
// the next check. In each belt's co-moving frame the carried grains stand still and the
// moving one closes at most s = |v - v_belt| T + g T^2 / 2 in the time T to the check after
// next. A grain it strikes can itself move up to 2 s in that time (struck by a heavier
// grain it takes up to twice the striker's speed), and pushes at once, within the same
// solver step, the grains touching it: so a carried grain stays still only farther than
// r_moving + 2 r_max + 3 s + d_max (the struck grain, the distance it travels, and one
// more grain of the contact network) from the moving one's centre. (Measured: with the
// striker's own reach alone, r + r + s, the layer on belt 2 spread less under the
// transfer's bouncing fines, 19-22 grains splashed against 30-43 in the full runs: the
// struck grains rebounded off carried neighbours as off walls.)
void ActiveZone::WakeNear(int slot) {
  const Particle& p = world_.particle(slot);
  const btVector3 x = world_.Position(slot);
  const btVector3 v = world_.Velocity(slot);
  const double horizon = (options_.check_steps + 1) * world_.time_step_s();
  for (int belt = 0; belt < 2; ++belt) {
    if (cells_[belt].empty()) continue;
    const double rel = std::hypot(static_cast<double>(v.x()) - speed_[belt],
                                  static_cast<double>(v.y()), static_cast<double>(v.z()));
    if (rel < options_.rest_speed_m_per_s) continue;
    const double s = rel * horizon + 0.5 * plant::kGravityMPerS2 * horizon * horizon;
    // Centre distance below which a carried grain of the largest size is woken.
    const double reach =
        p.radius_m + 2.0 * max_radius_m_ + 3.0 * s + 2.0 * max_radius_m_ + kContactMarginM;
    const double xi[3] = {static_cast<double>(x.x()) - speed_[belt] * Now(),
                          static_cast<double>(x.y()), static_cast<double>(x.z())};
    const int span = static_cast<int>(std::ceil(reach / cell_m_));
    std::vector<int> hits;
    for (int i = -span; i <= span; ++i) {
      for (int j = -span; j <= span; ++j) {
        const double probe[2] = {xi[0] + i * cell_m_, xi[1] + j * cell_m_};
        auto it = cells_[belt].find(Key(probe));
        if (it == cells_[belt].end()) continue;
        for (int q : it->second) {
          const Entry& e = entries_[static_cast<std::size_t>(q)];
          const double dx = e.xi[0] - xi[0], dy = e.xi[1] - xi[1], dz = e.xi[2] - xi[2];
          const double limit = reach - max_radius_m_ + world_.particle(q).radius_m;
          if (dx * dx + dy * dy + dz * dz < limit * limit) hits.push_back(q);
        }
      }
    }
    std::sort(hits.begin(), hits.end());  // the same order whatever the hash table's
    hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
    for (int q : hits) Wake(q);
  }
}

void ActiveZone::AfterStep() {
  if (++steps_ % options_.check_steps != 0) return;
  const std::vector<int>& active = world_.active();
  if (!active.empty() && rest_checks_.size() <= static_cast<std::size_t>(active.back())) {
    rest_checks_.resize(static_cast<std::size_t>(active.back()) + 1, 0);
  }
  // Particles taken out of the world since the last check (ParticleWorld::RemoveParticle
  // released them) leave the grid.
  std::vector<int> still;
  for (int slot : carried_) {
    if (world_.carried(slot)) {
      still.push_back(slot);
    } else {
      Erase(slot);
    }
  }
  carried_.swap(still);
  // 1. Carry the grains that have rested for the settle time outside the regions.
  const double check_s = options_.check_steps * world_.time_step_s();
  const double t = Now();
  for (int slot : active) {
    if (world_.carried(slot)) continue;
    const Particle& p = world_.particle(slot);
    const btVector3 x = world_.Position(slot);
    const int belt = BeltOf(static_cast<double>(x.z()));
    btVector3 v = world_.Velocity(slot);
    v.setX(v.x() - static_cast<btScalar>(speed_[belt]));
    const double w = static_cast<double>(p.body->getAngularVelocity().length());
    int& rest = rest_checks_[static_cast<std::size_t>(slot)];
    rest = static_cast<double>(v.length()) + w * p.radius_m < options_.rest_speed_m_per_s ? rest + 1
                                                                                          : 0;
    if (rest * check_s < options_.settle_s ||
        InRegion(belt, static_cast<double>(x.x()), p.radius_m)) {
      continue;
    }
    world_.Carry(slot, btVector3(static_cast<btScalar>(speed_[belt]), 0, 0));
    Insert(slot);
    carried_.push_back(slot);
    ++carries_;
  }
  // 2. Wake the carried grains the belts bring into a region...
  for (int slot : carried_) {
    const Entry& e = entries_[static_cast<std::size_t>(slot)];
    if (InRegion(e.belt, e.xi[0] + speed_[e.belt] * t, world_.particle(slot).radius_m)) {
      Wake(slot);
    }
  }
  // 3. ... and those a moving grain could reach.
  for (int slot : active) {
    if (!world_.carried(slot)) WakeNear(slot);
  }
  still.clear();
  for (int slot : carried_) {
    if (world_.carried(slot)) still.push_back(slot);
  }
  std::sort(still.begin(), still.end());
  carried_.swap(still);
}

void ActiveZone::Rekey() {
  for (auto& c : cells_) c.clear();
  for (int slot : carried_) {
    if (world_.carried(slot)) Insert(slot);
  }
}

}  // namespace sampleline::dem
