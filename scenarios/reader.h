#pragma once

// Strict reading of scenario and sweep YAML: the text is checked (size, UTF-8, control
// characters) before yaml-cpp sees it, the tree is checked (nesting, node count, complex,
// empty and duplicate keys, empty values) before any key is read, and every scalar is
// parsed strictly (no "1e3" integers, no hex, no trailing text). Every failure is a
// ScenarioError at the file, line and column of the node at fault. Internal to scenarios/.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/scenario_config.h"
#include "scenarios/schema.h"

namespace sampleline::scenarios::detail {

/// Where errors are reported: a file (nodes carry line:col) or a `--set` flag (no lines).
struct Context {
  std::string file;
  bool has_lines = true;

  Location At(const YAML::Node& node) const;
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key, const std::string& value,
                         const std::string& problem, const std::string& allowed) const;
};

/// The file's bytes (at most kMaxFileBytes; a regular file only).
std::string ReadFile(const std::filesystem::path& path);
/// UTF-8 and control-character check of `text`, then yaml-cpp, then CheckTree.
YAML::Node ParseYaml(const std::string& text, const Context& ctx);
/// The parsed tree's structure (see the file comment); `path` names the node in messages.
void CheckTree(const Context& ctx, const YAML::Node& node, const std::string& path);

/// Fails: the file's top level `root` is not a mapping, so the file is not `what` ("a
/// scenario"); says its kind and a short excerpt, never its content.
[[noreturn]] void FailNotAMapping(const Context& ctx, const YAML::Node& root,
                                  const std::string& what);

/// The node's text for messages: its scalar (escaped, at most kMaxExcerptBytes of it), or
/// <list>, <map>, <empty>.
std::string Scalar(const YAML::Node& n);
/// The closest candidate within a third of the word's length, or "".
std::string Suggest(const std::string& word, const std::vector<std::string>& candidates);

/// A decimal number (`12`, `-1.5`, `2e-3`), finite and representable.
double ReadNumber(const Context& ctx, const YAML::Node& node, const std::string& key,
                  const std::string& allowed);
/// Decimal digits only, at most `max`.
std::uint64_t ReadUnsigned(const Context& ctx, const YAML::Node& node, const std::string& key,
                           const std::string& allowed, std::uint64_t max);
/// A value in [min, max] (number or whole number, as `whole` says).
double ReadInRange(const Context& ctx, const YAML::Node& node, const std::string& key, double min,
                   double max, bool whole, const std::string& allowed);

/// Reads `node` as schema parameter `p`, checks its range and stores it (in SI) in `sc`,
/// recording where it came from.
void ApplyParam(const Context& ctx, const YAML::Node& node, const Param& p, Scenario& sc);

/// Fails at the first key of `map` not in `allowed` (with a suggestion).
void CheckKeys(const Context& ctx, const YAML::Node& map, const std::string& where,
               const std::vector<std::string>& allowed);

}  // namespace sampleline::scenarios::detail
