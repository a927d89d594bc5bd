#include "scenarios/reader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "scenarios/input_caps.h"
#include "scenarios/scenario_error.h"
#include "scenarios/utf8_text.h"

namespace sampleline::scenarios::detail {
Location Context::At(const YAML::Node& node) const {
  if (!has_lines || !node.IsDefined()) return {file, 0, 0};
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

void Context::Fail(const YAML::Node& node, const std::string& key, const std::string& value,
                   const std::string& problem, const std::string& allowed) const {
  const Location at = At(node);
  throw ScenarioError(at.file, at.line, at.column, key, value, problem, allowed);
}

std::string ReadFile(const std::filesystem::path& path) {
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(path, ec);
  if (!regular)
    throw ScenarioError(path.string(), 0, 0, "", "", "not a readable regular file", "a YAML file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxFileBytes)
    throw ScenarioError(path.string(), 0, 0, "", ec ? "" : std::to_string(size) + " bytes",
                        "the file is too large", "at most 1 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path.string(), 0, 0, "", "", "cannot open the file", "a YAML file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

namespace {

// Where a second document's first node is, if the text has one. Two documents at most are
// parsed: yaml-cpp's LoadAll can loop on some malformed input, adding empty documents
// without end (the sweep_loader fuzz target ran out of memory in 33 executions).
class SecondDocumentFinder : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> first_node;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Seen(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Seen(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Seen(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Seen(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Seen(mark);
  }
  void OnMapEnd() override {}

 private:
  void Seen(const YAML::Mark& mark) {
    if (!first_node) first_node = mark;
  }
};

std::optional<YAML::Mark> SecondDocument(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  SecondDocumentFinder first;
  if (!parser.HandleNextDocument(first)) return std::nullopt;
  SecondDocumentFinder next;
  if (!parser.HandleNextDocument(next)) return std::nullopt;
  return next.first_node ? next.first_node : std::optional<YAML::Mark>(YAML::Mark());
}

}  // namespace

YAML::Node ParseYaml(const std::string& text, const Context& ctx) {
  if (const std::size_t bad = FirstBadByte(text, /*allow_line_breaks=*/true);
      bad != std::string::npos) {
    int line = 1, column = 1;
    for (std::size_t i = 0; i < bad; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    char byte[8];
    std::snprintf(byte, sizeof byte, "\\x%02x", static_cast<unsigned char>(text[bad]));
    throw ScenarioError(ctx.file, ctx.has_lines ? line : 0, ctx.has_lines ? column : 0, "", byte,
                        IsControl(static_cast<unsigned char>(text[bad]))
                            ? "control character in the text"
                            : "the text is not valid UTF-8",
                        "UTF-8 text without control characters");
  }
  YAML::Node root;
  std::optional<YAML::Mark> second;
  try {
    root = YAML::Load(text);
    second = SecondDocument(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(ctx.file, ctx.has_lines ? e.mark.line + 1 : 0,
                        ctx.has_lines ? e.mark.column + 1 : 0, "", "",
                        "YAML syntax error: " + e.msg, "valid YAML");
  }
  // yaml-cpp's Load reads the first document only: the rest was silently ignored.
  if (second) {
    throw ScenarioError(
        ctx.file, ctx.has_lines ? second->line + 1 : 0, ctx.has_lines ? second->column + 1 : 0, "",
        "", "a second YAML document (after a '---' line)", "one YAML document per file");
  }
  if (root && !root.IsNull()) CheckTree(ctx, root, "");
  return root;
}

void FailNotAMapping(const Context& ctx, const YAML::Node& root, const std::string& what) {
  // Any readable file can be named as a base or an include (notes, a key file): it is not
  // echoed, only its kind and its first few bytes, escaped.
  constexpr std::size_t kExcerptBytes = 12;
  const std::string kind = root.IsSequence()
                               ? std::string("a YAML list")
                               : "text of " + std::to_string(root.Scalar().size()) + " bytes";
  ctx.Fail(root, "", root.IsScalar() ? Excerpt(root.Scalar(), kExcerptBytes) : Scalar(root),
           "not " + what + ": the file is " + kind + ", not a mapping of keys",
           "a mapping with at least 'name'");
}

namespace {

void CheckTreeAt(const Context& ctx, const YAML::Node& node, const std::string& path, int depth,
                 std::size_t& count) {
  if (++count > kMaxNodes)
    ctx.Fail(node, path, "", "too many YAML nodes (anchors and aliases count each use)",
             "at most " + std::to_string(kMaxNodes));
  if (depth > kMaxNesting)
    ctx.Fail(node, path, "", "nested too deep",
             "at most " + std::to_string(kMaxNesting) + " levels of lists and mappings");
  const auto child = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (FirstBadByte(s, /*allow_line_breaks=*/true) != std::string::npos)
      ctx.Fail(node, path, Escape(s), "control character or invalid UTF-8 in the value",
               "UTF-8 text without control characters");
  } else if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        ctx.Fail(kv.first, path, Scalar(kv.first),
                 kv.first.IsNull() ? "empty key" : "complex keys are not allowed",
                 "a plain key name");
      }
      const std::string k = kv.first.Scalar();
      const std::string key = child(k);
      if (k.empty()) ctx.Fail(kv.first, key, "", "empty key", "a plain key name");
      const auto [it, inserted] = first_line.emplace(k, ctx.At(kv.first).line);
      if (!inserted)
        ctx.Fail(kv.first, key, Escape(k),
                 it->second > 0 ? "duplicate key (first at line " + std::to_string(it->second) + ")"
                                : "duplicate key",
                 "each key once per mapping");
      if (kv.second.IsNull()) ctx.Fail(kv.first, key, "<empty>", "has no value", "a value");
      CheckTreeAt(ctx, kv.first, key, depth + 1, count);
      CheckTreeAt(ctx, kv.second, key, depth + 1, count);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item = path + "[" + std::to_string(i) + "]";
      // An empty item has no position of its own: blame the list.
      if (node[i].IsNull()) ctx.Fail(node, item, "<empty>", "empty list item", "a value");
      CheckTreeAt(ctx, node[i], item, depth + 1, count);
    }
  }
}

}  // namespace

void CheckTree(const Context& ctx, const YAML::Node& node, const std::string& path) {
  std::size_t count = 0;
  CheckTreeAt(ctx, node, path, 0, count);
}

std::string Scalar(const YAML::Node& n) {
  if (!n.IsDefined()) return "<missing>";
  if (n.IsScalar()) return Excerpt(n.Scalar());
  if (n.IsSequence()) return "<list>";
  if (n.IsMap()) return "<map>";
  return "<empty>";
}

namespace {

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string Suggest(const std::string& word, const std::vector<std::string>& candidates) {
  if (word.size() > 200) return "";  // no quadratic work on a pasted blob
  std::string best;
  int best_d = std::numeric_limits<int>::max();
  for (const auto& c : candidates) {
    const int d = EditDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Only a close match is a useful suggestion (a third of the word may differ).
  if (best.empty() || best_d > std::max(2, static_cast<int>(word.size()) / 3)) return "";
  return best;
}

double ReadNumber(const Context& ctx, const YAML::Node& node, const std::string& key,
                  const std::string& allowed) {
  if (!node.IsScalar()) ctx.Fail(node, key, Scalar(node), "expected a number", allowed);
  const std::string& text = node.Scalar();
  // Plain decimal notation only: std::strtod alone would also take hex, "inf", "nan" and
  // leading blanks.
  static const std::regex kDecimal(R"([+-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  if (text.size() > 100 || !std::regex_match(text, kDecimal))
    ctx.Fail(node, key, Scalar(node), "expected a number", allowed);
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE) {
    ctx.Fail(node, key, text,
             std::fabs(v) < 1.0 ? "out of range (too close to 0 to represent)"
                                : "out of range (too large to represent)",
             allowed);
  }
  return v;
}

std::uint64_t ReadUnsigned(const Context& ctx, const YAML::Node& node, const std::string& key,
                           const std::string& allowed, std::uint64_t max) {
  if (!node.IsScalar()) ctx.Fail(node, key, Scalar(node), "expected a whole number", allowed);
  const std::string& text = node.Scalar();
  if (text.empty() || text.size() > 20 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    ctx.Fail(node, key, Scalar(node), "expected a whole number (decimal digits only)", allowed);
  }
  std::uint64_t v = 0;
  for (const char c : text) {
    const auto d = static_cast<std::uint64_t>(c - '0');
    if (v > (max - d) / 10) ctx.Fail(node, key, text, "out of range", allowed);
    v = v * 10 + d;
  }
  return v;
}

double ReadInRange(const Context& ctx, const YAML::Node& node, const std::string& key, double min,
                   double max, bool whole, const std::string& allowed) {
  if (whole) {
    const auto v = ReadUnsigned(ctx, node, key, allowed, std::numeric_limits<std::uint64_t>::max());
    if (static_cast<double>(v) < min || static_cast<double>(v) > max)
      ctx.Fail(node, key, node.Scalar(), "out of range", allowed);
    return static_cast<double>(v);
  }
  const double v = ReadNumber(ctx, node, key, allowed);
  if (v < min || v > max) ctx.Fail(node, key, node.Scalar(), "out of range", allowed);
  return v;
}

void ApplyParam(const Context& ctx, const YAML::Node& node, const Param& p, Scenario& sc) {
  const std::string allowed = AllowedText(p);
  switch (p.type) {
    case Type::kNumber: {
      const double v = ReadNumber(ctx, node, p.key, allowed);
      const bool below = p.min_inclusive ? v < p.min : v <= p.min;
      const bool above = p.max_inclusive ? v > p.max : v >= p.max;
      if ((below || above) && !(p.zero_allowed && v == 0.0))
        ctx.Fail(node, p.key, Scalar(node), "out of range", allowed);
      p.number(sc) = v * p.scale;
      break;
    }
    case Type::kInteger: {
      const std::uint64_t v = ReadUnsigned(ctx, node, p.key, allowed,
                                           p.integer64 ? std::numeric_limits<std::uint64_t>::max()
                                                       : static_cast<std::uint64_t>(p.max));
      if (static_cast<double>(v) < p.min && !(p.zero_allowed && v == 0))
        ctx.Fail(node, p.key, node.Scalar(), "out of range", allowed);
      if (p.integer64) {
        p.integer64(sc) = v;
      } else {
        p.integer(sc) = static_cast<int>(v);
      }
      break;
    }
    case Type::kBoolean: {
      bool b = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b))
        ctx.Fail(node, p.key, Scalar(node), "expected true or false", allowed);
      p.boolean(sc) = b;
      break;
    }
    case Type::kText: {
      if (!node.IsScalar()) ctx.Fail(node, p.key, Scalar(node), "expected text", allowed);
      const std::string& t = node.Scalar();
      if (p.key == "name") {
        // A name becomes a folder below --out and a bus label: no separators, no dots
        // alone, nothing a shell or a file system treats specially.
        static const std::regex kName("[A-Za-z0-9][A-Za-z0-9_.-]{0,63}");
        if (!std::regex_match(t, kName))
          ctx.Fail(node, p.key, t.empty() ? "<empty>" : Escape(t), "not a safe name", allowed);
      }
      if (!p.choices.empty() &&
          std::find(p.choices.begin(), p.choices.end(), t) == p.choices.end()) {
        const std::string hint = Suggest(t, p.choices);
        ctx.Fail(node, p.key, Escape(t),
                 hint.empty() ? "not a known choice"
                              : "not a known choice (did you mean '" + hint + "'?)",
                 allowed);
      }
      p.set_text(sc, t);
      break;
    }
  }
  sc.where[p.key] = ctx.At(node);
}

void CheckKeys(const Context& ctx, const YAML::Node& map, const std::string& where,
               const std::vector<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string k = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    const std::string hint = Suggest(k, allowed);
    std::string all;
    for (const auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
    ctx.Fail(kv.first, where.empty() ? k : where + "." + k, Escape(k),
             hint.empty() ? "unknown key" : "unknown key (did you mean '" + hint + "'?)",
             "keys here: " + all);
  }
}

}  // namespace sampleline::scenarios::detail
