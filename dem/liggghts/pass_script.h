#pragma once

// The LIGGGHTS input script of one cutter pass (docs/dem.md, "LIGGGHTS: one pass").
//
// The pass runs as a sequence of slices of `steps_per_slice` steps. Before slice k: the
// cutter's speed for the slice is set (its mean over the slice, so the meshes' pose matches
// the plant's motion samples at every slice boundary); the particles that enter during the
// slice are created at the slice's start where their free fall puts them then (so they
// reach the entry plane at their own times, exactly); then `run`. The dump writes every
// particle at every slice boundary. From slice `first_settle` on the script stops early
// once no particle above the lip bottom has moved faster than the rest speed (relative to
// the cutter) for `rest_slices` slices. The last line prints kEndMarker to the log and to
// `end_file`: LIGGGHTS' rank 0 writes and closes that file itself, whereas on several ranks
// its standard output reaches the log through mpirun's forwarding, which may not have
// written the last lines when the job ends (a 2-rank pass under load 20+ once ended with
// exit code 0 and no marker in its log).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/liggghts/contact_mapping.h"
#include "dem/liggghts/convex_mesh.h"

namespace sampleline::dem::liggghts {

inline constexpr const char* kEndMarker = "SAMPLELINE_PASS_END";

struct ScriptParticle {
  std::int64_t pid = 0;  // 1-based, written to the dump as f_pid
  int type = 0;          // ClassType(class index)
  double diameter_m = 0.0;
  Point3 x{};
  Point3 v{};
};

struct ScriptSlice {
  double cutter_rate = 0.0;  // rotary: rad/s about +z; linear: m/s along +x
  std::vector<ScriptParticle> enter;
};

struct PassScript {
  bool rotary = true;
  PairTable table;
  double density_kg_per_m3 = 0.0;
  double time_step_s = 0.0;
  int steps_per_slice = 1;
  std::array<double, 6> box{};          // xlo xhi ylo yhi zlo zhi (m)
  std::vector<std::string> mesh_files;  // relative to the pass folder
  std::vector<ScriptSlice> slices;
  int first_settle = 0;
  int rest_slices = 1;
  double rest_speed_m_per_s = 0.0;
  /// Particles below it have left the cutter (to the sample or the reject): the rest check
  /// looks above it (the lip bottom, or the chute's exit when lower).
  double rest_floor_z_m = 0.0;
  std::string dump_file = "pass.dump";
  std::string end_file = "pass.end";  // holds kEndMarker once the script has ended
};

/// The script text. @throws std::invalid_argument on an inconsistent description.
std::string PassScriptText(const PassScript& script);

}  // namespace sampleline::dem::liggghts
