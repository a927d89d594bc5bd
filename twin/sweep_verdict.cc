#include "twin/sweep_verdict.h"

#include <fstream>
#include <map>
#include <stdexcept>
#include <utility>

namespace sampleline::twin {
namespace {

using nlohmann::json;

SweepCheckTally Tally(const std::string& kind, const std::string& rule) {
  SweepCheckTally t;
  t.kind = kind;
  t.rule = rule;
  return t;
}

void Count(SweepCheckTally* tally, const std::string& verdict) {
  ++tally->checked;
  if (verdict == "fail") ++tally->failed;
  if (verdict == "warn") ++tally->warned;
}

void SetRates(std::vector<SweepCheckTally>* tallies) {
  for (SweepCheckTally& t : *tallies) t.rate = plant::FailureRateOf(t.failed, t.checked);
}

// Every replicate's timing checks, by rule in the order they first appear: one check per
// rule and cycle (the cycle book's), so `checked` counts cycles.
std::vector<SweepCheckTally> TimingTallies(const json& results) {
  std::vector<SweepCheckTally> tallies;
  std::map<std::string, std::size_t> at;
  for (const json& rep : results.at("replicates")) {
    for (const json& check : rep.at("timing_checks")) {
      const std::string rule = check.at("rule").get<std::string>();
      if (!at.contains(rule)) {
        at[rule] = tallies.size();
        tallies.push_back(Tally("timing", rule));
      }
      Count(&tallies[at[rule]], check.at("verdict").get<std::string>());
    }
  }
  SetRates(&tallies);
  return tallies;
}

std::vector<SweepCheckTally> RuleTallies(const json& results) {
  std::vector<SweepCheckTally> tallies;
  for (const json& rule : results.at("rules")) {
    tallies.push_back(Tally("rule", rule.at("rule").get<std::string>()));
    Count(&tallies.back(), rule.at("verdict").get<std::string>());
  }
  SetRates(&tallies);
  return tallies;
}

// The verdict's failures that are no check, counted by kind and rule.
std::vector<std::string> OtherFailures(const json& verdict) {
  std::vector<std::pair<std::string, int>> counts;
  for (const json& f : verdict.at("failures")) {
    const std::string kind = f.at("kind").get<std::string>();
    if (kind == "timing" || kind == "rule") continue;
    // A cycle without increment is its own kind ("increments"), not a rule of that name.
    const std::string what =
        kind == "increments" ? "cycles that took no increment" : kind + " " + f.value("rule", "");
    bool seen = false;
    for (auto& [name, n] : counts) {
      if (name == what) {
        ++n;
        seen = true;
      }
    }
    if (!seen) counts.emplace_back(what, 1);
  }
  std::vector<std::string> out;
  for (const auto& [name, n] : counts) out.push_back(name + " (" + std::to_string(n) + ")");
  return out;
}

}  // namespace

std::vector<const SweepCheckTally*> SweepPointVerdict::FailedChecks() const {
  std::vector<const SweepCheckTally*> out;
  for (const auto* list : {&timing, &rules}) {
    for (const SweepCheckTally& t : *list)
      if (t.failed > 0) out.push_back(&t);
  }
  return out;
}

SweepPointVerdict PointVerdictOf(const json& results) {
  SweepPointVerdict v;
  const json& verdict = results.at("verdict");
  v.failed = verdict.at("overall").get<std::string>() == "fail";
  v.headline = verdict.at("headline").get<std::string>();
  v.timing = TimingTallies(results);
  v.rules = RuleTallies(results);
  v.other_failures = OtherFailures(verdict);
  return v;
}

SweepPointVerdict ReadPointVerdict(const std::filesystem::path& results_json) {
  std::ifstream f(results_json);
  if (!f) throw std::runtime_error("cannot read " + results_json.string());
  try {
    return PointVerdictOf(json::parse(f));
  } catch (const json::exception& e) {
    throw std::runtime_error(results_json.string() + ": not a complete results.json (" + e.what() +
                             ")");
  }
}

}  // namespace sampleline::twin
