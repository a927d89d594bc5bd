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
#include "dem/lab/box_flow.h"
#include "dem/lab/calibration.h"
#include "dem/lab/draw_down.h"
#include "dem/lab/incline.h"
#include "plant_models/config.h"

namespace sampleline::dem {

/// A knob of ContactKnobs varied by the design, at two levels.
struct DesignFactor {
  std::string name;  // "rolling_scale", "restitution_scale", "friction_scale", ...
  double low = 0.0;
  double high = 0.0;
};

/// The lab's responses: the study's three lab tests (heap, central flow, box flow), the drop
/// test and the single-particle incline test on the sampler's steel (incline.h).
enum class Response { kReposeAngle, kDrawDownAngle, kRestitution, kSlumpAngle, kRestAngle };
constexpr int kResponseCount = 5;
std::string ResponseName(Response r);
std::string ResponseUnit(Response r);

struct DesignOptions {
  plant::MaterialConfig material;  // the plant's size distribution and densities
  /// The study's three factors (docs/physics.md): sliding friction, rolling friction, adhesion,
  /// each around the study's own value (scale 1) (docs/calibration.md, "The design of
  /// issue 31").
  std::vector<DesignFactor> factors = {
      {"rolling_scale", 0.4, 1.0}, {"friction_scale", 0.75, 1.25}, {"adhesion_scale", 0.5, 2.0}};
  int heap_particles = 2000;
  int draw_down_particles = 0;  // 0: none
  int box_flow_particles = 0;   // 0: none
  int replicates = 1;           // seeds per factorial corner (the study: one)
  int centre_points = 2;        // seeds at the centre (pure error, curvature)
  int verify_seeds = 3;         // seeds at the chosen knobs (0: chosen, not verified yet)
  int jobs = 1;                 // lab runs at a time, each in its own process (calibration_jobs.h)
  /// The program's version (twin/version.h), written with every run into the journal.
  std::string program_version;
  std::uint64_t seed = 29;
  /// The lab tests' time step (s); 0: the law's (LabTimeStep). A convergence study's knob,
  /// as the solver iterations are (docs/calibration.md).
  double lab_time_step_s = 0.0;
  double drop_diameter_m = 0.010;
  double drop_height_m = 0.05;
  /// Targets and the tolerance each residual is weighed with.
  double repose_target_rad = 0.0;     // 0: material.repose_angle_rad
  double draw_down_target_rad = 0.0;  // 0: material.drawdown_angle_rad
  double restitution_target = 0.0;    // 0: the DEM material's restitution
  double repose_tolerance_rad = 3.0 * 3.14159265358979323846 / 180.0;
  double draw_down_tolerance_rad = 5.0 * 3.14159265358979323846 / 180.0;
  double restitution_tolerance = 0.01;
  /// The rest angle's target is the study's closed form on the sampler's steel (41.6 deg,
  /// incline.h StudyRestAngleRad); the slump angle has no target (the study gives no lab
  /// figure): it is shown beside the internal friction angle (59 deg).
  double rest_angle_tolerance_rad = 5.0 * 3.14159265358979323846 / 180.0;
  HeapOptions heap;
  DrawDownOptions draw_down;
  BoxFlowOptions box_flow;
  InclineOptions incline;  // the fines on the sampler's steel
};

struct LabRun {
  std::vector<double> coded;  // per factor, -1, 0 or +1 (the chosen point: any)
  ContactKnobs knobs;
  std::uint64_t seed = 0;
  std::string role;  // "factorial", "centre", "verify"
  DropTestResult drop;
  InclineTestResult incline;
  HeapTestResult heap;
  DrawDownResult draw_down;
  BoxFlowResult box_flow;
  /// CPU time of the run (s, user + system of the process that ran it), the machine's load
  /// (1-minute average) when it ended, and the program that made it (DesignOptions).
  double cpu_s = 0.0;
  double load_1min = 0.0;
  std::string program_version;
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

/// The configuration a lab test runs with: `base` with `knobs` at the lab's time step (the
/// options' lab_time_step_s, never longer than the law resolves, or LabTimeStep).
DemConfig LabConfigFor(const DemConfig& base, const DesignOptions& options,
                       const ContactKnobs& knobs);

/// One lab run: the drop test, the incline test, the heap, the draw-down and the box-flow
/// test (as `options` asks) at `knobs`
/// with `base`'s law and material, the lab's time step (LabTimeStep).
LabRun RunLabTests(const DemConfig& base, const DesignOptions& options, const ContactKnobs& knobs,
                   std::vector<double> coded, std::uint64_t seed, std::string role);

}  // namespace sampleline::dem
