#pragma once

// The scenario schema: one table of every scalar key (type, unit, scale to SI, range, the
// field it sets), plus the list sections and the keys that are known but not modelled.
// Internal to scenarios/; `sampleline describe` shows it through DescribeParameters.

#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "scenarios/parameter_info.h"
#include "scenarios/scenario_config.h"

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
  /// The Scenario member the row binds, as written ("line.vezin.aperture_m",
  /// "dem.material.restitution"): every row is built with SAMPLELINE_MEMBER, so that the
  /// schema's tests can hold the rows against the configuration structs' definitions.
  std::string member;
  // Accessors on the scenario (exactly one kind is set, by type; kText has both of its).
  std::function<double&(Scenario&)> number;
  std::function<int&(Scenario&)> integer;
  std::function<std::uint64_t&(Scenario&)> integer64;
  std::function<bool&(Scenario&)> boolean;
  std::function<std::string(Scenario&)> get_text;
  std::function<void(Scenario&, const std::string&)> set_text;
};

/// A schema row's accessor of a Scenario member, with the member's path when the row is
/// built with SAMPLELINE_MEMBER (so that the path cannot drift from the member it names).
template <class T>
struct Ref {
  template <class F>
  requires std::is_invocable_v<F&, Scenario&> Ref(F f)
      : get(std::move(f)) {}  // NOLINT(google-explicit-constructor): a plain lambda
  Ref(std::string path, std::function<T&(Scenario&)> f)
      : member(std::move(path)), get(std::move(f)) {}
  std::string member;
  std::function<T&(Scenario&)> get;
};

/// `Ref` to the Scenario member `path` (as `dem.time_step_s`), naming it: every row uses
/// it, and the schema's tests check the members against the configuration structs'
/// definitions (tests/scenarios/dem_fields_test.cc the engines', schema_keys_test.cc the
/// line's and the Scenario's own).
#define SAMPLELINE_MEMBER(path)                                                  \
  {                                                                              \
#path, [](::sampleline::scenarios::Scenario & c) -> auto& { return c.path; } \
  }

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
             std::string meaning, Ref<double> field, bool min_inclusive = true);
Param Integer(std::string key, int min, int max, std::string meaning, Ref<int> field);
Param Boolean(std::string key, std::string meaning, Ref<bool> field);
Param Text(std::string key, std::vector<std::string> choices, std::string meaning,
           Ref<std::string> field);
/// A text key over an enum: each choice's word and the value it stands for.
template <class E>
Param Choice(std::string key, std::vector<std::pair<std::string, E>> words, std::string meaning,
             Ref<E> field) {
  Param p;
  p.key = std::move(key);
  p.type = Type::kText;
  for (const auto& w : words) p.choices.push_back(w.first);
  p.meaning = std::move(meaning);
  p.member = std::move(field.member);
  p.get_text = [words, get = field.get](Scenario& c) {
    for (const auto& [word, value] : words) {
      if (get(c) == value) return word;
    }
    throw std::logic_error("schema: an enum value without a word");
  };
  // The reader checked the word against the choices.
  p.set_text = [words, get = field.get](Scenario& c, const std::string& t) {
    for (const auto& [word, value] : words) {
      if (word == t) get(c) = value;
    }
  };
  return p;
}
/// The `dem.*` and `geometric.*` keys.
void AddStageParams(std::vector<Param>& schema);

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;
inline constexpr double kMm = 1e-3, kCm = 1e-2, kPct = 1e-2;

}  // namespace sampleline::scenarios::detail
