#include "twin/run_staging.h"

#include <unistd.h>

#include <string>
#include <system_error>
#include <vector>

namespace sampleline::twin {
namespace {

constexpr const char* kPrefix = ".partial.";

// Moves `from` onto `to`, a folder by replacing the one there. @throws std::system_error.
void MoveInto(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (std::filesystem::is_directory(to) && !std::filesystem::is_symlink(to))
    std::filesystem::remove_all(to);
  std::filesystem::rename(from, to);
}

}  // namespace

StagedRunFolder::StagedRunFolder(std::filesystem::path dir)
    : dir_(std::move(dir)), staging_(dir_ / (kPrefix + std::to_string(getpid()))) {
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    if (entry.path().filename().string().rfind(kPrefix, 0) == 0)
      std::filesystem::remove_all(entry.path());
  }
  std::filesystem::create_directory(staging_);
}

StagedRunFolder::~StagedRunFolder() {
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

void StagedRunFolder::Commit() {
  std::vector<std::filesystem::path> entries;
  for (const auto& entry : std::filesystem::directory_iterator(staging_)) {
    const std::string name = entry.path().filename().string();
    if (name[0] != '.' && name != "results.json") entries.push_back(entry.path());
  }
  std::filesystem::remove(dir_ / "results.json");
  for (const auto& from : entries) MoveInto(from, dir_ / from.filename());
  MoveInto(staging_ / "results.json", dir_ / "results.json");
}

}  // namespace sampleline::twin
