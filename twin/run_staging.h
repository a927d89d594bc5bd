#pragma once

// A run's files are written beside its folder's earlier results, not over them
// (docs/outputs.md, "A failed run leaves the earlier results"): into DIR/.partial.<pid>/
// while it runs, moved into DIR once all are written, results.json last (its presence marks
// a complete run). A run that fails before that, a full disk for one, leaves DIR as it was.
// The caller holds DIR's lock (output_lock.h), so any other .partial.* folder is what a
// killed run left, and is removed.

#include <filesystem>

namespace sampleline::twin {

class StagedRunFolder {
 public:
  /// Makes `dir`/.partial.<pid>/ after removing earlier runs' leftovers.
  /// @throws std::system_error when it cannot.
  explicit StagedRunFolder(std::filesystem::path dir);
  ~StagedRunFolder();  // removes the staging folder (after Commit, what is left in it)
  StagedRunFolder(const StagedRunFolder&) = delete;
  StagedRunFolder& operator=(const StagedRunFolder&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  /// Moves every file and folder of the staging folder but the hidden ones (temporaries)
  /// into the folder, replacing those of the same name: DIR/results.json is removed first
  /// and moved in last, so that no moment shows a complete run with another run's files.
  void Commit();

 private:
  std::filesystem::path dir_, staging_;
};

}  // namespace sampleline::twin
