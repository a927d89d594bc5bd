#pragma once

// FNV-1a, 64 bits (Fowler, Noll, Vo): a hash of text that is stable across platforms and
// runs (std::hash is not). For names and fingerprints, not against an adversary.

#include <cstdint>
#include <string_view>

namespace sampleline::kernel {

inline std::uint64_t Fnv1a(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ULL;
  }
  return h;
}

}  // namespace sampleline::kernel
