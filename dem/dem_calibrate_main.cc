// Prints the virtual calibration report of the particle stage (docs/dem.md):
//   sampleline_dem_calibrate [heap_count] [rolling_scale] [restitution_scale] [heap_seed]
// With no arguments it uses the stage's defaults (the calibrated knobs).
//
// Exit status as the sampleline program: 0 done, 2 bad arguments (with what is allowed),
// 3 an internal error.

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>

#include "dem/calibration.h"

namespace {

constexpr const char* kUsage =
    "Usage: sampleline_dem_calibrate [HEAP_COUNT] [ROLLING_SCALE] [RESTITUTION_SCALE] [HEAP_SEED]\n"
    "\n"
    "Runs the particle stage's virtual calibration tests (heap repose angle, drop rebound,\n"
    "docs/dem.md) and prints the measured figures against their targets.\n"
    "\n"
    "  HEAP_COUNT         particles in the heap test, a whole number 10..100000 (default 400)\n"
    "  ROLLING_SCALE      factor on the rolling resistance, a number > 0 (default: calibrated)\n"
    "  RESTITUTION_SCALE  factor on the restitution, a number > 0 (default: calibrated)\n"
    "  HEAP_SEED          seed of the heap's particle placement, a whole number (default 29)\n"
    "\n"
    "Exit status: 0 done, 2 bad arguments, 3 internal error.\n";

// The whole argument must be the number: "12abc", "" and "1e3" for a count are errors.
template <typename T>
bool ParseWhole(std::string_view text, T* out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && end == text.data() + text.size();
}

bool ParsePositive(const char* text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text, &end);
  return end != text && *end == '\0' && *out > 0.0 && *out < 1e6;
}

int BadArgument(const char* name, const char* value, const char* allowed) {
  std::fprintf(stderr, "sampleline_dem_calibrate: %s: '%s' is not %s (see --help)\n", name, value,
               allowed);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  if (argc > 5) {
    std::fprintf(stderr, "sampleline_dem_calibrate: at most 4 arguments, got %d (see --help)\n",
                 argc - 1);
    return 2;
  }
  sampleline::dem::DemConfig config;
  int heap_count = 400;
  if (argc > 1 && (!ParseWhole(argv[1], &heap_count) || heap_count < 10 || heap_count > 100000))
    return BadArgument("HEAP_COUNT", argv[1], "a whole number from 10 to 100000");
  if (argc > 2 && !ParsePositive(argv[2], &config.knobs.rolling_scale))
    return BadArgument("ROLLING_SCALE", argv[2], "a number > 0");
  if (argc > 3 && !ParsePositive(argv[3], &config.knobs.restitution_scale))
    return BadArgument("RESTITUTION_SCALE", argv[3], "a number > 0");
  std::uint64_t seed = 29;
  if (argc > 4 && !ParseWhole(argv[4], &seed))
    return BadArgument("HEAP_SEED", argv[4], "a whole number >= 0");
  try {
    const auto report = sampleline::dem::Calibrate(config, heap_count, seed);
    std::fputs(report.Format().c_str(), stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sampleline_dem_calibrate: %s\n", e.what());
    return 3;
  }
}
