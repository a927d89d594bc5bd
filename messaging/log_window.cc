#include "messaging/log_window.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sampleline::messaging {

LogWindow::LogWindow(std::FILE* file, std::uint64_t file_bytes, std::string path,
                     std::size_t window_bytes)
    : file_(file),
      file_bytes_(file_bytes),
      path_(std::move(path)),
      window_(std::max<std::size_t>(window_bytes, 64)) {}

void LogWindow::Fetch(std::uint64_t offset, std::uint8_t* out, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got =
        ::pread(::fileno(file_), out + done, n - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      throw std::runtime_error("reading LCM log \"" + path_ + "\" at byte " +
                               std::to_string(offset + done) + " failed" +
                               (got < 0 ? std::string(": ") + std::strerror(errno)
                                        : std::string(": the file got shorter")));
    }
    done += static_cast<std::size_t>(got);
  }
  bytes_fetched_ += n;
}

void LogWindow::Fill(std::uint64_t offset) {
  const auto n =
      static_cast<std::size_t>(std::min<std::uint64_t>(window_.size(), file_bytes_ - offset));
  window_offset_ = offset;
  window_size_ = 0;  // stays empty if the fetch throws
  Fetch(offset, window_.data(), n);
  window_size_ = n;
}

bool LogWindow::Read(std::uint64_t offset, std::uint8_t* out, std::size_t n) {
  if (offset > file_bytes_ || n > file_bytes_ - offset) return false;
  if (n == 0) return true;
  if (n > window_.size()) {
    Fetch(offset, out, n);  // a large record: once, around the window
    return true;
  }
  if (offset < window_offset_ || offset + n > window_end()) Fill(offset);
  std::memcpy(out, window_.data() + (offset - window_offset_), n);
  return true;
}

std::uint64_t LogWindow::Find(std::uint64_t from, std::span<const std::uint8_t> pattern) {
  const std::size_t m = pattern.size();
  while (from < file_bytes_ && m <= file_bytes_ - from) {
    if (from < window_offset_ || from + m > window_end()) Fill(from);
    const auto begin = window_.begin() + static_cast<std::ptrdiff_t>(from - window_offset_);
    const auto end = window_.begin() + static_cast<std::ptrdiff_t>(window_size_);
    const auto it = std::search(begin, end, pattern.begin(), pattern.end());
    if (it != end) return window_offset_ + static_cast<std::uint64_t>(it - window_.begin());
    if (window_end() >= file_bytes_) break;
    // A pattern may straddle the window's end: the next window starts m - 1 bytes back.
    from = window_end() - (m - 1);
    Fill(from);
  }
  return file_bytes_;
}

}  // namespace sampleline::messaging
