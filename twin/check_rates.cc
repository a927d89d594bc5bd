#include "twin/check_rates.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "plant_models/checks/check_margin.h"
#include "plant_models/number_text.h"
#include "twin/labels.h"

namespace sampleline::twin {
namespace {

// The value at index floor(q n) of the sorted values (the report's quantile).
double NearestRank(const std::vector<double>& sorted, double q) {
  const auto n = static_cast<double>(sorted.size());
  const auto at = static_cast<std::size_t>(std::floor(q * n));
  return sorted[std::min(at, sorted.size() - 1)];
}

void AddTally(const RuleTally& t, int replicate, CheckRate* rate, std::vector<double>* margins) {
  rate->counts.checked += t.total;
  rate->counts.passed += t.passed;
  rate->counts.warned += t.warned;
  rate->counts.failed += t.failed;
  margins->insert(margins->end(), t.margins.begin(), t.margins.end());
  for (const auto& b : t.first_bad)
    rate->first_bad.push_back({replicate, b.cycle, b.verdict, b.text});
  if (!t.worst_failure) return;
  const RuleTally::Failure& f = *t.worst_failure;
  const WorstFailure w{replicate, f.cycle, f.margin, f.lost_kg, f.lot_kg};
  const auto& old = rate->worst_failure;
  if (!old || IsWorseFailure(w.lost_kg, w.margin, old->lost_kg, old->margin))
    rate->worst_failure = w;
}

}  // namespace

void CheckCounts::Add(plant::Verdict verdict) {
  ++checked;
  if (verdict == plant::Verdict::kPass) ++passed;
  if (verdict == plant::Verdict::kWarn) ++warned;
  if (verdict == plant::Verdict::kFail) ++failed;
}

plant::Verdict CheckCounts::worst() const {
  if (failed > 0) return plant::Verdict::kFail;
  return warned > 0 ? plant::Verdict::kWarn : plant::Verdict::kPass;
}

std::string CountsText(const CheckCounts& c) {
  return std::to_string(c.passed) + " pass, " + std::to_string(c.warned) + " warn, " +
         std::to_string(c.failed) + " fail of " + std::to_string(c.checked) + " checked";
}

CheckCounts CountVerdicts(const std::vector<plant::CheckResult>& checks) {
  CheckCounts c;
  for (const auto& check : checks) c.Add(check.verdict);
  return c;
}

CheckRates CycleCheckRates(const RunResults& r) {
  CheckRates out;
  std::map<std::string, std::size_t> at;
  std::vector<std::vector<double>> margins;
  for (const auto& rep : r.replicates) {
    out.cycles += rep.digest.cycles();
    out.cycles_failed += rep.digest.cycles_failing_timing();
    for (const RuleTally& t : rep.digest.timing_by_rule()) {
      if (!at.contains(t.rule)) {
        at[t.rule] = out.by_rule.size();
        out.by_rule.push_back({});
        out.by_rule.back().rule = t.rule;
        out.by_rule.back().unit = plant::CheckMarginUnit(t.rule);
        margins.emplace_back();
      }
      AddTally(t, rep.index, &out.by_rule[at[t.rule]], &margins[at[t.rule]]);
    }
  }
  for (std::size_t k = 0; k < out.by_rule.size(); ++k) {
    CheckRate& c = out.by_rule[k];
    c.rate = plant::FailureRateOf(c.counts.failed, c.counts.checked);
    out.total.checked += c.counts.checked;
    out.total.passed += c.counts.passed;
    out.total.warned += c.counts.warned;
    out.total.failed += c.counts.failed;
    std::vector<double>& m = margins[k];
    if (m.empty()) continue;
    std::sort(m.begin(), m.end());
    c.margin_min = m.front();
    c.margin_p5 = NearestRank(m, 0.05);
    c.margin_median = NearestRank(m, 0.5);
  }
  out.cycle_rate = plant::FailureRateOf(out.cycles_failed, out.cycles);
  return out;
}

std::string RateText(const plant::FailureRate& rate) {
  return plant::Fixed(100.0 * rate.rate(), 2) + " % (95 % CI " +
         plant::Fixed(100.0 * rate.lower, 2) + "-" + plant::Fixed(100.0 * rate.upper, 2) + " %)";
}

std::string WorstFailureText(const CheckRate& rate) {
  if (!rate.worst_failure) return "";
  const WorstFailure& w = *rate.worst_failure;
  std::string s = "replicate " + std::to_string(HumanNumber(w.replicate)) + ", cycle " +
                  std::to_string(HumanNumber(w.cycle)) + ": ";
  if (w.margin) s += "margin " + plant::Fixed(*w.margin, 3) + " " + rate.unit + ", ";
  return s + plant::Fixed(w.lost_kg * 1e3, 3) + " g lost (" + plant::Fixed(w.lost_pct(), 4) +
         " % of the increment)";
}

}  // namespace sampleline::twin
