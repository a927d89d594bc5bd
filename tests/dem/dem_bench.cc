// Speed of the particle stage (issue #5): a reference vezin pass, one whole cycle's vezin
// passes, and the cost against feed rate. Figures and how to read them: docs/dem.md.
//
//   build/tests/dem/dem_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "dem/bullet_pass_model.h"
#include "dem/contact_laws.h"
#include "dem/contact_table.h"
#include "dem/lab/calibration.h"
#include "dem/lab/draw_down.h"
#include "plant_models/config.h"
#include "tests/dem/pass_fixtures.h"

namespace sampleline::dem {
namespace {

// Vezin feed at a nominal primary rate: the primary increment Q A_p / V (50 mm aperture,
// 0.45 m/s) leaves belt 2 over the ~10.8 s the 8 vezin turns take (the study), so the vezin
// sees Q * (0.05 / 0.45) / 10.8 s = 0.21 kg/s at 73 t/h.
double VezinFeedKgPerS(double primary_t_per_h) {
  return plant::TonnesPerHourToKgPerS(primary_t_per_h) * (0.05 / 0.45) / 10.8;
}

void Report(benchmark::State& state, double passes, double particle_steps, double sim_s,
            double wall_s) {
  state.counters["passes_per_s"] = passes / wall_s;
  state.counters["wall_per_pass_s"] = wall_s / passes;
  state.counters["particle_steps_per_s"] = particle_steps / wall_s;
  state.counters["sim_s_per_wall_s"] = sim_s / wall_s;
}

// One pass per iteration, a new seed each.
void RunPasses(benchmark::State& state, BulletPassModel& model, testing::PassSpec spec) {
  double passes = 0, steps = 0, sim = 0, wall = 0;
  for (auto _ : state) {
    spec.seed++;
    model.Pass(testing::MakePass(spec));
    const auto& d = model.last_diagnostics();
    passes += 1;
    steps += static_cast<double>(d.particle_steps);
    sim += d.simulated_s;
    wall += d.wall_s;
  }
  Report(state, passes, steps, sim, wall);
}

// The reference pass: original settings (A 60 mm, gamma 70 deg, 45 cm/s), nominal feed.
void ReferencePass(benchmark::State& state) {
  DemConfig config;
  config.threads = static_cast<int>(state.range(0));
  BulletPassModel model(config);
  testing::PassSpec spec;
  spec.flow_kg_per_s = VezinFeedKgPerS(73.0);
  RunPasses(state, model, spec);
}
BENCHMARK(ReferencePass)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5);

// The reference pass with the soft Hertz-Mindlin law, at the largest step that resolves its
// contacts (the table's MaxTimeStep); the rest criterion kept at the same time (100 steps of
// 0.16 ms = 16 ms).
// The stage's configuration for the soft law: the largest step that resolves its contacts
// for these classes, and the rest criterion kept at 100 impulse steps (16 ms).
DemConfig SoftConfig(const plant::MaterialConfig& material) {
  DemConfig config;
  config.contact_law = ContactLawKind::kHertzMindlin;
  std::vector<double> diameters;
  for (const auto& c : material.classes) diameters.push_back(c.diameter_m);
  const std::unique_ptr<const ContactLaw> law = MakeContactLaw(config);
  config.time_step_s =
      ContactTable(*law, diameters, material.particle_density_kg_per_m3).max_time_step_s();
  config.rest_steps = static_cast<int>(std::ceil(100 * 1.6e-4 / config.time_step_s));
  return config;
}

void SoftReferencePass(benchmark::State& state) {
  testing::PassSpec spec;
  const DemConfig config = SoftConfig(spec.material);
  BulletPassModel model(config);
  spec.flow_kg_per_s = VezinFeedKgPerS(73.0);
  RunPasses(state, model, spec);
  state.counters["time_step_us"] = config.time_step_s * 1e6;
}
BENCHMARK(SoftReferencePass)->Unit(benchmark::kMillisecond)->Iterations(2);

// One cycle (primary cut to vezin park, 242 s of plant time): its 8 particle-resolved vezin
// passes. The ratio real_time_ratio = 242 s / wall time of the 8 passes must be >= 30
// (issue 12).
void RunVezinCycles(benchmark::State& state, const DemConfig& config) {
  double wall = 0, cycles = 0, steps = 0;
  for (auto _ : state) {
    BulletPassModel model(config);
    testing::PassSpec spec;
    spec.flow_kg_per_s = VezinFeedKgPerS(73.0);
    for (int i = 0; i < 8; ++i) {
      spec.seed = 1000 + static_cast<std::uint64_t>(i);
      spec.increment = i;
      model.Pass(testing::MakePass(spec));
      wall += model.last_diagnostics().wall_s;
      steps += static_cast<double>(model.last_diagnostics().particle_steps);
    }
    cycles += 1;
  }
  state.counters["wall_per_cycle_s"] = wall / cycles;
  state.counters["real_time_ratio"] = 242.0 * cycles / wall;
  state.counters["particle_steps_per_s"] = steps / wall;
}

void VezinCycle(benchmark::State& state) {
  DemConfig config;
  config.threads = static_cast<int>(state.range(0));
  RunVezinCycles(state, config);
}
BENCHMARK(VezinCycle)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

// The same cycle with the soft Hertz-Mindlin law (its cost beside the impulse law's).
void SoftVezinCycle(benchmark::State& state) {
  RunVezinCycles(state, SoftConfig(testing::PassSpec{}.material));
}
BENCHMARK(SoftVezinCycle)->Unit(benchmark::kMillisecond)->Iterations(1);

// Cost against the primary feed rate, 60 to 120 t/h (the vezin feed scales with it).
void FeedRate(benchmark::State& state) {
  BulletPassModel model;
  testing::PassSpec spec;
  spec.flow_kg_per_s = VezinFeedKgPerS(static_cast<double>(state.range(0)));
  double passes = 0, steps = 0, sim = 0, wall = 0, particles = 0;
  for (auto _ : state) {
    spec.seed++;
    model.Pass(testing::MakePass(spec));
    const auto& d = model.last_diagnostics();
    passes += 1;
    steps += static_cast<double>(d.particle_steps);
    sim += d.simulated_s;
    wall += d.wall_s;
    particles += static_cast<double>(d.particles_generated);
  }
  Report(state, passes, steps, sim, wall);
  state.counters["particles_per_pass"] = particles / passes;
}
BENCHMARK(FeedRate)->DenseRange(60, 120, 15)->Unit(benchmark::kMillisecond)->Iterations(4);

// Edge-angle sweep (issue 12): what the blade tops hold after each of N reference passes
// (8: one vezin cycle), and the extraction per class over them, against the edge angle, for
// one contact law (argument 0: impulse, 1: Hertz-Mindlin); the same N streams (seeds 500 ..)
// at every angle. Printed as the table in docs/dem.md, with the contact knobs it ran with.
void EdgeAngleSweep(benchmark::State& state) {
  const bool soft = state.range(0) == 1;
  const int passes = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const ContactKnobs k = DemConfig{}.knobs;
    std::printf(
        "knobs: rolling_scale %.3g, restitution_scale %.3g, friction_scale %.3g, "
        "soft_restitution_scale %.3g, soft_rolling_scale %.3g, soft_friction_scale %.3g\n",
        k.rolling_scale, k.restitution_scale, k.friction_scale, k.soft_restitution_scale,
        k.soft_rolling_scale, k.soft_friction_scale);
    std::printf(
        "| law | edge angle | held after pass 1 .. %d (g) | sample per pass (g) | extraction 2.5 / "
        "6.3 / 10 / 13.3 / 15 mm (%%) | CPU (s) |\n",
        passes);
    for (const double gamma : {1.0, 10.0, 20.0, 45.0, 70.0}) {
      testing::PassSpec spec;
      spec.flow_kg_per_s = VezinFeedKgPerS(73.0);
      spec.edge_angle_deg = gamma;
      BulletPassModel model(soft ? SoftConfig(spec.material) : DemConfig{});
      const std::size_t n = spec.material.classes.size();
      std::vector<double> sample(n, 0.0), fed(n, 0.0);
      std::string held;
      const std::clock_t cpu0 = std::clock();
      for (int i = 0; i < passes; ++i) {
        spec.seed = 500 + static_cast<std::uint64_t>(i);
        spec.increment = i;
        const plant::CutterPassResult r = model.Pass(testing::MakePass(spec));
        double resting = 0.0;
        for (std::size_t c = 0; c < n; ++c) {
          sample[c] += r.sample_kg[c];
          fed[c] += r.fed_kg[c];
          resting += r.resting_kg[c];
        }
        char buf[32];
        std::snprintf(buf, sizeof buf, "%s%.2f", i == 0 ? "" : " / ", resting * 1e3);
        held += buf;
      }
      const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
      double s_total = 0.0, f_total = 0.0;
      for (std::size_t c = 0; c < n; ++c) {
        s_total += sample[c];
        f_total += fed[c];
      }
      std::string extraction;
      for (std::size_t c = 0; c < n; ++c) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%s%.0f", c == 0 ? "" : " / ",
                      100.0 * (sample[c] / s_total) / (fed[c] / f_total));
        extraction += buf;
      }
      std::printf("| %s | %.0f deg | %s | %.1f | %s | %.1f |\n", soft ? "Hertz-Mindlin" : "impulse",
                  gamma, held.c_str(), s_total * 1e3 / passes, extraction.c_str(), cpu_s);
      std::fflush(stdout);
    }
  }
}

// The soft law costs ~10 x per pass: 3 passes (seeds 500-502) per angle instead of 8.
BENCHMARK(EdgeAngleSweep)->Args({0, 8})->Args({1, 3})->Unit(benchmark::kSecond)->Iterations(1);

// One lab run of the designed experiment (calibration_design.h): a poured heap and a
// draw-down test of N particles of the plant's distribution, the cost unit of
// `sampleline calibrate` (docs/calibration.md).
void LabRunCost(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  DemConfig config;
  config.time_step_s = kLabTimeStepS;
  const plant::MaterialConfig material;
  for (auto _ : state) {
    const HeapTestResult heap = RunHeapTest(config, material, n, 29);
    const DrawDownResult dd = RunDrawDownTest(config, material, n, 29);
    state.counters["heap_deg"] = heap.angle_rad * 180.0 / 3.14159265358979323846;
    state.counters["draw_down_deg"] = dd.angle_rad * 180.0 / 3.14159265358979323846;
    state.counters["particle_steps"] = static_cast<double>(heap.particle_steps + dd.particle_steps);
    state.counters["heap_s"] = heap.wall_s;
    state.counters["draw_down_s"] = dd.wall_s;
  }
}
BENCHMARK(LabRunCost)->Arg(500)->Arg(2000)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace sampleline::dem
