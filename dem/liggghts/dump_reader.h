#pragma once

// Reader of the LIGGGHTS dump the pass script asks for (`dump custom ... f_pid type x y z vx
// vy vz`, one frame per slice). The file comes from another program: every count, id, type
// and number is checked, and a damaged or truncated file is an error naming the file and
// line, never a crash or an unbounded allocation.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

namespace sampleline::dem::liggghts {

struct DumpAtom {
  std::int64_t pid = 0;  // our particle id (the dump's f_pid), in [1, max_pid]
  int type = 0;          // in [1, max_type]
  double x[3] = {0, 0, 0};
  double v[3] = {0, 0, 0};
};

struct DumpFrame {
  std::int64_t timestep = 0;
  std::vector<DumpAtom> atoms;
};

struct DumpLimits {
  std::int64_t max_atoms = 0;  // a frame with more atoms is refused
  std::int64_t max_pid = 0;
  int max_type = 0;
};

/// Calls `on_frame` for each frame in file order. Timesteps must not decrease.
/// @throws std::runtime_error naming the file and line on anything malformed.
void ReadDump(const std::filesystem::path& file, const DumpLimits& limits,
              const std::function<void(const DumpFrame&)>& on_frame);

}  // namespace sampleline::dem::liggghts
