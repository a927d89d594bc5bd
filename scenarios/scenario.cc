#include "scenarios/scenario.h"

#include <cstdio>

#include "scenarios/lists.h"
#include "scenarios/loader.h"
#include "scenarios/reader.h"
#include "scenarios/schema.h"

namespace sampleline::scenarios {

using detail::Context;

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key,
                             std::string value, std::string problem, std::string allowed)
    : std::runtime_error([&] {
        // One line whatever the input holds: every part is escaped.
        std::string s = detail::Escape(file);
        if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
        s += ": ";
        // A --set flag already names its key.
        if (!key.empty() && file.rfind("--set " + key + "=", 0) != 0)
          s += detail::Escape(key) + ": ";
        s += detail::Escape(problem);
        if (!value.empty() || !allowed.empty()) {
          s += " (";
          if (!value.empty()) s += "value " + detail::Escape(value);
          if (!value.empty() && !allowed.empty()) s += "; ";
          if (!allowed.empty()) s += "allowed: " + detail::Escape(allowed);
          s += ")";
        }
        return s;
      }()),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

namespace detail {
namespace {

std::vector<std::string> AllKeys() {
  std::vector<std::string> keys;
  for (const Param& p : Schema()) keys.push_back(p.key);
  for (const auto& i : ListInfos()) keys.push_back(i.key);
  return keys;
}

[[noreturn]] void FailRetired(const Context& ctx, const YAML::Node& at, const RetiredKey& r) {
  ctx.Fail(at, r.key, "", r.reason,
           r.instead.empty() ? "remove the key" : "write " + r.instead + " instead");
}

// One key of the file (or of a --set flag) with its value.
void ApplyKey(const Context& ctx, const YAML::Node& key_node, const std::string& key,
              const YAML::Node& value, Scenario& sc);

void Walk(const Context& ctx, const YAML::Node& map, const std::string& prefix, Scenario& sc) {
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.Scalar();
    if (FindParam(key) || FindRetired(key) || key == "material.classes" || key == "feed.feeders" ||
        key == "faults") {
      ApplyKey(ctx, kv.first, key, kv.second, sc);
    } else if (!ChildKeys(key + ".").empty()) {
      if (!kv.second.IsMap()) {
        std::string keys;
        for (const auto& k : ChildKeys(key + ".")) keys += " " + k;
        ctx.Fail(kv.second, key, Scalar(kv.second), "expected a mapping of keys", "keys:" + keys);
      }
      Walk(ctx, kv.second, key + ".", sc);
    } else {
      // Unknown: the earlier keys of this mapping are all known, so this is the first.
      CheckKeys(ctx, map, prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1),
                ChildKeys(prefix));
    }
  }
}

void ApplyKey(const Context& ctx, const YAML::Node& key_node, const std::string& key,
              const YAML::Node& value, Scenario& sc) {
  if (const RetiredKey* r = FindRetired(key)) FailRetired(ctx, key_node, *r);
  if (const Param* p = FindParam(key)) {
    ApplyParam(ctx, value, *p, sc);
  } else if (key == "material.classes") {
    ParseClasses(ctx, value, sc);
  } else if (key == "feed.feeders") {
    ParseFeeders(ctx, value, sc);
  } else if (key == "faults") {
    ParseFaults(ctx, value, sc);
  } else {
    const std::string hint = Suggest(key, AllKeys());
    ctx.Fail(key_node, key, key,
             hint.empty() ? "unknown key" : "unknown key (did you mean '" + hint + "'?)",
             "a key listed by 'sampleline describe'");
  }
}

void ApplyOverride(const Override& o, Scenario& sc) {
  const Context ctx{o.origin, /*has_lines=*/false};
  const YAML::Node value = ParseYaml(o.value, ctx);
  if (!value || value.IsNull()) ctx.Fail(value, o.key, "<empty>", "has no value", "a value");
  // A section takes a mapping of its keys: --set 'vezin={aperture_mm: 45, delay_s: 100}'.
  if (!FindParam(o.key) && !ChildKeys(o.key + ".").empty() && value.IsMap()) {
    Walk(ctx, value, o.key + ".", sc);
    return;
  }
  ApplyKey(ctx, YAML::Node(), o.key, value, sc);
}

}  // namespace

Scenario ParseUnvalidated(const std::string& text, const std::string& file) {
  const Context ctx{file};
  const YAML::Node root = ParseYaml(text, ctx);
  if (!root || root.IsNull())
    throw ScenarioError(file, 0, 0, "", "", "the file is empty", "a mapping with at least 'name'");
  if (!root.IsMap())
    ctx.Fail(root, "", Scalar(root), "expected a mapping of keys at the top",
             "a mapping with at least 'name'");
  Scenario sc;
  sc.source = file;
  try {
    Walk(ctx, root, "", sc);
  } catch (const YAML::Exception& e) {
    // The tree was checked before the walk; this maps whatever yaml-cpp still throws.
    throw ScenarioError(file, e.mark.line + 1, e.mark.column + 1, "", "", e.msg, "valid YAML");
  }
  return sc;
}

void Finish(Scenario& sc, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) ApplyOverride(o, sc);
  for (const Param& p : Schema()) {
    if (p.required && !sc.where.count(p.key)) {
      throw ScenarioError(sc.source, 1, 1, p.key, "<missing>", "required key is missing",
                          AllowedText(p));
    }
  }
  ValidateScenario(sc);
}

}  // namespace detail

std::vector<Override> ParseOverrides(const std::vector<std::string>& flags) {
  std::vector<Override> out;
  for (const std::string& flag : flags) {
    const std::string origin = "--set " + flag;
    const std::size_t eq = flag.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ScenarioError(origin, 0, 0, "", "", "expected KEY=VALUE",
                          "a key listed by 'sampleline describe', '=', a value");
    out.push_back({flag.substr(0, eq), flag.substr(eq + 1), origin});
  }
  return out;
}

std::vector<ParameterInfo> DescribeParameters() {
  using detail::Type;
  std::vector<ParameterInfo> out;
  Scenario defaults;
  for (const detail::Param& p : detail::Schema()) {
    ParameterInfo info;
    info.key = p.key;
    info.unit = p.unit;
    info.allowed = detail::AllowedText(p);
    info.meaning = p.meaning;
    info.required = p.required;
    switch (p.type) {
      case Type::kNumber:
        info.min = p.min;
        info.max = p.max;
        info.zero_allowed = p.zero_allowed;
        info.type = "number";
        info.default_text = detail::FormatNumber(p.number(defaults) / p.scale);
        break;
      case Type::kInteger:
        info.min = p.min;
        info.max = p.max;
        info.zero_allowed = p.zero_allowed;
        info.type = "integer";
        info.default_text = p.integer64 ? std::to_string(p.integer64(defaults))
                                        : std::to_string(p.integer(defaults));
        break;
      case Type::kBoolean:
        info.type = "boolean";
        info.default_text = p.boolean(defaults) ? "true" : "false";
        break;
      case Type::kText:
        info.type = "text";
        info.default_text = p.required ? "(required)" : p.get_text(defaults);
        if (info.default_text.empty()) info.default_text = "(empty)";
        break;
    }
    out.push_back(std::move(info));
  }
  for (const auto& i : detail::ListInfos()) out.push_back(i);
  return out;
}

Scenario LoadScenarioText(const std::string& text, const std::string& file_name,
                          const std::vector<Override>& overrides) {
  Scenario sc = detail::ParseUnvalidated(text, file_name);
  detail::Finish(sc, overrides);
  return sc;
}

Scenario LoadScenario(const std::filesystem::path& path, const std::vector<Override>& overrides) {
  return LoadScenarioText(detail::ReadFile(path), path.string(), overrides);
}

Scenario DefaultScenario(const std::vector<Override>& overrides) {
  Scenario sc;
  sc.source = "<defaults>";
  sc.where["name"] = {"<defaults>", 0, 0};
  detail::Finish(sc, overrides);
  return sc;
}

void SetParameter(Scenario& scenario, const std::string& key, double value,
                  const std::string& origin) {
  using detail::Type;
  const detail::Param* p = detail::FindParam(key);
  if (!p || p->type == Type::kText || p->type == Type::kBoolean) {
    std::vector<std::string> numeric;
    for (const detail::Param& q : detail::Schema()) {
      if (q.type == Type::kNumber || q.type == Type::kInteger) numeric.push_back(q.key);
    }
    const std::string hint = detail::Suggest(key, numeric);
    throw ScenarioError(origin, 0, 0, "parameter", key,
                        hint.empty()
                            ? "not a numeric scenario parameter"
                            : "not a numeric scenario parameter (did you mean '" + hint + "'?)",
                        "a numeric key listed by 'sampleline describe'");
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);  // exact: a sweep value round-trips
  detail::ApplyParam(Context{origin, false}, YAML::Node(std::string(text)), *p, scenario);
  ValidateScenario(scenario);
}

bool IsSweepFile(const std::filesystem::path& path) {
  try {
    const YAML::Node n = YAML::Load(detail::ReadFile(path));
    return n.IsMap() && (n["base"] || n["include"]);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace sampleline::scenarios
