// Cost of the segregation fit (docs/segregation.md, "Fitting the model"): three
// parameters fitted to synthetic discharge of the original and the improved plant (three
// runs each, noise sd 1.5 g per 0.25 s bin and class), from the documented defaults, on the
// model's full grid (40 x 10, the plant's) and on the CI test's reduced one (20 x 6).

#include <benchmark/benchmark.h>

#include <random>

#include "plant_models/fits/segregation_fit.h"
#include "tests/plant_models/segregation_plants.h"

namespace sampleline::plant {
namespace {

void Fit(benchmark::State& state) {
  SegregationConfig grid;
  grid.grid_cells = static_cast<int>(state.range(0));
  grid.grid_layers = static_cast<int>(state.range(1));
  SegregationConfig truth = grid;
  truth.percolation_scale_m = 1.5 * 0.26 * 0.007945;
  truth.diffusion_scale = 0.06;
  SegregationOptions truth_options;
  truth_options.belt_surface_speed_ratio = 3.0;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.0015);
  std::vector<SegregationExperiment> experiments;
  for (bool improved : {false, true}) {
    SegregationExperiment e{improved ? "improved" : "original", PlantTrip(improved), {}};
    const DischargeCurves clean = SimulateDischarge(e.trip, truth, truth_options, 0.25);
    for (int r = 0; r < 3; ++r) {
      DischargeCurves run = clean;
      for (PerClass& bin : run.mass_kg)
        for (double& m : bin) m += noise(rng);
      e.data.seeds.push_back(r);
      e.data.runs.push_back(run);
    }
    experiments.push_back(e);
  }
  SegregationFitSetup setup;
  setup.config = grid;
  setup.parameters = {"percolation_scale_m", "diffusion_scale", "belt_surface_speed_ratio"};
  SegregationFitResult fit;
  for (auto _ : state) fit = FitSegregation(setup, experiments);
  state.counters["model_runs"] = fit.model_runs;
  state.counters["iterations"] = fit.iterations;
  state.counters["converged"] = fit.converged ? 1 : 0;
}

BENCHMARK(Fit)->Args({40, 10})->Args({20, 6})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace sampleline::plant
