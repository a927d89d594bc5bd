#pragma once

// The scenario schema: one table of every scalar key (type, unit, scale to SI, range, the
// field it sets), plus the list sections and the keys that are known but not modelled.
// Internal to scenarios/; `sampleline describe` shows it through DescribeParameters.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace sampleline::scenarios::detail {

enum class Type { kNumber, kInteger, kBoolean, kText };

struct Param {
  std::string key;
  Type type = Type::kNumber;
  std::string unit;
  std::string meaning;
  double scale = 1.0;  // SI value = file value * scale (angles: deg -> rad, and so on)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
  bool zero_allowed = false;  // 0 is allowed besides the range ("0: off")
  bool required = false;
  std::vector<std::string> choices;  // kText with a closed set
  // Accessors on the scenario (exactly one is set, by type).
  std::function<double&(Scenario&)> number;
  std::function<int&(Scenario&)> integer;
  std::function<std::uint64_t&(Scenario&)> integer64;
  std::function<bool&(Scenario&)> boolean;
  std::function<std::string&(Scenario&)> text;
};

/// A key that is recognised but rejected, with the reason (not modelled, or moved).
struct RetiredKey {
  std::string key;
  std::string reason;
  std::string instead;  // what to write instead ("" when nothing)
};

/// Every scalar key, in file order.
const std::vector<Param>& Schema();
/// The list sections (material.classes, feed.feeders, faults), for describe and key checks.
const std::vector<ParameterInfo>& ListInfos();
const std::vector<RetiredKey>& RetiredKeys();

const Param* FindParam(const std::string& key);
const RetiredKey* FindRetired(const std::string& key);
/// Keys one level below `prefix` ("" for the top).
std::vector<std::string> ChildKeys(const std::string& prefix);
std::string AllowedText(const Param& p);
std::string FormatNumber(double v);

// Table builders (schema.cc), shared by the stage tables (schema_stages.cc).
Param Number(std::string key, std::string unit, double scale, double min, double max,
             std::string meaning, std::function<double&(Scenario&)> field,
             bool min_inclusive = true);
Param Integer(std::string key, int min, int max, std::string meaning,
              std::function<int&(Scenario&)> field);
Param Boolean(std::string key, std::string meaning, std::function<bool&(Scenario&)> field);
Param Text(std::string key, std::vector<std::string> choices, std::string meaning,
           std::function<std::string&(Scenario&)> field);
/// The `dem.*` and `geometric.*` keys.
void AddStageParams(std::vector<Param>& schema);

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;
inline constexpr double kMm = 1e-3, kCm = 1e-2, kPct = 1e-2;

}  // namespace sampleline::scenarios::detail
