#pragma once

// The active zone of the belt-transfer experiment (issue 14 item 1; docs/segregation.md,
// "Shortcuts and their checks"): during the transfer and the discharge, a particle that
// rides a belt at rest relative to it, away from every place where something happens (the
// head edge being fed, the landing zone on belt 2), is carried kinematically
// (ParticleWorld::Carry: a rigid translation with its belt, not integrated), and becomes
// dynamic again (ParticleWorld::Release) when
//   - it comes within its belt's active region (the experiment states the regions and
//     derives their extent from the geometry and the grains, belt_transfer_experiment.cc), or
//   - a dynamic particle that moves relative to it could set it in motion before the next
//     check (directly, or through a grain it strikes: ActiveZone::WakeNear states the
//     distance): so a grain never hits, or loses the support of, a carried one, and a
//     disturbance that spreads through the pile wakes the grains ahead of it.
// A dynamic particle is carried once it has been at rest relative to its belt (centre speed
// plus spin times radius under the rest speed) for the settle time, outside the regions.
// The checks run every `check_steps` steps; every decision depends on the world's state
// alone, so a seed's run stays deterministic.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "dem/particle_world.h"

namespace sampleline::dem {

struct ActiveZoneOptions {
  /// Slower than this (m/s, centre speed relative to the belt plus spin x radius) is at rest:
  /// the experiment's settle criterion.
  double rest_speed_m_per_s = 0.01;
  /// At rest this long (s) before the particle is carried.
  double settle_s = 0.2;
  /// Steps between checks.
  int check_steps = 5;
};

/// An x interval of one belt (0: belt 1, 1: belt 2) where every particle stays dynamic.
struct ActiveRegion {
  int belt = 0;
  double x_min_m = -1e300;
  double x_max_m = 1e300;
};

class ActiveZone {
 public:
  /// Belt 1's top at z = 0 runs at `v1`, belt 2's at z = `belt_2_top_z_m` at `v2` (a particle
  /// above half-way between them rides belt 1); `max_radius_m` is the largest grain's.
  /// @throws std::invalid_argument on a non-positive speed, radius, settle time or check
  /// interval, or belt 2 not below belt 1.
  ActiveZone(ParticleWorld& world, double v1_m_per_s, double v2_m_per_s, double belt_2_top_z_m,
             double max_radius_m, const ActiveZoneOptions& options);
  void SetRegions(const std::vector<ActiveRegion>& regions) { regions_ = regions; }
  /// Call after every ParticleWorld::Step (and after removing particles from the world).
  void AfterStep();
  /// After a rigid translation of the carried particles (ParticleWorld::Translate).
  void Rekey();
  std::int64_t carries() const { return carries_; }
  std::int64_t releases() const { return releases_; }

 private:
  struct Entry {
    double xi[3] = {0.0, 0.0, 0.0};  // centre in the belt's co-moving frame (m)
    std::int64_t key = 0;
    int belt = 0;
  };
  int BeltOf(double z) const { return z > 0.5 * belt_2_top_z_m_ ? 0 : 1; }
  double Now() const;
  bool InRegion(int belt, double x, double radius) const;
  std::int64_t Key(const double xi[2]) const;  // the (x, y) cell
  void Insert(int slot);
  void Erase(int slot);
  void Wake(int slot);
  void WakeNear(int slot);

  ParticleWorld& world_;
  double speed_[2] = {0.0, 0.0};
  double belt_2_top_z_m_ = 0.0;
  double max_radius_m_ = 0.0;
  double cell_m_ = 0.0;
  ActiveZoneOptions options_;
  std::vector<ActiveRegion> regions_;
  std::vector<int> rest_checks_;  // per slot: consecutive checks at rest
  std::vector<Entry> entries_;    // per slot, for carried particles
  std::unordered_map<std::int64_t, std::vector<int>> cells_[2];  // per belt: carried slots
  std::vector<int> carried_;  // carried slots, ascending after each check
  std::int64_t steps_ = 0;
  std::int64_t carries_ = 0;
  std::int64_t releases_ = 0;
};

}  // namespace sampleline::dem
