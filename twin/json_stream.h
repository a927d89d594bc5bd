#pragma once

// Writes a JSON document piece by piece, byte for byte as nlohmann::json::dump(1) would
// write it whole: results.json of a long run holds every cycle, and building it as one
// tree took ~65 kB of memory per cycle (docs/performance.md). Each piece is a tree of
// one cycle at most.

#include <cstddef>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace sampleline::twin {

/// Writes `value` as dump(1) does when it sits at nesting depth `depth`.
void WriteJsonAt(std::ostream& out, const nlohmann::json& value, int depth);

/// Writes the object `object` at depth `depth`, except that the member `streamed_key`
/// (present in `object`, any value: it fixes the member's place in key order) is an
/// array of `count` elements, element i written by `element(out, i, depth of element)`.
void WriteObjectStreaming(std::ostream& out, const nlohmann::json& object,
                          const std::string& streamed_key, std::size_t count,
                          const std::function<void(std::ostream&, std::size_t, int)>& element,
                          int depth);

/// Writes a member's whole value (`depth`: the member's nesting depth).
using MemberWriter = std::function<void(std::ostream&, int depth)>;

/// Writes the object `object` at depth `depth`, except that each member named in
/// `members` (present in `object`: it fixes the member's place in key order) is written
/// by its writer, e.g. copied from a file that already holds its bytes.
void WriteObjectWithMembers(std::ostream& out, const nlohmann::json& object,
                            const std::map<std::string, MemberWriter>& members, int depth);

/// The same, compact (as dump() writes): each listed member's writer writes its value.
void WriteCompactObjectWithMembers(
    std::ostream& out, const nlohmann::json& object,
    const std::map<std::string, std::function<void(std::ostream&)>>& members,
    const std::function<std::string(std::string)>& filter = {});

/// The same, compact (as dump() writes): no indentation, no spaces. Every piece of text
/// goes through `filter` (identity when empty), e.g. to escape it for a script tag.
void WriteCompactObjectStreaming(std::ostream& out, const nlohmann::json& object,
                                 const std::string& streamed_key, std::size_t count,
                                 const std::function<void(std::ostream&, std::size_t)>& element,
                                 const std::function<std::string(std::string)>& filter = {});

/// "</" inside a script tag would end it early: written "<\/" (JSON allows it). The filter
/// of the compact writers above when the JSON goes into the page's script.
std::string ScriptSafe(std::string text);

}  // namespace sampleline::twin
