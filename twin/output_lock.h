#pragma once

// One writer per output folder (docs/outputs.md, "One writer per folder"): a run or sweep
// holds an advisory lock (flock) on DIR/.sampleline.lock for its whole life; a second one
// into the same folder refuses at once, naming the holder. The kernel drops the lock when
// the holder ends, however it ends (kill -9 included), so a stale lock cannot block a folder.

#include <filesystem>

namespace sampleline::twin {

class OutputFolderLock {
 public:
  /// Takes the lock of `dir` (which exists) and writes this process's pid into the lock file.
  /// @throws std::invalid_argument (exit 2) when another process holds it, naming its pid;
  /// std::system_error when the lock file cannot be made.
  explicit OutputFolderLock(const std::filesystem::path& dir);
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace sampleline::twin
