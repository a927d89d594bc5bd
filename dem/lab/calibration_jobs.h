#pragma once

// The lab runs of a designed experiment in parallel worker processes (`calibrate --jobs N`).
// Bullet keeps its contact callbacks and thresholds in process-wide globals, so one particle
// stage runs per process (bullet_globals.h): each run is forked into a child that runs it and
// sends its results back through a pipe. The heap's surface is measured again in the parent
// from the settled particles (the same estimator, heap_surface.h), so the child sends only
// numbers and grains. Results are the same as in one process: each run depends only on its
// knobs and seed.

#include <functional>
#include <vector>

#include "dem/lab/calibration_lab_run.h"

namespace sampleline::dem {

/// Runs `plans` with at most `jobs` children at a time (jobs <= 1: in this process, in order);
/// returns the runs in the plans' order and calls `done` on each as it is collected (in order).
/// @throws std::runtime_error when a child cannot be started or fails.
std::vector<LabRun> RunLabs(const DemConfig& base, const DesignOptions& options,
                            const std::vector<LabPlan>& plans, int jobs,
                            const std::function<void(const LabRun&)>& done);

}  // namespace sampleline::dem
