#include "twin/comparison_json.h"

#include <string>

#include "twin/comparison_table.h"
#include "twin/json_parts.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

json Optional(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json StatsJson(const std::optional<plant::ReplicateStats>& s) {
  if (!s) return nullptr;
  return {{"n", s->n},
          {"mean", s->mean},
          {"half_width", Optional(s->half_width)},
          {"low", Optional(s->low())},
          {"high", Optional(s->high())},
          {"std", Optional(s->stddev)}};
}

json DifferenceJson(const plant::PairedDifference& d) {
  const std::optional<bool> significant = d.significant();
  return {{"n", d.n},
          {"mean", Optional(d.mean)},
          {"std", Optional(d.stddev)},
          {"half_width", Optional(d.half_width)},
          {"low", Optional(d.low())},
          {"high", Optional(d.high())},
          {"p_value", Optional(d.p_value)},
          {"significant", significant ? json(*significant) : json(nullptr)}};
}

json NeededJson(const plant::ReplicatesNeeded& r) {
  using Kind = plant::ReplicatesNeeded::Kind;
  const bool counted = r.kind == Kind::kCount || r.kind == Kind::kMoreThan;
  return {{"text", r.Text()},
          {"n", r.kind == Kind::kCount ? json(r.n) : json(nullptr)},
          {"more_than", r.kind == Kind::kMoreThan ? json(r.n) : json(nullptr)},
          {"estimable", r.kind != Kind::kNotEstimable},
          {"counted", counted}};
}

json SpreadJson(const Spread& s) {
  return {{"min", Optional(s.min)}, {"mean", Optional(s.mean)}, {"max", Optional(s.max)}};
}

json SideJson(const RunSide& s) {
  json timing = json::array();
  for (const RuleCount& r : s.timing) {
    timing.push_back({{"rule", r.rule},
                      {"passed", r.passed},
                      {"warned", r.warned},
                      {"failed", r.failed},
                      {"checked", r.checked}});
  }
  json rules = json::array();
  for (const auto& r : s.rules)
    rules.push_back({{"rule", r.rule}, {"verdict", plant::ToString(r.verdict)}, {"text", r.text}});
  return {{"scenario", s.scenario},
          {"source", s.source},
          {"pass_model", s.pass_model},
          {"fingerprint", s.fingerprint},
          {"replicates", s.replicates},
          {"cycles", s.cycles},
          {"increments_per_cycle", SpreadJson(s.increments)},
          {"sample_kg_per_cycle", SpreadJson(s.sample_kg)},
          {"head_margin_s", SpreadJson(s.head_margin_s)},
          {"tail_margin_s", SpreadJson(s.tail_margin_s)},
          {"timing", timing},
          {"timing_failed", s.timing_failed},
          {"rules", rules},
          {"rules_failed", s.rules_failed},
          {"verdict", VerdictJson(s.verdict, /*human_numbers=*/true)}};
}

}  // namespace

json ComparisonJson(const Comparison& c) {
  json j;
  j["kind"] = "compare";
  j["headline"] = NewFailuresLine(c);
  j["overall"] = c.failed() ? "fail" : "pass";
  json failures = json::array();
  for (const NewFailure& f : c.new_failures) {
    failures.push_back(
        {{"kind", f.kind}, {"rule", f.rule}, {"count", f.count}, {"first_text", f.first_text}});
  }
  j["new_failures"] = failures;
  j["notes"] = c.notes;
  j["base_seed"] = std::to_string(c.base_seed);
  j["resolve_points"] = c.resolve_points;
  j["power"] = kComparePower;
  j["alpha"] = kCompareAlpha;
  j["replicates_needed_method"] =
      "exact power of the two-sided paired t test (noncentral t), sd of the differences as "
      "observed";
  j["upstream"] = {{"cycles", c.upstream.cycles},
                   {"primary_identical", c.upstream.primary_identical},
                   {"pile_identical", c.upstream.pile_identical}};
  json classes = json::array();
  for (const ClassComparison& k : c.classes) {
    json differences = json::array();
    for (const auto& d : k.differences) differences.push_back(Optional(d));
    classes.push_back({{"label", k.label},
                       {"base", StatsJson(k.base)},
                       {"whatif", StatsJson(k.whatif)},
                       {"differences", differences},
                       {"difference", DifferenceJson(k.difference)},
                       {"replicates_needed", NeededJson(k.needed)}});
  }
  j["classes"] = classes;
  j["base"] = SideJson(c.base);
  j["whatif"] = SideJson(c.whatif);
  return j;
}

}  // namespace sampleline::twin
