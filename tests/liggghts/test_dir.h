#pragma once

// A fresh folder for one test's LIGGGHTS files. Its name carries the process id: test
// binaries of several checkouts run at once on a shared machine (and ctest -j runs them in
// parallel), and a fixed name let one run remove or overwrite another's files while LIGGGHTS
// wrote them: a pass then found another run's log without its end marker ("stopped before
// the end of its script") or a dump that was not its own.

#include <unistd.h>

#include <filesystem>
#include <string>

namespace sampleline::dem::testing {

inline std::filesystem::path FreshTestDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sampleline_liggghts_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sampleline::dem::testing
