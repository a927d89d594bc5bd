#pragma once

// The virtual lab's poured heap (calibration.h RunHeapTest) in the reference engine (issue 31
// item 3): the same particles (the material's classes and density, the same class sequence
// for the seed), the same inlet and floor as the Bullet lab, with LIGGGHTS 3.8 and the
// study's parameters as published, mapped by dem/liggghts/contact_mapping.h (no knobs), its
// angle read by the same estimator (heap_surface.h, HeapSurfaceOptionsFor).
//
// The script, written by LiggghtsHeapScript and run through dem/liggghts/launcher.h:
//   1. a belt floor (the plane z = 0, a LIGGGHTS primitive wall of the wall type, made of
//      the belt: mu 0.7; the Bullet lab's is a 1 m belt box);
//   2. one particle every pour interval (whole steps), moving down at 0.3 m/s as
//      PourParticle's, from the inlet: a disk 1.5 top sizes across, 3 top sizes above the
//      heap's resting top. LIGGGHTS computes that top itself (the highest centre of the
//      particles slower than 5 cm/s, RestingTop's rule) at the end of each interval, and the
//      create_atoms line reads it (`${zin}`; the inlet rises with the top and never comes
//      down, see the script); the point in the disk is drawn here, from the
//      Bullet lab's candidate stream (InletCandidates), the first that keeps clear of the
//      particles poured in the last 0.2 s, each where its fall from the inlet puts it then
//      (the only ones that can be near an inlet 3 top sizes above the heap);
//   3. after the last particle, stepping until no particle is faster than the rest speed
//      (checked every 2.5 ms) or the settle time is over; the end state is dumped.
// What differs from the Bullet lab: the inlet checks the recent pours by their free fall, not
// the particles themselves (a grain bouncing back up to the inlet is not seen), and the top
// is read once per pour interval (the Bullet lab: every 50 steps of 0.4 ms, 20 ms).

#include <cstdint>
#include <filesystem>
#include <string>

#include "dem/dem_config.h"
#include "dem/lab/calibration.h"
#include "dem/liggghts/contact_mapping.h"
#include "plant_models/config.h"

namespace sampleline::dem {

struct LiggghtsHeapOptions {
  HeapOptions heap;
  liggghts::ContactOptions contact;
  /// 0: liggghts::DefaultTimeStep for the material's classes.
  double time_step_s = 0.0;
  /// Where the script, the dump and the log are written; empty: a fresh folder under the
  /// system's temporary directory, removed after a run that succeeded.
  std::string work_dir;
  double max_wall_s = 4.0 * 3600.0;
};

struct LiggghtsHeapScriptResult {
  std::string text;
  int pours = 0;        // particles the script creates
  int waits = 0;        // pour intervals a particle waited for room at the inlet
  double pour_s = 0.0;  // when the last one enters
  double time_step_s = 0.0;
};

/// The script's text (step 1-3 above); the end state goes to `dump_file`, and the script's
/// last line prints liggghts::kEndMarker to `end_file`.
LiggghtsHeapScriptResult LiggghtsHeapScript(const DemConfig& config,
                                            const plant::MaterialConfig& material, int count,
                                            std::uint64_t seed, const LiggghtsHeapOptions& options,
                                            const std::string& dump_file,
                                            const std::string& end_file);

struct LiggghtsHeapResult {
  HeapTestResult heap;  // grains, surface and angle as the Bullet lab reports them
  int waits = 0;
  double cpu_s = 0.0;  // the LIGGGHTS process's (children's rusage)
  std::filesystem::path dir;
};

/// Writes and runs the script (one rank), reads the end state and measures the heap.
/// @throws std::runtime_error when LIGGGHTS fails (its log kept) or the dump is short.
LiggghtsHeapResult RunLiggghtsHeapTest(const DemConfig& config,
                                       const plant::MaterialConfig& material, int count,
                                       std::uint64_t seed, const LiggghtsHeapOptions& options = {});

}  // namespace sampleline::dem
