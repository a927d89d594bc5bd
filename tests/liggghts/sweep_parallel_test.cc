// Sweeps in parallel (twin/sweep_shards.h): threads, processes (--jobs with a particle
// engine) and MPI ranks (mpirun -np 2) must give a sweep's results byte for byte as one
// process does (runs are deterministic; only wall times differ, and those live in
// timing.json and in the replicates' wall_s).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/twin/cli_util.h"

namespace sampleline::testing {
namespace {

namespace fs = std::filesystem;
// The shipped plant fails the 0.6 m/s speed rule at every point (issue 30), and a sweep's
// status is its points' verdict (issue 27 item 4): these sweeps exit 1, under mpirun too
// (rank 0 gathers and exits 1; mpirun exits with it).
constexpr int kSweepFails = 1;

void WriteSweep(const fs::path& dir, const std::string& model, const std::string& values,
                int replicates) {
  fs::copy_file(Repo() / "scenarios/cds_original.yaml", dir / "base.yaml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "sweep.yaml")
      << "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\n"
      << "values: " << values << "\nreplicates: " << replicates << "\nseed: 7\n"
      << "cycles: 1\npass_model: " << model << "\n";
}

// Every file of a sweep's output that does not carry a wall time (or, the folder's lock,
// the pid of the run that held it: docs/outputs.md).
void ExpectSameResults(const fs::path& a, const fs::path& b) {
  std::size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    if (rel.filename() == "timing.json" || rel.filename() == "results.json" ||
        rel.filename() == ".sampleline.lock")
      continue;
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_EQ(Slurp(e.path()), Slurp(b / rel)) << rel;
    ++compared;
  }
  EXPECT_GE(compared, 5u);  // sweep.json, sweep.csv, report.html and the points' files
  // Nothing else beside them (no leftover marks or job logs).
  std::size_t in_b = 0;
  for (const auto& e : fs::recursive_directory_iterator(b)) in_b += e.is_regular_file();
  std::size_t in_a = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) in_a += e.is_regular_file();
  EXPECT_EQ(in_a, in_b);
}

// The sweep in `dir` with --jobs 1 into one/ and --jobs 2 into two/.
void RunOneAndTwoJobs(const fs::path& dir) {
  for (const char* jobs : {"1", "2"}) {
    const std::string out = std::string(jobs) == "1" ? "one" : "two";
    const Outcome o = RunProgram("sweep sweep.yaml --out " + out + " --jobs " + jobs, dir);
    ASSERT_EQ(o.status, kSweepFails) << o.err;
  }
}

TEST(SweepParallel, JobsAndMpiRanksGiveTheSameResultsAsOneProcess) {
  const fs::path dir = TempDir("sweep_parallel");
  WriteSweep(dir, "geometric", "[30, 42, 54, 60]", 2);
  RunOneAndTwoJobs(dir);
  // As a user starts it: mpirun as root needs its two variables (docs/platform-notes.md);
  // --oversubscribe: the CI machine may have fewer free cores than ranks.
  const Outcome mpi = RunProgram(
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 --oversubscribe '" +
          Bin() + "' sweep sweep.yaml --out mpi",
      dir, "env");
  ASSERT_EQ(mpi.status, kSweepFails) << mpi.err << mpi.out;
  ExpectSameResults(dir / "one/s", dir / "two/s");
  ExpectSameResults(dir / "one/s", dir / "mpi/s");
}

// The particle stage: --jobs 2 runs two processes (Bullet's globals are per process).
TEST(SweepParallel, ParticleStagePointsRunAsProcesses) {
  const fs::path dir = TempDir("sweep_processes");
  WriteSweep(dir, "dem", "[45, 60]", 1);
  RunOneAndTwoJobs(dir);
  ExpectSameResults(dir / "one/s", dir / "two/s");
  // Resumable the same way: a second run takes every point from disk.
  const Outcome again = RunProgram("sweep sweep.yaml --out two --jobs 2", dir);
  ASSERT_EQ(again.status, kSweepFails) << again.err;
  EXPECT_NE(again.out.find("2 resumed"), std::string::npos) << again.out;
  ExpectSameResults(dir / "one/s", dir / "two/s");
}

}  // namespace
}  // namespace sampleline::testing
