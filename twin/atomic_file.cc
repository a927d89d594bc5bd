#include "twin/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace sampleline::twin {
namespace {

// `path`.<pid>.<n>.tmp: unique to this process and, within it, to this file, so two writers
// never write through one temporary (they used to share `path`.tmp).
std::filesystem::path TemporaryFor(const std::filesystem::path& path) {
  static std::atomic<unsigned> count{0};
  return path.string() + "." + std::to_string(getpid()) + "." + std::to_string(count++) + ".tmp";
}

}  // namespace

[[noreturn]] void ThrowWriteFailure(const std::filesystem::path& path, int error) {
  if (error == 0) throw std::runtime_error("failed writing " + path.string());
  throw std::system_error(error, std::generic_category(), "writing " + path.string());
}

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), tmp_(TemporaryFor(path_)) {
  errno = 0;
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) ThrowWriteFailure(tmp_, errno);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::Commit() {
  // A write through the buffer failed earlier: a bad stream makes no more system calls, so
  // errno is still that write's (ENOSPC: the disk is full).
  if (!out_) ThrowWriteFailure(tmp_, errno);
  errno = 0;
  out_.flush();
  if (!out_) ThrowWriteFailure(tmp_, errno);
  out_.close();
  std::filesystem::rename(tmp_, path_);
  committed_ = true;
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  AtomicFile file(path);
  file.stream() << text;
  file.Commit();
}

}  // namespace sampleline::twin
