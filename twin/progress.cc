#include "twin/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sampleline::twin {

std::string FormatDuration(double seconds) {
  char text[48];
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) {
    std::snprintf(text, sizeof text, "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  }
  return text;
}

Progress::Progress(int total, bool enabled)
    : total_(total),
      enabled_(enabled && isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { Finish(); }

double Progress::Eta(int done, int total, double elapsed_s) {
  if (done <= 0) return -1.0;
  return elapsed_s / done * std::max(0, total - done);
}

void Progress::Step(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  Print(what);
}

void Progress::Note(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  Print(what);
}

void Progress::Print(const std::string& what) {
  if (!enabled_) return;
  constexpr int kWidth = 24;
  const int filled = total_ > 0 ? std::min(done_, total_) * kWidth / total_ : kWidth;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = Eta(done_, total_, elapsed);
  const std::string tail = done_ >= total_ ? ", took " + FormatDuration(elapsed)
                           : eta >= 0.0    ? ", ETA " + FormatDuration(eta)
                                           : "";
  // \r and "erase to end of line" rewrite the line in place.
  std::fprintf(stderr, "\r[%s%s] %d/%d %s%s\033[K",
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done_, total_,
               what.c_str(), tail.c_str());
  std::fflush(stderr);
  printed_ = true;
}

void Progress::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (enabled_ && printed_) std::fputc('\n', stderr);
  printed_ = false;
}

}  // namespace sampleline::twin
