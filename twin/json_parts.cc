#include "twin/json_parts.h"

namespace sampleline::twin {

using nlohmann::json;

json ParametersJson(const std::vector<scenarios::ResolvedParameter>& parameters) {
  json a = json::array();
  for (const auto& p : parameters) {
    a.push_back({{"key", p.key},
                 {"unit", p.unit},
                 {"value", p.value},
                 {"default", p.default_value},
                 {"is_default", p.is_default}});
  }
  return a;
}

std::vector<scenarios::ResolvedParameter> ParametersFromJson(const json& array) {
  std::vector<scenarios::ResolvedParameter> out;
  for (const auto& p : array) {
    out.push_back({p.at("key").get<std::string>(), p.value("unit", ""),
                   p.at("value").get<std::string>(), p.value("default", ""),
                   p.value("is_default", false)});
  }
  return out;
}

json VerdictJson(const RunVerdict& verdict, bool human_numbers) {
  const int shift = human_numbers ? 1 : 0;
  auto index = [shift](int i) { return i >= 0 ? json(i + shift) : json(nullptr); };
  auto findings = [&index](const std::vector<Finding>& list) {
    json a = json::array();
    for (const auto& f : list) {
      a.push_back({{"kind", f.kind},
                   {"rule", f.rule},
                   {"replicate", index(f.replicate)},
                   {"cycle", index(f.cycle)},
                   {"time_s", f.time_s >= 0 ? json(f.time_s) : json(nullptr)},
                   {"text", f.text}});
    }
    return a;
  };
  return {{"overall", verdict.overall()},
          {"headline", verdict.Headline()},
          {"failures", findings(verdict.failures)},
          {"warnings", findings(verdict.warnings)}};
}

}  // namespace sampleline::twin
