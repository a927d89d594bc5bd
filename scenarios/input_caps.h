#pragma once

// Bounds on the work a scenario or sweep file can make the loader do.

#include <cstddef>

namespace sampleline::scenarios {

/// Caps on what a file may make the loader do (docs/scenarios.md, "Validation and caps").
inline constexpr std::size_t kMaxFileBytes = 1 << 20;  // 1 MiB per scenario or sweep file
inline constexpr int kMaxNesting = 32;                 // mappings/lists inside each other
inline constexpr std::size_t kMaxNodes = 100000;       // YAML nodes walked per file
inline constexpr int kMaxIncludeDepth = 4;             // study -> study -> ... -> sweep
inline constexpr int kMaxIncludedFiles = 64;           // files read through include: per load
inline constexpr std::size_t kMaxSweeps = 256;         // sweeps per study
inline constexpr std::size_t kMaxSweepValues = 1000;   // values per sweep

}  // namespace sampleline::scenarios
