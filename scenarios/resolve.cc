// ResolveParameters (scenario.h): the scenario as it ran, for results.json and the report.

#include "scenarios/scenario.h"
#include "scenarios/schema.h"

namespace sampleline::scenarios {

std::vector<ResolvedParameter> ResolveParameters(const Scenario& scenario) {
  using detail::FormatNumber;
  using detail::Type;
  // The schema's accessors take a mutable scenario; copies keep the caller's const.
  Scenario sc = scenario, defaults;
  auto value_text = [](const detail::Param& p, Scenario& c) -> std::string {
    switch (p.type) {
      case Type::kNumber:
        return FormatNumber(p.number(c) / p.scale);
      case Type::kInteger:
        return p.integer64 ? std::to_string(p.integer64(c)) : std::to_string(p.integer(c));
      case Type::kBoolean:
        return p.boolean(c) ? "true" : "false";
      case Type::kText:
        return p.get_text(c);
    }
    return "";
  };
  std::vector<ResolvedParameter> out;
  for (const detail::Param& p : detail::Schema()) {
    ResolvedParameter r{p.key, p.unit, value_text(p, sc), value_text(p, defaults), false};
    r.is_default = r.value == r.default_value;
    out.push_back(std::move(r));
  }
  // The lists, written out item by item.
  auto classes = [](const Scenario& c) {
    std::string s;
    for (const auto& k : c.line.material.classes) {
      s += (s.empty() ? "" : ", ") + FormatNumber(k.diameter_m * 1e3) + " mm " +
           FormatNumber(k.mass_fraction * 100.0) + " %";
    }
    return s;
  };
  auto feeders = [](const Scenario& c) {
    std::string s;
    for (const auto& f : c.line.feed.feeders)
      s += (s.empty() ? "" : ", ") + f.name + " " + FormatNumber(f.share * 100.0) + " %";
    return s;
  };
  auto faults = [](const Scenario& c) {
    static const char* const kKinds[] = {"sensor_miss", "feeder_trip", "belt_stop",
                                         "primary_stall"};
    std::string s;
    for (const auto& f : c.line.faults) {
      s += (s.empty() ? "" : "; ") + std::string(kKinds[static_cast<int>(f.kind)]) + " at " +
           FormatNumber(f.time_s) + " s";
      if (f.duration_s > 0) s += " for " + FormatNumber(f.duration_s) + " s";
      if (!f.target.empty()) s += " on " + f.target;
      if (f.kind == plant::FaultConfig::Kind::kSensorMiss) s += " x" + std::to_string(f.count);
    }
    return s.empty() ? std::string("none") : s;
  };
  auto list = [&out](const char* key, const std::string& v, const std::string& d) {
    out.push_back({key, "", v, d, v == d});
  };
  list("material.classes", classes(sc), classes(defaults));
  list("feed.feeders", feeders(sc), feeders(defaults));
  list("faults", faults(sc), faults(defaults));
  return out;
}

}  // namespace sampleline::scenarios
