#include "dem/liggghts/dump_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sampleline::dem::liggghts {
namespace {

class LineSource {
 public:
  explicit LineSource(const std::filesystem::path& file) : file_(file), in_(file) {
    if (!in_) throw std::runtime_error("liggghts dump " + file.string() + ": cannot open");
  }
  // False at the end of the file. Lines past kMaxLine characters are malformed.
  bool Next(std::string* line) {
    if (!std::getline(in_, *line)) return false;
    ++number_;
    if (line->size() > kMaxLine) Fail("line longer than " + std::to_string(kMaxLine));
    if (!line->empty() && line->back() == '\r') line->pop_back();
    return true;
  }
  std::string Require(const char* what) {
    std::string line;
    if (!Next(&line)) Fail(std::string("file ends where ") + what + " was expected");
    return line;
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error("liggghts dump " + file_.string() + ", line " +
                             std::to_string(number_) + ": " + what);
  }

 private:
  static constexpr std::size_t kMaxLine = 4096;
  std::filesystem::path file_;
  std::ifstream in_;
  std::int64_t number_ = 0;
};

// Whitespace-separated fields of a line, without allocation.
class Fields {
 public:
  explicit Fields(std::string_view s) : s_(s) {}
  bool Next(std::string_view* f) {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
    if (pos_ >= s_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < s_.size() && s_[pos_] != ' ' && s_[pos_] != '\t') ++pos_;
    *f = s_.substr(start, pos_ - start);
    return true;
  }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;
};

double ParseDouble(std::string_view f, const LineSource& src, const char* what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v)) {
    src.Fail(std::string("bad ") + what + " '" + std::string(f.substr(0, 40)) + "'");
  }
  return v;
}

std::int64_t ParseInteger(std::string_view f, const LineSource& src, const char* what,
                          std::int64_t lo, std::int64_t hi) {
  // LIGGGHTS writes f_pid as a floating-point number: accept "12", "12.0" and "1.2e1" but
  // only when the value is a whole number in range.
  const double v = ParseDouble(f, src, what);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    src.Fail(std::string(what) + " " + std::string(f.substr(0, 40)) +
             " is not a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<std::int64_t>(v);
}

}  // namespace

void ReadDump(const std::filesystem::path& file, const DumpLimits& limits,
              const std::function<void(const DumpFrame&)>& on_frame) {
  LineSource src(file);
  std::string line;
  DumpFrame frame;
  std::int64_t last_step = -1;
  while (src.Next(&line)) {
    if (line.empty()) continue;
    if (line != "ITEM: TIMESTEP")
      src.Fail("expected 'ITEM: TIMESTEP', got '" + line.substr(0, 40) + "'");
    frame.timestep = ParseInteger(src.Require("a timestep"), src, "timestep", 0, INT64_C(1) << 52);
    if (frame.timestep < last_step) src.Fail("timestep goes back");
    last_step = frame.timestep;
    if (src.Require("ITEM: NUMBER OF ATOMS") != "ITEM: NUMBER OF ATOMS") {
      src.Fail("expected 'ITEM: NUMBER OF ATOMS'");
    }
    const std::int64_t n =
        ParseInteger(src.Require("an atom count"), src, "atom count", 0, limits.max_atoms);
    if (src.Require("ITEM: BOX BOUNDS").rfind("ITEM: BOX BOUNDS", 0) != 0) {
      src.Fail("expected 'ITEM: BOX BOUNDS'");
    }
    for (int d = 0; d < 3; ++d) src.Require("box bounds");
    const std::string header = src.Require("ITEM: ATOMS");
    if (header.rfind("ITEM: ATOMS f_pid type x y z vx vy vz", 0) != 0) {
      src.Fail("expected the columns 'f_pid type x y z vx vy vz', got '" + header.substr(0, 60) +
               "'");
    }
    frame.atoms.clear();
    frame.atoms.reserve(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) {
      const std::string row = src.Require("an atom row");
      Fields fields(row);
      std::string_view f;
      DumpAtom a;
      if (!fields.Next(&f)) src.Fail("empty atom row");
      a.pid = ParseInteger(f, src, "particle id", 1, limits.max_pid);
      if (!fields.Next(&f)) src.Fail("atom row without a type");
      a.type = static_cast<int>(ParseInteger(f, src, "atom type", 1, limits.max_type));
      for (double* out : {&a.x[0], &a.x[1], &a.x[2], &a.v[0], &a.v[1], &a.v[2]}) {
        if (!fields.Next(&f)) src.Fail("atom row with fewer than 8 columns");
        *out = ParseDouble(f, src, "coordinate");
      }
      if (fields.Next(&f)) src.Fail("atom row with more than 8 columns");
      frame.atoms.push_back(a);
    }
    on_frame(frame);
  }
}

}  // namespace sampleline::dem::liggghts
