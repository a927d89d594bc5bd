#include "kernel/random.h"

#include "kernel/fnv1a.h"

namespace sampleline::kernel {
namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a bijective mixer, so distinct inputs give
// distinct, well-scrambled seeds.
std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t RandomStreams::StreamSeed(std::string_view component) const {
  return SplitMix64(SplitMix64(seed_) ^ Fnv1a(component));
}

RandomEngine RandomStreams::Stream(std::string_view component) const {
  return RandomEngine(StreamSeed(component));
}

std::uint64_t RandomStreams::ReplicateSeed(std::uint64_t base_seed, int index) {
  return SplitMix64(base_seed + 0x632BE59BD9B4E019ULL * static_cast<std::uint64_t>(index + 1));
}

}  // namespace sampleline::kernel
