#include "twin/comparison.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "twin/labels.h"

namespace sampleline::twin {
namespace {

// Min, mean and max of the values `get` gives over every recorded cycle.
template <class Get>
Spread SpreadOf(const CycleFigureRecorder& recorded, Get get) {
  Spread s;
  double sum = 0.0;
  int n = 0;
  for (const auto& replicate : recorded.replicates()) {
    for (const CycleFigures& c : replicate) {
      const std::optional<double> v = get(c);
      if (!v) continue;
      s.min = std::min(s.min.value_or(*v), *v);
      s.max = std::max(s.max.value_or(*v), *v);
      sum += *v;
      ++n;
    }
  }
  if (n > 0) s.mean = sum / n;
  return s;
}

// The runs' checks of every cycle as check_rates.h counts them (the terminal, the report and
// results.json count the same).
std::vector<RuleCount> TimingCounts(const CheckRates& rates, int* failed) {
  std::vector<RuleCount> counts;
  for (const CheckRate& c : rates.by_rule) {
    counts.push_back({c.rule, c.counts.passed, c.counts.warned, c.counts.failed, c.counts.checked});
  }
  *failed = rates.total.failed;
  return counts;
}

RunSide SideOf(const RunResults& r, const CycleFigureRecorder& cycles) {
  RunSide s;
  s.scenario = r.scenario;
  s.source = r.source;
  s.pass_model = r.pass_model;
  s.fingerprint = r.fingerprint;
  s.replicates = static_cast<int>(r.replicates.size());
  for (const auto& rep : cycles.replicates()) s.cycles += static_cast<int>(rep.size());
  s.increments = SpreadOf(cycles, [](const CycleFigures& c) {
    return std::optional<double>(static_cast<double>(c.increments));
  });
  s.sample_kg =
      SpreadOf(cycles, [](const CycleFigures& c) { return std::optional<double>(c.sample_kg); });
  s.head_margin_s = SpreadOf(cycles, [](const CycleFigures& c) { return c.head_margin_s(); });
  s.tail_margin_s = SpreadOf(cycles, [](const CycleFigures& c) { return c.tail_margin_s(); });
  s.verdict = JudgeRun(r);
  s.timing = TimingCounts(s.verdict.cycle_checks, &s.timing_failed);
  s.rules = r.rules;
  s.rules_failed = CountVerdicts(r.rules).failed;
  return s;
}

std::vector<ClassComparison> ClassesOf(const RunResults& base, const RunResults& whatif,
                                       double resolve_points) {
  std::vector<ClassComparison> classes;
  const std::size_t pairs = std::min(base.replicates.size(), whatif.replicates.size());
  for (std::size_t j = 0; j < base.class_sizes_mm.size(); ++j) {
    ClassComparison c;
    c.label = ClassLabel(base.class_sizes_mm[j]);
    if (j < base.class_stats.size()) c.base = base.class_stats[j].stats;
    if (j < whatif.class_stats.size()) c.whatif = whatif.class_stats[j].stats;
    std::vector<double> b, w;
    for (std::size_t i = 0; i < pairs; ++i) {
      const plant::Extraction& eb = base.replicates[i].composite_pct;
      const plant::Extraction& ew = whatif.replicates[i].composite_pct;
      if (j < eb.size() && j < ew.size() && eb[j] && ew[j]) {
        b.push_back(*eb[j]);
        w.push_back(*ew[j]);
        c.differences.emplace_back(*ew[j] - *eb[j]);
      } else {
        c.differences.emplace_back(std::nullopt);
      }
    }
    c.difference = plant::ComparePaired(b, w);
    c.needed = plant::ReplicatesToResolve(resolve_points, c.difference.stddev, kCompareAlpha,
                                          kComparePower);
    classes.push_back(std::move(c));
  }
  return classes;
}

// The (kind, rule) pairs the what-if fails and the baseline does not, in the what-if's
// order of findings.
std::vector<NewFailure> NewFailures(const RunVerdict& base, const RunVerdict& whatif) {
  std::map<std::pair<std::string, std::string>, bool> base_fails;
  for (const Finding& f : base.failures) base_fails[{f.kind, f.rule}] = true;
  std::vector<NewFailure> found;
  std::map<std::pair<std::string, std::string>, std::size_t> at;
  for (const Finding& f : whatif.failures) {
    const std::pair<std::string, std::string> key{f.kind, f.rule};
    if (base_fails.contains(key)) continue;
    if (!at.contains(key)) {
      at[key] = found.size();
      found.push_back({f.kind, f.rule, 0, f.text});
    }
    ++found[at[key]].count;
  }
  return found;
}

UpstreamMatch Upstream(const CycleFigureRecorder& base, const CycleFigureRecorder& whatif) {
  UpstreamMatch m;
  const std::size_t replicates = std::min(base.replicates().size(), whatif.replicates().size());
  for (std::size_t i = 0; i < replicates; ++i) {
    const auto& b = base.replicates()[i];
    const auto& w = whatif.replicates()[i];
    for (std::size_t k = 0; k < std::min(b.size(), w.size()); ++k) {
      ++m.cycles;
      // Bit for bit: common random numbers give the very same numbers, not close ones.
      if (b[k].primary_cut_s == w[k].primary_cut_s && b[k].lot_kg == w[k].lot_kg)
        ++m.primary_identical;
      if (b[k].pile_head_s == w[k].pile_head_s && b[k].pile_tail_s == w[k].pile_tail_s)
        ++m.pile_identical;
    }
  }
  return m;
}

}  // namespace

bool SameClassSizes(const std::vector<double>& a_mm, const std::vector<double>& b_mm) {
  if (a_mm.size() != b_mm.size()) return false;
  for (std::size_t j = 0; j < a_mm.size(); ++j) {
    // 6.3 mm read from a file (6.3 x 1e-3 m) and the default 0.0063 m differ in the last
    // bit: a size is the same to a nanometre.
    if (std::abs(a_mm[j] - b_mm[j]) > 1e-6) return false;
  }
  return true;
}

Comparison CompareRuns(const RunResults& base, const CycleFigureRecorder& base_cycles,
                       const RunResults& whatif, const CycleFigureRecorder& whatif_cycles,
                       double resolve_points) {
  if (!SameClassSizes(base.class_sizes_mm, whatif.class_sizes_mm)) {
    throw std::invalid_argument(
        "compare: " + whatif.source + " has other size classes than " + base.source +
        " (material.classes): a paired difference needs the same classes in both");
  }
  Comparison c;
  c.resolve_points = resolve_points;
  c.base_seed = base.base_seed;
  c.classes = ClassesOf(base, whatif, resolve_points);
  c.base = SideOf(base, base_cycles);
  c.whatif = SideOf(whatif, whatif_cycles);
  c.new_failures = NewFailures(c.base.verdict, c.whatif.verdict);
  c.upstream = Upstream(base_cycles, whatif_cycles);
  return c;
}

}  // namespace sampleline::twin
