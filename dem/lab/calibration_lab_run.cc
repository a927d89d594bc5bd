#include "dem/lab/calibration_lab_run.h"

#include <algorithm>
#include <ctime>
#include <numbers>
#include <utility>

namespace sampleline::dem {
namespace {

double ProcessCpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

DemConfig LabConfigFor(const DemConfig& base, const DesignOptions& o, const ContactKnobs& knobs) {
  DemConfig config = base;
  config.knobs = knobs;
  const double law_step = LabTimeStep(config, o.material);
  config.time_step_s = o.lab_time_step_s > 0.0 ? std::min(o.lab_time_step_s, law_step) : law_step;
  return config;
}

LabRun RunLabTests(const DemConfig& base, const DesignOptions& o, const ContactKnobs& knobs,
                   std::vector<double> coded, std::uint64_t seed, std::string role) {
  const double cpu_start = ProcessCpuSeconds();
  const DemConfig config = LabConfigFor(base, o, knobs);
  LabRun run;
  run.coded = std::move(coded);
  run.knobs = knobs;
  run.seed = seed;
  run.role = std::move(role);
  run.drop = RunDropTest(config, o.drop_diameter_m, o.material.particle_density_kg_per_m3,
                         o.drop_height_m);
  InclineOptions incline = o.incline;
  incline.density_kg_per_m3 = o.material.particle_density_kg_per_m3;
  run.incline = RunInclineTest(config, incline);
  if (o.heap_particles > 0) {
    run.heap = RunHeapTest(config, o.material, o.heap_particles, seed, o.heap);
  }
  if (o.draw_down_particles > 0) {
    run.draw_down = RunDrawDownTest(config, o.material, o.draw_down_particles, seed, o.draw_down);
  }
  if (o.box_flow_particles > 0) {
    run.box_flow = RunBoxFlowTest(config, o.material, o.box_flow_particles, seed, o.box_flow);
  }
  run.cpu_s = ProcessCpuSeconds() - cpu_start;
  return run;
}

std::string ResponseName(Response r) {
  switch (r) {
    case Response::kReposeAngle:
      return "angle of repose";
    case Response::kDrawDownAngle:
      return "draw-down angle";
    case Response::kRestitution:
      return "restitution";
    case Response::kSlumpAngle:
      return "slump angle";
    case Response::kRestAngle:
      return "rest angle on steel";
  }
  return "?";
}

std::string ResponseUnit(Response r) { return r == Response::kRestitution ? "" : "deg"; }

double LabRun::Value(Response r) const {
  const double deg = 180.0 / std::numbers::pi;
  switch (r) {
    case Response::kReposeAngle:
      return heap.angle_rad * deg;
    case Response::kDrawDownAngle:
      return draw_down.angle_rad * deg;
    case Response::kRestitution:
      return drop.restitution;
    case Response::kSlumpAngle:
      return box_flow.slope.angle_rad * deg;
    case Response::kRestAngle:
      return incline.rest_angle_rad * deg;
  }
  return 0.0;
}

}  // namespace sampleline::dem
