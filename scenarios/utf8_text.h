#pragma once

// A file's text as UTF-8 without control characters: where it first is not, and text made
// safe for a one-line message. Internal to scenarios/ (the reader checks a file's bytes with
// it before yaml-cpp sees them; every ScenarioError escapes its parts with it).

#include <cstddef>
#include <string>

namespace sampleline::scenarios::detail {

/// A control character: below 0x20, or DEL.
bool IsControl(unsigned char c);
/// First byte that is not valid UTF-8, or a control character other than tab and line
/// ends (those too unless `allow_line_breaks`); npos when the text is clean.
std::size_t FirstBadByte(const std::string& s, bool allow_line_breaks);
/// Message-safe text: control characters and invalid UTF-8 bytes as \n, \t, \xNN.
std::string Escape(const std::string& text);
/// Bytes of a value a message quotes; a longer one is cut (on a character boundary).
inline constexpr std::size_t kMaxExcerptBytes = 40;
/// Escape(text), cut after `max_bytes` with "...".
std::string Excerpt(const std::string& text, std::size_t max_bytes = kMaxExcerptBytes);

}  // namespace sampleline::scenarios::detail
