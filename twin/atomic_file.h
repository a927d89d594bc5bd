#pragma once

// Files written through a temporary and renamed into place: a killed run never leaves a
// half-written file that a resumed sweep would take as finished.

#include <filesystem>
#include <fstream>
#include <string>

namespace sampleline::twin {

/// A file written through a temporary beside it (`path`.<pid>.<n>.tmp, unique to the
/// process and the file), renamed into place when committed.
class AtomicFile {
 public:
  /// @throws std::runtime_error when the temporary cannot be created.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ostream& stream() { return out_; }
  /// Flushes and renames into place. @throws std::system_error on a write failure with its
  /// errno (ENOSPC when the disk is full), std::runtime_error when none is known.
  void Commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Throws the failure to write `path`: a std::system_error of `error` (an errno), or a
/// std::runtime_error when it is 0 (not known).
[[noreturn]] void ThrowWriteFailure(const std::filesystem::path& path, int error);

/// Writes `text` to `path` atomically (an AtomicFile of one piece).
/// @throws std::runtime_error on a write failure.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace sampleline::twin
