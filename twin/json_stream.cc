#include "twin/json_stream.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace sampleline::twin {

void WriteJsonAt(std::ostream& out, const nlohmann::json& value, int depth) {
  const std::string text = value.dump(1);
  const std::string pad(static_cast<std::size_t>(depth), ' ');
  std::size_t from = 0;
  for (std::size_t nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', from)) {
    out.write(text.data() + from, static_cast<std::streamsize>(nl + 1 - from));
    out << pad;
    from = nl + 1;
  }
  out.write(text.data() + from, static_cast<std::streamsize>(text.size() - from));
}

void WriteObjectWithMembers(std::ostream& out, const nlohmann::json& object,
                            const std::map<std::string, MemberWriter>& members, int depth) {
  // dump(1): "{", then each member on its own line at depth + 1, "}" at depth.
  const std::string inner(static_cast<std::size_t>(depth) + 1, ' ');
  out << "{\n";
  bool first = true;
  for (const auto& [key, value] : object.items()) {
    if (!first) out << ",\n";
    first = false;
    out << inner << nlohmann::json(key).dump() << ": ";
    const auto it = members.find(key);
    if (it == members.end()) {
      WriteJsonAt(out, value, depth + 1);
    } else {
      it->second(out, depth + 1);
    }
  }
  out << "\n" << std::string(static_cast<std::size_t>(depth), ' ') << "}";
}

void WriteObjectStreaming(std::ostream& out, const nlohmann::json& object,
                          const std::string& streamed_key, std::size_t count,
                          const std::function<void(std::ostream&, std::size_t, int)>& element,
                          int depth) {
  const MemberWriter array = [&](std::ostream& o, int member_depth) {
    if (count == 0) {
      o << "[]";
      return;
    }
    const std::string element_pad(static_cast<std::size_t>(member_depth) + 1, ' ');
    o << "[\n";
    for (std::size_t i = 0; i < count; ++i) {
      if (i > 0) o << ",\n";
      o << element_pad;
      element(o, i, member_depth + 1);
    }
    o << "\n" << std::string(static_cast<std::size_t>(member_depth), ' ') << "]";
  };
  WriteObjectWithMembers(out, object, {{streamed_key, array}}, depth);
}

void WriteCompactObjectWithMembers(
    std::ostream& out, const nlohmann::json& object,
    const std::map<std::string, std::function<void(std::ostream&)>>& members,
    const std::function<std::string(std::string)>& filter) {
  auto put = [&](std::string text) { out << (filter ? filter(std::move(text)) : text); };
  out << "{";
  bool first = true;
  for (const auto& [key, value] : object.items()) {
    if (!first) out << ",";
    first = false;
    put(nlohmann::json(key).dump() + ":");
    const auto it = members.find(key);
    if (it == members.end()) {
      put(value.dump());
    } else {
      it->second(out);
    }
  }
  out << "}";
}

void WriteCompactObjectStreaming(std::ostream& out, const nlohmann::json& object,
                                 const std::string& streamed_key, std::size_t count,
                                 const std::function<void(std::ostream&, std::size_t)>& element,
                                 const std::function<std::string(std::string)>& filter) {
  const std::function<void(std::ostream&)> array = [&](std::ostream& o) {
    o << "[";
    for (std::size_t i = 0; i < count; ++i) {
      if (i > 0) o << ",";
      element(o, i);
    }
    o << "]";
  };
  WriteCompactObjectWithMembers(out, object, {{streamed_key, array}}, filter);
}

std::string ScriptSafe(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3)
    text.replace(at, 2, "<\\/");
  return text;
}

}  // namespace sampleline::twin
