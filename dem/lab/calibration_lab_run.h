#pragma once

// What one lab run of the designed experiment is (calibration_design.h): the design's
// options, the plan of a run (knobs, coded point, seed, role), the run's results and the
// function that makes it. A header of its own because three parts share it: the design
// that plans and analyses the runs, the worker processes that make them
// (calibration_jobs.h) and the journal that keeps them (calibration_journal.h); neither
// of the last two needs the design's analysis.

#include <cstdint>
#include <string>
#include <vector>

#include "dem/dem_config.h"
#include "dem/lab/calibration.h"
#include "dem/lab/draw_down.h"
#include "plant_models/config.h"

namespace sampleline::dem {

/// A knob of ContactKnobs varied by the design, at two levels.
struct DesignFactor {
  std::string name;  // "rolling_scale", "restitution_scale", "friction_scale", ...
  double low = 0.0;
  double high = 0.0;
};

enum class Response { kReposeAngle, kDrawDownAngle, kRestitution };
constexpr int kResponseCount = 3;
std::string ResponseName(Response r);
std::string ResponseUnit(Response r);

struct DesignOptions {
  plant::MaterialConfig material;  // the plant's size distribution and densities
  std::vector<DesignFactor> factors = {
      {"rolling_scale", 0.1, 0.9}, {"restitution_scale", 0.8, 1.2}, {"friction_scale", 0.7, 1.1}};
  int heap_particles = 2000;
  int draw_down_particles = 0;  // 0: none (docs/calibration.md: not yet usable)
  int replicates = 1;           // seeds per factorial corner (the study: one)
  int centre_points = 2;        // seeds at the centre (pure error, curvature)
  int verify_seeds = 3;         // seeds at the chosen knobs
  int jobs = 1;                 // lab runs at a time, each in its own process (calibration_jobs.h)
  std::uint64_t seed = 29;
  double drop_diameter_m = 0.010;
  double drop_height_m = 0.05;
  /// Targets and the tolerance each residual is weighed with.
  double repose_target_rad = 0.0;     // 0: material.repose_angle_rad
  double draw_down_target_rad = 0.0;  // 0: material.drawdown_angle_rad
  double restitution_target = 0.0;    // 0: the DEM material's restitution
  double repose_tolerance_rad = 3.0 * 3.14159265358979323846 / 180.0;
  double draw_down_tolerance_rad = 5.0 * 3.14159265358979323846 / 180.0;
  double restitution_tolerance = 0.01;
  HeapOptions heap;
  DrawDownOptions draw_down;
};

struct LabRun {
  std::vector<double> coded;  // per factor, -1, 0 or +1 (the chosen point: any)
  ContactKnobs knobs;
  std::uint64_t seed = 0;
  std::string role;  // "factorial", "centre", "verify"
  DropTestResult drop;
  HeapTestResult heap;
  DrawDownResult draw_down;
  /// CPU time of the run (s, user + system of the process that ran it).
  double cpu_s = 0.0;
  /// Read from the design's journal (calibration_journal.h) instead of run: no grains.
  bool resumed = false;
  double Value(Response r) const;
};

/// What one lab run is: its knobs, coded point, seed and role.
struct LabPlan {
  ContactKnobs knobs;
  std::vector<double> coded;
  std::uint64_t seed = 0;
  std::string role;
};

/// One lab run: the drop test, the heap and the draw-down test (as `options` asks) at `knobs`
/// with `base`'s law and material, the lab's time step (LabTimeStep).
LabRun RunLabTests(const DemConfig& base, const DesignOptions& options, const ContactKnobs& knobs,
                   std::vector<double> coded, std::uint64_t seed, std::string role);

}  // namespace sampleline::dem
