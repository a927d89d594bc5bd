#include "plant_models/pile/pile_trip_cache.h"

#include <cstring>

namespace sampleline::plant {
namespace {

// A field added to one of these structures changes what a trip computes and must join the
// key below (then update the size here): these catch the addition on the build's ABI.
static_assert(sizeof(SegregationConfig) == 104, "a new SegregationConfig field: add it to the key");
static_assert(sizeof(MaterialConfig) == 80, "a new MaterialConfig field: add it to the key");
static_assert(sizeof(SizeClass) == 16, "a new SizeClass field: add it to the key");
static_assert(sizeof(SegregationOptions) == 72,
              "a new SegregationOptions field: add it to the key");

// Per entry, beyond its key and cells: the map's node, the shared block and the outcome.
constexpr std::size_t kEntryOverheadBytes = 160;

}  // namespace

void PileTripKey::Add(double v) {
  char bits[sizeof v];
  std::memcpy(bits, &v, sizeof v);
  bytes_.append(bits, sizeof v);
}

void PileTripKey::Add(std::int64_t v) {
  char bits[sizeof v];
  std::memcpy(bits, &v, sizeof v);
  bytes_.append(bits, sizeof v);
}

PileTripKey::PileTripKey(const SegregationConfig& s, const MaterialConfig& m,
                         const SegregationOptions& o) {
  bytes_ += 'S';
  Add(std::int64_t{s.enabled});
  for (double v :
       {s.percolation_scale_m, s.belt_shear_rate_1_per_s, s.transfer_shear_rate_1_per_s,
        s.diffusion_scale, s.pile_overdispersion, s.landing_spread_m, s.landing_spread_exponent,
        s.landing_shift_m, s.landing_shift_per_ln_d_m, s.landing_asymmetry})
    Add(v);
  Add(std::int64_t{s.grid_cells});
  Add(std::int64_t{s.grid_layers});
  Add(std::int64_t{s.landing_laplace});
  bytes_ += 'M';
  Add(static_cast<std::int64_t>(m.classes.size()));
  for (const SizeClass& c : m.classes) {
    Add(c.diameter_m);
    Add(c.mass_fraction);
  }
  // The moisture and the draw-down angle are read by no model (config.h; no scenario key
  // sets them, and tests/scenarios/schema_keys_test.cc holds the moisture to that): the
  // first model that reads one adds it here.
  for (double v : {m.particle_density_kg_per_m3, m.bulk_density_kg_per_m3,
                   m.internal_friction_angle_rad, m.repose_angle_rad, m.top_size_m})
    Add(v);
  bytes_ += 'O';
  Add(static_cast<std::int64_t>(o.cross_section));
  for (double v : {o.pour_surface_speed_ratio, o.belt_surface_speed_ratio, o.flowing_layer_fraction,
                   o.min_segregating_depth_grains, o.relative_tolerance, o.absolute_tolerance})
    Add(v);
  for (bool b : {o.percolation, o.diffusion, o.surface_flow, o.bdf_banded}) Add(std::int64_t{b});
}

void PileTripKey::AddLay(double length_m, double width_m, const std::vector<PerClass>& columns_kg,
                         double heap_s) {
  bytes_ += 'L';
  Add(length_m);
  Add(width_m);
  Add(heap_s);
  Add(static_cast<std::int64_t>(columns_kg.size()));
  for (const PerClass& column : columns_kg) {
    Add(static_cast<std::int64_t>(column.size()));
    for (double kg : column) Add(kg);
  }
}

void PileTripKey::AddEvolve(double duration_s, double shear_rate_per_s) {
  bytes_ += 'E';
  Add(duration_s);
  Add(shear_rate_per_s);
}

void PileTripKey::AddTransfer(double stretch, double transfer_s) {
  bytes_ += 'T';
  Add(stretch);
  Add(transfer_s);
}

std::shared_ptr<const PileTripCache::Outcome> PileTripCache::Find(const std::string& key) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(key);
  if (it == entries_.end()) {
    ++stats_.misses;
    return nullptr;
  }
  ++stats_.hits;
  return it->second;
}

void PileTripCache::Insert(const std::string& key, Outcome outcome) {
  const std::size_t bytes =
      key.size() + outcome.cells_kg.size() * sizeof(double) + kEntryOverheadBytes;
  auto kept = std::make_shared<const Outcome>(std::move(outcome));
  const std::lock_guard<std::mutex> lock(mutex_);
  if (entries_.count(key) > 0) return;  // another thread computed the same trip
  if (stats_.bytes + bytes > max_bytes_) {
    ++stats_.refused;
    return;
  }
  entries_.emplace(key, std::move(kept));
  stats_.bytes += bytes;
  stats_.entries = entries_.size();
}

PileTripCache::Stats PileTripCache::stats() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace sampleline::plant
