#pragma once

// Who runs which point of a sweep (docs/sweeps.md, "In parallel"). Bullet keeps process-wide
// globals and LIGGGHTS runs as its own processes, so particle-engine points run in parallel
// as processes, never as threads:
//   - `sweep --jobs N` with the dem or liggghts pass model: N children of this program with
//     the same arguments, child r running the points k with k % N == r;
//   - `mpirun -np N sampleline sweep FILE`: rank r of N (Open MPI's OMPI_COMM_WORLD_RANK and
//     _SIZE) runs the same share; the ranks need no MPI library, they meet through files.
// Every point is written exactly as a one-process sweep writes it (its results.json last,
// atomically), so the one that gathers (the parent, or rank 0) reads them back as a resumed
// sweep does, and writes the sweep's tables from them: the same bytes whichever way it ran,
// and resumable the same way.

#include <filesystem>
#include <string>

#include "twin/interrupt.h"

namespace sampleline::twin {

struct Shard {
  int index = 0;
  int count = 1;
  bool mpi = false;   // a rank of mpirun (else a --jobs child, or alone)
  std::string token;  // one run of the whole sweep (its ranks or children share it)
  std::string sweep;  // a --jobs child runs this sweep of the file only
  bool Mine(std::size_t point) const { return static_cast<int>(point % count) == index; }
  bool child() const { return count > 1 && !mpi; }
};

/// From the environment: SAMPLELINE_SWEEP_SHARD (set for --jobs children) or Open MPI's.
/// @throws std::runtime_error on malformed values.
Shard ShardFromEnvironment();

/// Runs `jobs` children of this program with its own arguments for sweep `name`, their
/// output in `log_dir`/job_<r>.log, and waits for all. A signal that stops this process
/// (`stop`) is sent on to them: they keep what completed and end (not a failure).
/// @throws std::runtime_error naming the children that failed and the end of their logs.
void RunSweepChildren(const std::string& name, int jobs, const std::filesystem::path& log_dir,
                      const StopRequest* stop = nullptr);

/// MPI: this rank is done with its points of the sweep in `dir` (error: how it failed).
void MarkRankDone(const std::filesystem::path& dir, const Shard& shard, const std::string& error);

/// MPI rank 0: waits until every rank has marked the sweep in `dir`, then removes the
/// marks. @throws std::runtime_error if a rank failed.
void WaitForRanks(const std::filesystem::path& dir, const Shard& shard);

}  // namespace sampleline::twin
