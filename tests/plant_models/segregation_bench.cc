// Cost of one pile's segregation over a full trip (docs/segregation.md, "Performance").
// The pile is laid as the line lays it (plant_models/pile/pile_shape.h) and goes through the
// line's sequence: heap formation under the discharge chute, belt 1, transfer, belt 2.

#include <benchmark/benchmark.h>

#include "plant_models/config.h"
#include "plant_models/pile/pile_shape.h"
#include "plant_models/pile/segregation.h"

namespace sampleline::plant {
namespace {

struct Trip {
  double belt_1_speed_m_per_s;
  double cutter_speed_m_per_s;
  double feed_kg_per_s;
};

void RunTrip(benchmark::State& state, const Trip& trip, bool bdf) {
  const LineConfig config;
  const MaterialConfig& material = config.material;
  const SampleBeltsConfig& belts = config.belts;
  const double increment_kg =
      trip.feed_kg_per_s * config.primary.aperture_m / trip.cutter_speed_m_per_s;
  PerClass kg;
  for (const SizeClass& c : material.classes) kg.push_back(increment_kg * c.mass_fraction);
  const BurdenShape shape =
      ShapeBurden(increment_kg / material.bulk_density_kg_per_m3, material.repose_angle_rad,
                  trip.belt_1_speed_m_per_s, config.primary.discharge_duration_s,
                  belts.belt_1.width_m, belts.segregation.grid_cells);
  const std::vector<PerClass> columns = DistributeColumns(shape, kg);
  SegregationOptions options;
  options.bdf_banded = bdf;
  long steps = 0;
  for (auto _ : state) {
    PileSegregation pile(belts.segregation, material, options);
    const double shear = pile.parameters().belt_shear_rate_1_per_s;
    pile.Lay(shape.length_m, belts.belt_1.width_m, columns);
    pile.FormHeap(config.primary.discharge_duration_s);
    pile.Evolve((belts.belt_1.length_m - shape.front_offset_m) / trip.belt_1_speed_m_per_s, shear);
    pile.Transfer(belts.belt_2.speed_m_per_s / trip.belt_1_speed_m_per_s, belts.transfer_time_s);
    pile.Evolve(belts.belt_2.length_m / belts.belt_2.speed_m_per_s, shear);
    steps = pile.cvode_steps();
    benchmark::DoNotOptimize(pile.TotalMass());
  }
  state.counters["cvode_steps"] = static_cast<double>(steps);
}

// Original settings: belt 1 at 0.03 m/s, cutter 0.45 m/s, 73 t/h.
void TripOriginal(benchmark::State& state) { RunTrip(state, {0.03, 0.45, 73.0 / 3.6}, false); }
// Improved settings: belt 1 at 0.015 m/s, cutter 0.34 m/s, 60 t/h.
void TripImproved(benchmark::State& state) { RunTrip(state, {0.015, 0.34, 60.0 / 3.6}, false); }
// The same ODE with BDF and the banded direct solver (for comparison).
void TripOriginalBdfBanded(benchmark::State& state) {
  RunTrip(state, {0.03, 0.45, 73.0 / 3.6}, true);
}

BENCHMARK(TripOriginal)->Unit(benchmark::kMillisecond);
BENCHMARK(TripImproved)->Unit(benchmark::kMillisecond);
BENCHMARK(TripOriginalBdfBanded)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace sampleline::plant
