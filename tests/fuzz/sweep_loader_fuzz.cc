// Fuzz target: the sweep loader (sweep and study files, with includes) and the budget of
// every point (docs/reliability.md).
//
// LoadSweeps reads files, so each input is written to <scratch>/study/input.yaml beside
// copies of the shipped scenarios and study files: `base: ../cds_original.yaml` and
// `include: [aperture.yaml]` resolve as in the repository, and an input may include
// itself. Contract: LoadSweeps and CheckSweepBudget return or throw ScenarioError; any
// other exception, a crash, a sanitizer report, a hang or unbounded memory is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenarios/scenario.h"
#include "twin/run_budget.h"

namespace {

namespace fs = std::filesystem;

const fs::path& Input() {
  static const fs::path input = [] {
    const fs::path dir =
        fs::temp_directory_path() / ("sampleline_sweep_fuzz_" + std::to_string(::getpid()));
    const fs::path scenarios = fs::path(SAMPLELINE_SOURCE_DIR) / "scenarios";
    fs::create_directories(dir / "study");
    for (const auto& entry : fs::directory_iterator(scenarios)) {
      if (entry.path().extension() == ".yaml")
        fs::copy_file(entry.path(), dir / entry.path().filename(),
                      fs::copy_options::overwrite_existing);
    }
    for (const auto& entry : fs::directory_iterator(scenarios / "study")) {
      fs::copy_file(entry.path(), dir / "study" / entry.path().filename(),
                    fs::copy_options::overwrite_existing);
    }
    // Removed at exit (libFuzzer leaves through exit() on its normal paths).
    static const fs::path cleanup = dir;
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(cleanup, ec);
    });
    return dir / "study" / "input.yaml";
  }();
  return input;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& input = Input();
  {
    std::ofstream out(input, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const auto specs = sampleline::scenarios::LoadSweeps(input);
    for (const auto& spec : specs) {
      sampleline::twin::CheckSweepBudget(spec, sampleline::twin::RunCaps{});
    }
  } catch (const sampleline::scenarios::ScenarioError&) {
    // Rejected or refused with a located error.
  }
  return 0;
}
