#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace sampleline::kernel {

/// The engine every component draws from. 64-bit Mersenne Twister: its output sequence is
/// fixed by the C++ standard, so a seed gives the same numbers on every conforming library.
/// (Distributions such as std::normal_distribution are library-specific: bit-identical
/// results are promised for the same build, as docs/architecture.md says.)
using RandomEngine = std::mt19937_64;

/// Derives one independent random stream per component from a single scenario seed.
///
/// A component's stream depends only on (scenario seed, component name), never on the
/// order in which components ask for their streams, so adding a station does not change
/// the numbers another station draws.
class RandomStreams {
 public:
  explicit RandomStreams(std::uint64_t seed) : seed_(seed) {}

  std::uint64_t seed() const { return seed_; }

  /// A fresh engine for `component` (for example "feeder.1" or "dem.stream").
  RandomEngine Stream(std::string_view component) const;

  /// The 64-bit seed of `component`'s stream (SplitMix64 of seed and an FNV-1a name hash).
  std::uint64_t StreamSeed(std::string_view component) const;

  /// Seed of replicate `index` derived from a base seed (replicates differ only in seed).
  static std::uint64_t ReplicateSeed(std::uint64_t base_seed, int index);

 private:
  std::uint64_t seed_;
};

}  // namespace sampleline::kernel
