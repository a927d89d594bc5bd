#include "twin/json_parts.h"

#include "plant_models/expected_counts.h"
#include "twin/cycle_pieces.h"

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

nlohmann::json ExpectedCountJson(const ClassStats& s) {
  return {{"per_replicate", s.expected_count},
          {"per_cycle", s.expected_count_per_cycle},
          {"threshold", plant::kResolvedCount},
          {"unresolved", s.unresolved},
          {"cycles_to_resolve", s.cycles_to_resolve},
          {"replicates_to_resolve", s.replicates_to_resolve}};
}

nlohmann::json CuttersJson(const std::vector<plant::CutterAtStream>& cutters) {
  using nlohmann::json;
  json a = json::array();
  for (const auto& c : cutters) {
    auto rotary = [&c](double v) { return c.rotary ? json(v) : json(nullptr); };
    a.push_back({{"cutter", c.name},
                 {"inner_radius_mm", rotary(c.inner_radius_m * 1e3)},
                 {"outer_radius_mm", rotary(c.outer_radius_m * 1e3)},
                 {"opening_inner_mm", c.opening_inner_m * 1e3},
                 {"opening_outer_mm", c.opening_outer_m * 1e3},
                 {"speed_inner_m_per_s", c.speed_inner_m_per_s},
                 {"speed_outer_m_per_s", c.speed_outer_m_per_s},
                 {"rotor_rad_per_s", rotary(c.rotor_rad_per_s)},
                 {"sector_deg", rotary(c.sector_rad * 180.0 / 3.14159265358979323846)}});
  }
  return a;
}

namespace {

nlohmann::json RateJson(const plant::FailureRate& r) {
  return {{"rate", r.rate()}, {"lower", r.lower}, {"upper", r.upper}, {"confidence", r.confidence}};
}

}  // namespace

nlohmann::json CountsJson(const CheckCounts& c) {
  return {{"checked", c.checked}, {"passed", c.passed}, {"warned", c.warned}, {"failed", c.failed}};
}

nlohmann::json CheckRatesJson(const CheckRates& rates, bool human_numbers) {
  const int plus = human_numbers ? 1 : 0;
  nlohmann::json by_check = nlohmann::json::array();
  for (const CheckRate& c : rates.by_rule) {
    nlohmann::json j = CountsJson(c.counts);
    j["rule"] = c.rule;
    j["margin_unit"] = c.unit.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.unit);
    j["failure_rate"] = RateJson(c.rate);
    j["margin_min"] = OptionalJson(c.margin_min);
    j["margin_p5"] = OptionalJson(c.margin_p5);
    j["margin_median"] = OptionalJson(c.margin_median);
    j["worst_failure"] = nullptr;
    if (c.worst_failure) {
      const WorstFailure& w = *c.worst_failure;
      j["worst_failure"] = {
          {"replicate", w.replicate + plus},  {"cycle", w.cycle + plus},
          {"margin", OptionalJson(w.margin)}, {"lost_kg", w.lost_kg},
          {"increment_kg", w.lot_kg},         {"lost_pct_of_increment", w.lost_pct()}};
    }
    by_check.push_back(j);
  }
  nlohmann::json j = CountsJson(rates.total);
  j["cycles"] = rates.cycles;
  j["cycles_failed"] = rates.cycles_failed;
  j["cycle_failure_rate"] = RateJson(rates.cycle_rate);
  j["by_check"] = by_check;
  return j;
}

}  // namespace sampleline::twin
