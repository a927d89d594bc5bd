#include "scenarios/lists.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace sampleline::scenarios::detail {
namespace {

// A list of at most `cap` mappings.
void RequireList(const Context& ctx, const YAML::Node& node, const std::string& key,
                 std::size_t cap, const std::string& allowed, bool may_be_empty) {
  if (!node.IsSequence() || (!may_be_empty && node.size() == 0))
    ctx.Fail(node, key, Scalar(node),
             may_be_empty ? "expected a list" : "expected a non-empty list", allowed);
  if (node.size() > cap)
    ctx.Fail(node, key, std::to_string(node.size()) + " items", "too many items",
             "at most " + std::to_string(cap));
}

void RequireItem(const Context& ctx, const YAML::Node& item, const std::string& ik,
                 const std::vector<std::string>& keys, const std::vector<std::string>& required,
                 const std::string& allowed) {
  if (!item.IsMap()) ctx.Fail(item, ik, Scalar(item), "expected a mapping", allowed);
  CheckKeys(ctx, item, ik, keys);
  for (const auto& req : required) {
    if (!item[req]) ctx.Fail(item, ik + "." + req, "<missing>", "required key is missing", allowed);
  }
}

// Percentages of a whole: they must add up to 100 (to rounding of the written figures).
void RequireHundred(const Context& ctx, const YAML::Node& node, const std::string& key, double sum,
                    const std::string& what, const std::string& short_what) {
  if (std::fabs(sum - 100.0) > 1e-6) {
    ctx.Fail(node, key, FormatNumber(sum) + " %", what + " do not add up to 100 %",
             short_what + " summing to 100");
  }
}

}  // namespace

void ParseClasses(const Context& ctx, const YAML::Node& node, Scenario& sc) {
  const std::string key = "material.classes";
  const std::string allowed = "a list of {size_mm, mass_fraction_pct}";
  RequireList(ctx, node, key, kMaxClasses, allowed, false);
  std::vector<plant::SizeClass> classes;
  std::map<double, std::size_t> first_of_size;  // size (mm) -> the class that has it
  double sum = 0.0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string ik = key + "[" + std::to_string(i) + "]";
    RequireItem(ctx, item, ik, {"size_mm", "mass_fraction_pct"}, {"size_mm", "mass_fraction_pct"},
                allowed);
    const double size = ReadInRange(ctx, item["size_mm"], ik + ".size_mm", 0.1, 1000, false,
                                    "a number >= 0.1 and <= 1000 (mm)");
    // Two classes of one size are one class split in two: every per-class figure (the
    // extraction, the pile's segregation) would count it twice, each with part of its mass.
    if (const auto [it, inserted] = first_of_size.emplace(size, i); !inserted)
      ctx.Fail(item["size_mm"], ik + ".size_mm",
               FormatNumber(size) + " mm, as " + key + "[" + std::to_string(it->second) + "]",
               "a class of that size is already listed", "distinct sizes, one class each");
    const double frac = ReadInRange(ctx, item["mass_fraction_pct"], ik + ".mass_fraction_pct", 0,
                                    100, false, "a number >= 0 and <= 100 (%)");
    sc.where[ik + ".size_mm"] = ctx.At(item["size_mm"]);
    classes.push_back({size * kMm, frac * kPct});
    sum += frac;
  }
  RequireHundred(ctx, node, key, sum, "mass fractions", "fractions");
  sc.line.material.classes = std::move(classes);
  sc.where[key] = ctx.At(node);
}

void ParseFeeders(const Context& ctx, const YAML::Node& node, Scenario& sc) {
  const std::string key = "feed.feeders";
  const std::string allowed = "a list of {name, share_pct}";
  RequireList(ctx, node, key, kMaxFeeders, allowed, false);
  std::vector<plant::FeederConfig> feeders;
  std::set<std::string> names;
  double sum = 0.0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string ik = key + "[" + std::to_string(i) + "]";
    RequireItem(ctx, item, ik, {"name", "share_pct"}, {"name", "share_pct"}, allowed);
    const YAML::Node name = item["name"];
    if (!name.IsScalar() || name.Scalar().empty() || name.Scalar().size() > 64)
      ctx.Fail(name, ik + ".name", Scalar(name), "expected a name", "text of 1 to 64 characters");
    if (!names.insert(name.Scalar()).second)
      ctx.Fail(name, ik + ".name", Scalar(name), "a feeder of that name is already listed",
               "distinct names");
    const double share = ReadInRange(ctx, item["share_pct"], ik + ".share_pct", 0, 100, false,
                                     "a number >= 0 and <= 100 (%)");
    feeders.push_back({name.Scalar(), share * kPct});
    sum += share;
  }
  RequireHundred(ctx, node, key, sum, "feeder shares", "shares");
  sc.line.feed.feeders = std::move(feeders);
  sc.where[key] = ctx.At(node);
}

void ParseFaults(const Context& ctx, const YAML::Node& node, Scenario& sc) {
  using Kind = plant::FaultConfig::Kind;
  const std::string key = "faults";
  const std::vector<std::string> kinds = {"sensor_miss", "feeder_trip", "belt_stop",
                                          "primary_stall"};
  const std::string kinds_text = "sensor_miss, feeder_trip, belt_stop or primary_stall";
  RequireList(ctx, node, key, kMaxFaults, "a list of faults", true);
  std::vector<plant::FaultConfig> faults;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string ik = key + "[" + std::to_string(i) + "]";
    RequireItem(ctx, item, ik, {"kind", "time_s", "duration_s", "target", "count"},
                {"kind", "time_s"}, "{kind, time_s, duration_s, target, count}");
    plant::FaultConfig f;
    const YAML::Node kind_node = item["kind"];
    const std::string kind = kind_node.IsScalar() ? kind_node.Scalar() : "";
    const auto it = std::find(kinds.begin(), kinds.end(), kind);
    if (it == kinds.end()) {
      const std::string hint = Suggest(kind, kinds);
      ctx.Fail(
          kind_node, ik + ".kind", Scalar(kind_node),
          hint.empty() ? "unknown fault kind" : "unknown fault kind (did you mean '" + hint + "'?)",
          kinds_text);
    }
    f.kind = static_cast<Kind>(it - kinds.begin());
    f.time_s = ReadInRange(ctx, item["time_s"], ik + ".time_s", 0, 1e9, false,
                           "a number >= 0 (s), before the last cycle ends");
    sc.where[ik + ".time_s"] = ctx.At(item["time_s"]);
    const bool has_duration = f.kind != Kind::kSensorMiss;
    if (has_duration) {
      if (!item["duration_s"])
        ctx.Fail(item, ik + ".duration_s", "<missing>", "required for " + kind,
                 "a number > 0 and <= 86400 (s)");
      f.duration_s = ReadInRange(ctx, item["duration_s"], ik + ".duration_s", 0, 86400, false,
                                 "a number > 0 and <= 86400 (s)");
      if (f.duration_s <= 0)
        ctx.Fail(item["duration_s"], ik + ".duration_s", item["duration_s"].Scalar(),
                 "out of range", "a number > 0 and <= 86400 (s)");
    } else if (item["duration_s"]) {
      ctx.Fail(item["duration_s"], ik + ".duration_s", Scalar(item["duration_s"]),
               "a sensor miss has no duration", "count (flag passes missed)");
    }
    const bool needs_target = f.kind == Kind::kFeederTrip || f.kind == Kind::kBeltStop;
    if (needs_target) {
      if (!item["target"])
        ctx.Fail(item, ik + ".target", "<missing>", "required for " + kind,
                 kind == "belt_stop" ? "a belt name" : "a feeder name");
      if (!item["target"].IsScalar())
        ctx.Fail(item["target"], ik + ".target", Scalar(item["target"]), "expected a name",
                 "a name");
      f.target = item["target"].Scalar();
      sc.where[ik + ".target"] = ctx.At(item["target"]);
    } else if (item["target"]) {
      ctx.Fail(item["target"], ik + ".target", Scalar(item["target"]),
               "only a feeder trip or a belt stop has a target", "no target for " + kind);
    }
    if (item["count"]) {
      if (f.kind != Kind::kSensorMiss)
        ctx.Fail(item["count"], ik + ".count", Scalar(item["count"]),
                 "only a sensor miss has a count", "duration_s for " + kind);
      f.count = static_cast<int>(ReadInRange(ctx, item["count"], ik + ".count", 1, 1000, true,
                                             "a whole number >= 1 and <= 1000"));
    }
    faults.push_back(f);
  }
  sc.line.faults = std::move(faults);
  sc.where[key] = ctx.At(node);
}

}  // namespace sampleline::scenarios::detail
