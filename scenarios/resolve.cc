// ResolveParameters and ExactParameters (scenario.h): the scenario as it ran, for
// results.json and the report, and for its fingerprint.

#include <charconv>

#include "scenarios/scenario.h"
#include "scenarios/schema.h"

namespace sampleline::scenarios {
namespace {

// The shortest text that reads back as `v` exactly (30 and 30.00000000001 differ).
std::string ExactNumber(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

// Every schema parameter and list: in plant units to 10 digits (shown), or `exact`: each
// number as the double it is stored as, in SI, to its last bit (the fingerprint's).
std::vector<ResolvedParameter> Resolve(const Scenario& scenario, bool exact) {
  using detail::Type;
  const auto number = exact ? ExactNumber : detail::FormatNumber;
  // The schema's accessors take a mutable scenario; copies keep the caller's const.
  Scenario sc = scenario, defaults;
  auto value_text = [&number, exact](const detail::Param& p, Scenario& c) -> std::string {
    switch (p.type) {
      case Type::kNumber:
        return number(exact ? p.number(c) : p.number(c) / p.scale);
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
  auto classes = [&number](const Scenario& c) {
    std::string s;
    for (const auto& k : c.line.material.classes) {
      s += (s.empty() ? "" : ", ") + number(k.diameter_m * 1e3) + " mm " +
           number(k.mass_fraction * 100.0) + " %";
    }
    return s;
  };
  auto feeders = [&number](const Scenario& c) {
    std::string s;
    for (const auto& f : c.line.feed.feeders)
      s += (s.empty() ? "" : ", ") + f.name + " " + number(f.share * 100.0) + " %";
    return s;
  };
  auto faults = [&number](const Scenario& c) {
    static const char* const kKinds[] = {"sensor_miss", "feeder_trip", "belt_stop",
                                         "primary_stall"};
    std::string s;
    for (const auto& f : c.line.faults) {
      s += (s.empty() ? "" : "; ") + std::string(kKinds[static_cast<int>(f.kind)]) + " at " +
           number(f.time_s) + " s";
      if (f.duration_s > 0) s += " for " + number(f.duration_s) + " s";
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

}  // namespace

std::vector<ResolvedParameter> ResolveParameters(const Scenario& scenario) {
  return Resolve(scenario, false);
}

std::vector<ResolvedParameter> ExactParameters(const Scenario& scenario) {
  return Resolve(scenario, true);
}

}  // namespace sampleline::scenarios
