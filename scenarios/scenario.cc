#include "scenarios/scenario.h"

#include <cstdio>

#include "scenarios/loader.h"
#include "scenarios/reader.h"
#include "scenarios/schema.h"

namespace sampleline::scenarios {

using detail::Context;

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
