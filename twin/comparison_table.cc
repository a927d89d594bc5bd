#include "twin/comparison_table.h"

#include <functional>
#include <iomanip>
#include <optional>

#include "twin/labels.h"

namespace sampleline::twin {
namespace {

constexpr int kLabel = 22, kCol = 15;
const std::string kNone = "-";  // no value: never 0 or NaN

std::string Opt(const std::optional<double>& v, int digits) {
  return v ? Fixed(*v, digits) : kNone;
}

// One row of the class table: a label and one cell per class.
void ClassRow(const Comparison& c, std::ostream& out, const std::string& label,
              const std::function<std::string(const ClassComparison&)>& cell) {
  out << std::left << std::setw(kLabel) << label << std::right;
  for (const ClassComparison& k : c.classes) out << std::setw(kCol) << cell(k);
  out << "\n";
}

void PrintClassTable(const Comparison& c, std::ostream& out) {
  out << "Extraction per size class (%): the what-if minus the baseline, paired replicate by "
         "replicate\n";
  ClassRow(c, out, "", [](const ClassComparison& k) { return k.label; });
  const auto mean = [](const std::optional<plant::ReplicateStats>& s) {
    return s ? Fixed(s->mean, 2) : kNone;
  };
  ClassRow(c, out, "baseline mean", [&](const ClassComparison& k) { return mean(k.base); });
  ClassRow(c, out, "what-if mean", [&](const ClassComparison& k) { return mean(k.whatif); });
  const std::size_t replicates = c.classes.empty() ? 0 : c.classes.front().differences.size();
  if (replicates <= 12) {
    for (std::size_t i = 0; i < replicates; ++i) {
      ClassRow(c, out, "difference, rep. " + std::to_string(i + 1),
               [i](const ClassComparison& k) { return Opt(k.differences[i], 2); });
    }
  }
  const auto& d = [](const ClassComparison& k) -> const plant::PairedDifference& {
    return k.difference;
  };
  ClassRow(c, out, "mean difference", [&](const ClassComparison& k) { return Opt(d(k).mean, 2); });
  ClassRow(c, out, "95% lower limit", [&](const ClassComparison& k) { return Opt(d(k).low(), 2); });
  ClassRow(c, out, "95% upper limit",
           [&](const ClassComparison& k) { return Opt(d(k).high(), 2); });
  ClassRow(c, out, "sd of differences",
           [&](const ClassComparison& k) { return Opt(d(k).stddev, 2); });
  ClassRow(c, out, "p (two-sided)", [&](const ClassComparison& k) { return Opt(d(k).p_value, 4); });
  ClassRow(c, out, "significant at 5 %", [&](const ClassComparison& k) {
    const std::optional<bool> s = d(k).significant();
    return s ? std::string(*s ? "yes" : "no") : std::string("not estimable");
  });
  ClassRow(c, out, "replicates needed", [](const ClassComparison& k) {
    using Kind = plant::ReplicatesNeeded::Kind;
    return k.needed.kind == Kind::kMoreThan ? "> " + std::to_string(k.needed.n) : k.needed.Text();
  });
  out << "(replicates needed: to resolve a difference of " << Fixed(c.resolve_points, 1)
      << " points with 80 % power at 5 % two-sided, from the sd of the differences (exact "
         "noncentral t); not estimable: fewer than 2 pairs; any: the differences do not "
         "vary)\n";
}

void SideRow(std::ostream& out, const std::string& label, const std::string& base,
             const std::string& whatif) {
  out << "  " << std::left << std::setw(38) << label << std::right << std::setw(26) << base
      << std::setw(26) << whatif << "\n";
}

std::string SpreadText(const Spread& s, int digits) {
  if (!s.mean) return kNone;
  return Fixed(*s.mean, digits) + " (" + Fixed(*s.min, digits) + ".." + Fixed(*s.max, digits) + ")";
}

void PrintSides(const Comparison& c, std::ostream& out) {
  out << "Per cycle, mean (min..max) over every cycle:\n";
  SideRow(out, "", "baseline", "what-if");
  SideRow(out, "vezin increments", SpreadText(c.base.increments, 2),
          SpreadText(c.whatif.increments, 2));
  SideRow(out, "sample kg", SpreadText(c.base.sample_kg, 3), SpreadText(c.whatif.sample_kg, 3));
  SideRow(out, "head after vezin start s", SpreadText(c.base.head_margin_s, 2),
          SpreadText(c.whatif.head_margin_s, 2));
  SideRow(out, "tail before vezin stop s", SpreadText(c.base.tail_margin_s, 2),
          SpreadText(c.whatif.tail_margin_s, 2));
  out << "\nTiming checks (passed/warned/failed of cycles checked):\n";
  SideRow(out, "", "baseline", "what-if");
  const auto count = [](const RunSide& s, const std::string& rule) {
    for (const RuleCount& r : s.timing) {
      if (r.rule == rule) {
        return std::to_string(r.passed) + "/" + std::to_string(r.warned) + "/" +
               std::to_string(r.failed) + " of " + std::to_string(r.checked);
      }
    }
    return kNone;
  };
  std::vector<std::string> rules;
  for (const RunSide* s : {&c.base, &c.whatif})
    for (const RuleCount& r : s->timing)
      if (std::find(rules.begin(), rules.end(), r.rule) == rules.end()) rules.push_back(r.rule);
  for (const std::string& r : rules) SideRow(out, r, count(c.base, r), count(c.whatif, r));
  out << "\nSampling rules:\n";
  SideRow(out, "", "baseline", "what-if");
  const auto verdict = [](const RunSide& s, const std::string& rule) {
    for (const auto& r : s.rules)
      if (r.rule == rule) return std::string(plant::ToString(r.verdict));
    return kNone;
  };
  rules.clear();
  for (const RunSide* s : {&c.base, &c.whatif})
    for (const auto& r : s->rules)
      if (std::find(rules.begin(), rules.end(), r.rule) == rules.end()) rules.push_back(r.rule);
  for (const std::string& r : rules) SideRow(out, r, verdict(c.base, r), verdict(c.whatif, r));
}

}  // namespace

std::string NewFailuresLine(const Comparison& c) {
  if (c.new_failures.empty()) return "";
  std::string s = "WHAT-IF FAILS WHERE THE BASELINE PASSES: ";
  for (std::size_t i = 0; i < c.new_failures.size(); ++i) {
    const NewFailure& f = c.new_failures[i];
    s += (i ? ", " : "") + f.kind + " " + f.rule + " (" + std::to_string(f.count) + ")";
  }
  return s;
}

void PrintComparison(const Comparison& c, std::ostream& out) {
  const std::string first = NewFailuresLine(c);
  if (!first.empty()) out << first << "\n\n";
  out << "Compare: baseline " << c.base.scenario << " (" << c.base.source << ", pass model "
      << c.base.pass_model << ") with what-if " << c.whatif.scenario << " (" << c.whatif.source
      << ", pass model " << c.whatif.pass_model << "): " << c.base.replicates
      << " replicate(s) each, base seed " << c.base_seed
      << " for both (common random numbers: replicate i of both runs has the same seed and "
         "streams)\n";
  for (const std::string& note : c.notes) out << "Note: " << note << "\n";
  const UpstreamMatch& u = c.upstream;
  out << "Upstream of the change, cycle by cycle: primary increment identical in "
      << u.primary_identical << " of " << u.cycles << ", pile into the vezin feed identical in "
      << u.pile_identical << " of " << u.cycles << "\n\n";
  PrintClassTable(c, out);
  out << "\n";
  PrintSides(c, out);
  out << "\nVerdicts:\n  baseline: " << c.base.verdict.Headline()
      << "\n  what-if:  " << c.whatif.verdict.Headline() << "\n";
}

void PrintComparisonOverall(const Comparison& c, std::ostream& out) {
  const bool base = c.base.verdict.failed(), whatif = c.whatif.verdict.failed();
  if (!base && !whatif) {
    out << "Overall: pass: both runs passed every sampling rule and timing check\n";
    return;
  }
  out << "Overall: FAIL: "
      << (base && whatif ? "both runs failed"
          : base         ? "the baseline failed"
                         : "the what-if failed")
      << " (baseline " << c.base.verdict.overall() << ", what-if " << c.whatif.verdict.overall()
      << ")\n";
}

}  // namespace sampleline::twin
