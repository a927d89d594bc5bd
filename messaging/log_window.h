#pragma once

// Positioned reads of a log through one window of it (issue 33). Records are read in file
// order and the resync after garbage searches forward, so with the window each byte of
// the file is fetched about once: a file of repeated sync words, each a fake record that
// sends the reader on to the next one, used to cost a 64 KiB read per fake sync (2.6 s
// per MB); through the window it costs its length.

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace sampleline::messaging {

class LogWindow {
 public:
  static constexpr std::size_t kDefaultWindowBytes = std::size_t{1} << 16;

  /// `file` (not owned) holds `file_bytes`; `path` names it in errors.
  LogWindow(std::FILE* file, std::uint64_t file_bytes, std::string path,
            std::size_t window_bytes = kDefaultWindowBytes);

  /// The `n` bytes at `offset` into `out`; false (nothing read) if the file is shorter.
  /// A read longer than the window goes straight to the file.
  /// @throws std::runtime_error on a read error of the disk.
  bool Read(std::uint64_t offset, std::uint8_t* out, std::size_t n);
  /// The offset of the first occurrence of `pattern` (1 to 16 bytes) at or after `from`,
  /// or the file's length if there is none.
  std::uint64_t Find(std::uint64_t from, std::span<const std::uint8_t> pattern);

  /// Bytes fetched from the file so far (every read of the disk, counted).
  std::uint64_t bytes_fetched() const { return bytes_fetched_; }

 private:
  /// Fetches the window starting at `offset` (as much of the window as the file has).
  void Fill(std::uint64_t offset);
  void Fetch(std::uint64_t offset, std::uint8_t* out, std::size_t n);
  std::uint64_t window_end() const { return window_offset_ + window_size_; }

  std::FILE* file_;
  std::uint64_t file_bytes_;
  std::string path_;
  std::vector<std::uint8_t> window_;
  std::uint64_t window_offset_ = 0;
  std::size_t window_size_ = 0;  // valid bytes of window_
  std::uint64_t bytes_fetched_ = 0;
};

}  // namespace sampleline::messaging
