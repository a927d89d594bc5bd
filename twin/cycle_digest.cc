#include "twin/cycle_digest.h"

#include <algorithm>
#include <set>

#include "plant_models/checks/check_margin.h"
#include "plant_models/extraction.h"

namespace sampleline::twin {
namespace {

constexpr const char* kCountRule = "min_increments_per_primary";

bool Worse(plant::Verdict a, plant::Verdict b) { return static_cast<int>(a) > static_cast<int>(b); }

}  // namespace

bool IsWorseFailure(double lost_a, std::optional<double> margin_a, double lost_b,
                    std::optional<double> margin_b) {
  if (lost_a != lost_b) return lost_a > lost_b;
  return margin_a.value_or(0.0) < margin_b.value_or(0.0);
}

RuleTally& CycleDigest::TallyOf(const std::string& rule) {
  auto it = std::find_if(tallies_.begin(), tallies_.end(),
                         [&rule](const RuleTally& r) { return r.rule == rule; });
  if (it != tallies_.end()) return *it;
  tallies_.push_back({});
  tallies_.back().rule = rule;
  return tallies_.back();
}

void CycleDigest::Count(const plant::CheckResult& t, const plant::CycleRecord& c) {
  RuleTally& tally = TallyOf(t.rule);
  ++tally.total;
  const std::optional<double> margin = plant::CheckMargin(t);
  if (margin) tally.margins.push_back(*margin);
  if (Worse(t.verdict, tally.worst)) tally.worst = t.verdict;
  if (t.verdict == plant::Verdict::kPass) {
    ++tally.passed;
    return;
  }
  if (t.verdict == plant::Verdict::kWarn) {
    ++tally.warned;
  } else {
    ++tally.failed;
    const RuleTally::Failure f{t.cycle, margin, plant::Sum(c.lost_kg), plant::Sum(c.lot_kg)};
    if (!tally.worst_failure || IsWorseFailure(f.lost_kg, f.margin, tally.worst_failure->lost_kg,
                                               tally.worst_failure->margin))
      tally.worst_failure = f;
  }
  if (tally.first_bad.size() < RuleTally::kKeptBad)
    tally.first_bad.push_back({t.cycle, t.verdict, t.text});
}

void CycleDigest::Add(const plant::CycleRecord& c, const std::vector<plant::CheckResult>& timing) {
  ++cycles_;
  if (c.complete && !c.cut_short) ++finished_;
  // The composite: complete cycles, per class, in cycle order (as summed before).
  if (lot_kg_.size() < c.lot_kg.size()) {
    lot_kg_.resize(c.lot_kg.size(), 0.0);
    sample_kg_.resize(c.lot_kg.size(), 0.0);
    expected_count_.resize(c.lot_kg.size(), 0.0);
  }
  if (c.complete) {
    for (std::size_t j = 0; j < c.lot_kg.size(); ++j) lot_kg_[j] += c.lot_kg[j];
    for (std::size_t j = 0; j < c.sample_kg.size() && j < sample_kg_.size(); ++j)
      sample_kg_[j] += c.sample_kg[j];
    for (std::size_t j = 0; j < c.expected_count.size() && j < expected_count_.size(); ++j)
      expected_count_[j] += c.expected_count[j];
  }
  const double n = static_cast<double>(c.increments.size()), kg = plant::Sum(c.sample_kg);
  increments_ += c.increments.size();
  total_sample_kg_ += kg;
  total_lot_kg_ += plant::Sum(c.lot_kg);
  if (n < inc_min_) fewest_cycle_ = c.cycle;
  inc_min_ = std::min(inc_min_, n);
  inc_max_ = std::max(inc_max_, n);
  inc_sum_ += n;
  kg_min_ = std::min(kg_min_, kg);
  kg_max_ = std::max(kg_max_, kg);
  kg_sum_ += kg;

  const bool empty = c.cut && c.increments.empty();
  plant::Verdict worst = plant::Verdict::kPass;
  std::set<std::string> seen;
  for (const auto& t : timing) {
    seen.insert(t.rule);
    if (Worse(t.verdict, worst)) worst = t.verdict;
    Count(t, c);
    if (t.verdict == plant::Verdict::kPass) continue;
    if (t.rule == kCountRule && empty) continue;
    timing_findings_.push_back(
        {t.verdict == plant::Verdict::kFail, {"timing", t.rule, -1, t.cycle, -1, t.text}});
  }
  // The per-cycle list adds the overflow checks to the timing checks.
  for (const auto& ch : c.checks) {
    if (seen.count(ch.rule)) continue;
    Count(ch, c);
    if (Worse(ch.verdict, worst)) worst = ch.verdict;
    if (ch.verdict == plant::Verdict::kPass) continue;
    cycle_findings_.push_back(
        {ch.verdict == plant::Verdict::kFail, {"rule", ch.rule, -1, ch.cycle, -1, ch.text}});
  }
  if (worst == plant::Verdict::kFail) ++timing_failed_;
  if (empty) {
    // Say why, from the timing checks of that cycle when one of them explains it.
    std::string why;
    for (const auto& t : timing) {
      if (t.verdict == plant::Verdict::kFail && t.rule != kCountRule)
        why += (why.empty() ? ": " : "; ") + t.text;
    }
    cycle_findings_.push_back({true,
                               {"increments", "no_increment", -1, c.cycle, -1,
                                "the vezin took no increment, nothing of this primary increment "
                                "was sampled" +
                                    why}});
  }
  if (rows_.size() <= kMaxRows) {
    rows_.push_back({c.cycle, c.increments.size(), kg, plant::Sum(c.lot_kg), worst, c.cut,
                     c.cut ? c.primary.start_s : 0.0, c.complete && !c.cut_short});
  }
}

CycleDigest DigestOf(const std::vector<plant::CycleRecord>& cycles,
                     const std::vector<plant::CheckResult>& timing_checks) {
  CycleDigest d;
  std::size_t t = 0;
  for (const auto& c : cycles) {
    std::vector<plant::CheckResult> mine;
    while (t < timing_checks.size() && timing_checks[t].cycle == c.cycle)
      mine.push_back(timing_checks[t++]);
    d.Add(c, mine);
  }
  return d;
}

}  // namespace sampleline::twin
