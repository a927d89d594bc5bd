#include "twin/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sampleline::twin {
namespace {

// What the holder wrote into the lock file ("pid 1234"), at most a line.
std::string Holder(int fd) {
  char text[64] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  std::string s(text, n > 0 ? static_cast<std::size_t>(n) : 0);
  const auto end = s.find('\n');
  if (end != std::string::npos) s.resize(end);
  return s.empty() ? "a process that has not written its pid yet" : s;
}

}  // namespace

OutputFolderLock::OutputFolderLock(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / ".sampleline.lock";
  // Close-on-exec: a child (a --jobs point, LIGGGHTS) must not inherit and outlive the lock.
  fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "creating " + file.string());
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = err == EWOULDBLOCK ? Holder(fd_) : "";
    close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw std::system_error(err, std::generic_category(), "locking " + file.string());
    throw std::invalid_argument(dir.string() + " is being written by another run (" + holder +
                                "); wait for it to end, or choose another folder with --out DIR");
  }
  const std::string text = "pid " + std::to_string(getpid()) + "\n";
  if (ftruncate(fd_, 0) != 0 ||
      pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    const int err = errno;
    close(fd_);
    throw std::system_error(err, std::generic_category(), "writing " + file.string());
  }
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock; the file stays (removing it would race)
}

}  // namespace sampleline::twin
