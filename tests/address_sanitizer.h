#pragma once

// Whether this test binary is built with AddressSanitizer (scripts/test.sh's sanitize stage).
// There the resident set holds ASan's quarantine of freed blocks (256 MB by default) and its
// shadow memory, so a process's RSS says nothing about what the program itself keeps: tests
// that bound memory by RSS report it and skip that one bound.

namespace sampleline::build_info {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace sampleline::build_info
