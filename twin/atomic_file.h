#pragma once

// Files written through a temporary and renamed into place: a killed run never leaves a
// half-written file that a resumed sweep would take as finished.

#include <filesystem>
#include <fstream>
#include <string>

namespace sampleline::twin {

/// A file written through `path`.tmp, renamed into place when committed.
class AtomicFile {
 public:
  /// @throws std::runtime_error when the temporary cannot be created.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ostream& stream() { return out_; }
  /// Flushes and renames into place. @throws std::runtime_error on a write failure.
  void Commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `text` to `path` atomically (an AtomicFile of one piece).
/// @throws std::runtime_error on a write failure.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace sampleline::twin
