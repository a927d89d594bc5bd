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

void WriteObjectStreaming(std::ostream& out, const nlohmann::json& object,
                          const std::string& streamed_key, std::size_t count,
                          const std::function<void(std::ostream&, std::size_t, int)>& element,
                          int depth) {
  // dump(1): "{", then each member on its own line at depth + 1, "}" at depth.
  const std::string inner(static_cast<std::size_t>(depth) + 1, ' ');
  out << "{\n";
  bool first = true;
  for (const auto& [key, value] : object.items()) {
    if (!first) out << ",\n";
    first = false;
    out << inner << nlohmann::json(key).dump() << ": ";
    if (key != streamed_key) {
      WriteJsonAt(out, value, depth + 1);
      continue;
    }
    if (count == 0) {
      out << "[]";
      continue;
    }
    const std::string element_pad(static_cast<std::size_t>(depth) + 2, ' ');
    out << "[\n";
    for (std::size_t i = 0; i < count; ++i) {
      if (i > 0) out << ",\n";
      out << element_pad;
      element(out, i, depth + 2);
    }
    out << "\n" << inner << "]";
  }
  out << "\n" << std::string(static_cast<std::size_t>(depth), ' ') << "}";
}

void WriteCompactObjectStreaming(std::ostream& out, const nlohmann::json& object,
                                 const std::string& streamed_key, std::size_t count,
                                 const std::function<void(std::ostream&, std::size_t)>& element,
                                 const std::function<std::string(std::string)>& filter) {
  auto put = [&](std::string text) { out << (filter ? filter(std::move(text)) : text); };
  out << "{";
  bool first = true;
  for (const auto& [key, value] : object.items()) {
    if (!first) out << ",";
    first = false;
    put(nlohmann::json(key).dump() + ":");
    if (key != streamed_key) {
      put(value.dump());
      continue;
    }
    out << "[";
    for (std::size_t i = 0; i < count; ++i) {
      if (i > 0) out << ",";
      element(out, i);
    }
    out << "]";
  }
  out << "}";
}

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::Commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("failed writing " + tmp_.string());
  out_.close();
  std::filesystem::rename(tmp_, path_);
  committed_ = true;
}

}  // namespace sampleline::twin
