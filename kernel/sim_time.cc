#include "kernel/sim_time.h"

#include <cstdio>
#include <cstdlib>

namespace sampleline::kernel {

std::string ToString(SimTime t) {
  const std::int64_t us = t.micros();
  const char* sign = us < 0 ? "-" : "";
  // Written via unsigned magnitude so that INT64_MIN does not overflow.
  const std::uint64_t mag =
      us < 0 ? 0 - static_cast<std::uint64_t>(us) : static_cast<std::uint64_t>(us);
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%s%llu.%06llu s", sign,
                static_cast<unsigned long long>(mag / 1'000'000),
                static_cast<unsigned long long>(mag % 1'000'000));
  return buffer;
}

}  // namespace sampleline::kernel
