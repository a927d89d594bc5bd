#pragma once

// Configuration of the LIGGGHTS reference engine (docs/dem.md, "LIGGGHTS"). The physics
// (materials, lips, stream, rest criterion) is the Bullet stage's DemConfig, so that both
// engines run the same pass; this adds what only the child process needs.

#include <string>

#include "dem/dem_config.h"

namespace sampleline::dem::liggghts {

struct LiggghtsConfig {
  /// The pass as the Bullet stage describes it: material, lip margin, injection
  /// height, settle time and rest criterion (rest_steps * time_step_s is the rest duration).
  DemConfig dem;
  /// MPI ranks of the LIGGGHTS process: 1 runs `liggghts` alone, more run it under
  /// `mpirun -np ranks`.
  int ranks = 1;
  /// Open MPI hostfile (several machines); empty: this machine only (`--oversubscribe`, so
  /// more ranks than cores still start).
  std::string hostfile;
  std::string liggghts_program = "liggghts";
  std::string mpirun_program = "mpirun";
  /// Where each pass's script, meshes, dump and log are written (one folder per pass);
  /// empty: a fresh folder under the system's temporary directory.
  std::string work_dir;
  /// Keep a pass's folder after it succeeded (a failed pass's folder is always kept).
  bool keep_files = false;
  /// LIGGGHTS time step (s); 0: the Hertz contact time of the stiffest pair at the
  /// reference impact speed over 20 steps (HertzMindlinContactLaw::MaxTimeStep).
  double time_step_s = 0.0;
  /// Particles enter, the cutter's speed is updated and the state is written this often
  /// (rounded to whole steps). Entry is exact (ballistic), so it only sets the cost of the
  /// run commands and the resolution of the classification (docs/dem.md).
  double slice_s = 1.0e-3;
  /// A pass whose LIGGGHTS process runs longer than this is killed and reported (s).
  double max_wall_s = 3600.0;
};

}  // namespace sampleline::dem::liggghts
