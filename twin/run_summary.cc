#include "twin/run_summary.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "plant_models/extraction.h"
#include "twin/check_rates.h"
#include "twin/labels.h"
#include "twin/summary_table.h"

namespace sampleline::twin {
namespace {

constexpr std::size_t kWarningsPerRule = 3;

// "replicate 2, cycle 3: " (parts left out where they do not apply).
std::string Where(int replicate, int cycle) {
  std::string s;
  if (replicate >= 0) s += "replicate " + std::to_string(HumanNumber(replicate));
  if (cycle >= 0)
    s += std::string(s.empty() ? "" : ", ") + "cycle " + std::to_string(HumanNumber(cycle));
  return s.empty() ? s : s + ": ";
}

int CycleAlarms(const ReplicateRecord& rep, const CycleRow& c, const CycleRow* next) {
  // Alarms between this cycle's cut and the next one's (the last cycle: to the end).
  const double from = c.cut ? c.cut_s : 0.0;
  const double to =
      next != nullptr && next->cycle == c.cycle + 1 && next->cut ? next->cut_s : 1e300;
  int n = 0;
  for (const auto& a : rep.line.alarms) {
    const double t = a.time.seconds();
    const bool first = c.cycle == 0 && t < from;  // before the first cut counts to cycle 1
    if (a.severity != plant::Severity::kInfo && (first || (t >= from && t < to))) ++n;
  }
  return n;
}

// The whole run: increments, sample and primary increments over every cycle.
void PrintTotals(const RunResults& r, std::ostream& out) {
  std::size_t increments = 0;
  double sample = 0.0, lot = 0.0;
  for (const auto& rep : r.replicates) {
    increments += rep.digest.increments();
    sample += rep.digest.total_sample_kg();
    lot += rep.digest.total_lot_kg();
  }
  out << "  in all: " << increments << " vezin increments, " << Fixed(sample, 3)
      << " kg of sample from " << Fixed(lot, 2) << " kg of primary increments\n";
}

void PrintCycles(const RunResults& r, std::ostream& out) {
  int rows = 0;
  for (const auto& rep : r.replicates) rows += rep.digest.cycles();
  out << "Vezin increments and sample mass per cycle:\n";
  if (rows <= kMaxCycleRows) {
    static_assert(kMaxCycleRows <= static_cast<int>(CycleDigest::kMaxRows));
    out << "  replicate  cycle  increments  sample kg  primary increment kg  timing  alarms\n";
    for (const auto& rep : r.replicates) {
      const auto& kept = rep.digest.rows();
      for (std::size_t k = 0; k < kept.size(); ++k) {
        const CycleRow& c = kept[k];
        const CycleRow* next = k + 1 < kept.size() ? &kept[k + 1] : nullptr;
        out << std::setw(11) << HumanNumber(rep.index) << std::setw(7) << HumanNumber(c.cycle)
            << std::setw(12) << c.increments << std::setw(11) << Fixed(c.sample_kg, 3)
            << std::setw(22) << Fixed(c.lot_kg, 2) << std::setw(8) << plant::ToString(c.timing)
            << std::setw(8) << CycleAlarms(rep, c, next) << (c.finished ? "" : "  (cut short)")
            << "\n";
      }
    }
    PrintTotals(r, out);
    return;
  }
  // Many cycles: the spread, then the cycles that did not pass.
  double inc_min = 1e300, inc_max = 0, inc_sum = 0, kg_min = 1e300, kg_max = 0, kg_sum = 0;
  int failed = 0;
  for (const auto& rep : r.replicates) {
    const CycleDigest& d = rep.digest;
    if (d.cycles() == 0) continue;
    inc_min = std::min(inc_min, d.increments_min());
    inc_max = std::max(inc_max, d.increments_max());
    inc_sum += d.increments_sum();
    kg_min = std::min(kg_min, d.sample_kg_min());
    kg_max = std::max(kg_max, d.sample_kg_max());
    kg_sum += d.sample_kg_sum();
    failed += d.cycles_failing_timing();
  }
  out << "  " << rows << " cycles (" << r.replicates.size() << " replicate(s))\n"
      << "  increments per cycle: min " << Fixed(inc_min, 0) << ", mean "
      << Fixed(inc_sum / rows, 2) << ", max " << Fixed(inc_max, 0) << "\n"
      << "  sample kg per cycle:  min " << Fixed(kg_min, 3) << ", mean " << Fixed(kg_sum / rows, 3)
      << ", max " << Fixed(kg_max, 3) << "\n"
      << "  cycles with a failed check: " << failed << " of " << rows << "\n";
  PrintTotals(r, out);
}

// "margin -1.506 / 0.203 / 1.497 s" (min / 5 % / median), or "" for a rule without one.
std::string MarginText(const CheckRate& c) {
  if (!c.margin_min) return "";
  const int digits = c.unit == "increments" ? 0 : 3;
  return "margin " + Fixed(*c.margin_min, digits) + " / " + Fixed(*c.margin_p5, digits) + " / " +
         Fixed(*c.margin_median, digits) + " " + c.unit;
}

void PrintTiming(const RunResults& r, std::ostream& out) {
  // By rule, in the order the checks come: the counts, the failure rate with its interval,
  // the margin's spread and the worst failure; then the first cycles that did not pass.
  const CheckRates rates = CycleCheckRates(r);
  out << "Checks of every cycle (" << CountsText(rates.total) << ", all replicates; per check: "
      << "pass/warn/fail of cycles checked, failure rate with its 95 % interval, margin "
         "min / 5 % / median):\n";
  for (const CheckRate& c : rates.by_rule) {
    const CheckCounts& n = c.counts;
    out << "  " << std::left << std::setw(5) << plant::ToString(n.worst()) << " " << std::setw(37)
        << c.rule << std::right << " " << n.passed << "/" << n.warned << "/" << n.failed << " of "
        << n.checked << ", fails " << RateText(c.rate);
    const std::string margin = MarginText(c);
    if (!margin.empty()) out << ", " << margin;
    out << "\n";
    if (c.worst_failure) out << "          worst: " << WorstFailureText(c) << "\n";
    for (std::size_t k = 0; k < c.first_bad.size() && k < RuleTally::kKeptBad; ++k) {
      const CheckExample& b = c.first_bad[k];
      out << "          " << Where(b.replicate, b.cycle) << plant::ToString(b.verdict) << ", "
          << b.text << "\n";
    }
    const int more = n.warned + n.failed - static_cast<int>(RuleTally::kKeptBad);
    if (more > 0) out << "          ... and " << more << " more (results.json, report.html)\n";
  }
}

void PrintRules(const RunResults& r, std::ostream& out) {
  if (!r.cutter_lines.empty()) {
    out << "The cutters where they meet the stream:\n";
    for (const auto& line : r.cutter_lines) out << "  " << line << "\n";
    out << "\n";
  }
  out << "Sampling rules of the configuration (" << CountsText(CountVerdicts(r.rules)) << "):\n";
  for (const auto& c : r.rules) {
    out << "  " << std::left << std::setw(5) << plant::ToString(c.verdict) << " " << std::setw(37)
        << c.rule << std::right << " " << c.text << "\n";
  }
}

void PrintAlarms(const RunResults& r, std::ostream& out) {
  std::size_t n = 0;
  for (const auto& rep : r.replicates) n += rep.line.alarms.size();
  out << "Alarms and events (" << n << "):" << (n == 0 ? " none" : "") << "\n";
  constexpr std::size_t kMax = 20;
  std::size_t shown = 0;
  for (const auto& rep : r.replicates) {
    for (const auto& a : rep.line.alarms) {
      if (shown++ >= kMax) continue;
      out << "  replicate " << HumanNumber(rep.index) << "  t = " << std::setw(9)
          << Fixed(a.time.seconds(), 3) << " s  " << std::left << std::setw(8)
          << plant::ToString(a.severity) << std::right << " " << a.rule << ": " << a.text << "\n";
    }
  }
  if (shown > kMax) out << "  ... and " << shown - kMax << " more (results.json, report.html)\n";
}

void PrintComposites(const RunResults& r, std::ostream& out) {
  // Only runs that passed a change-over: a short run's one composite is its sample.
  bool any = false;
  for (const auto& rep : r.replicates)
    for (const auto& c : rep.line.lab_composites) any = any || c.taken;
  if (!any) return;
  out << "\nLab composites (the collector changed every "
      << Fixed(r.replicates.front().line.lab_composites.front().end_s -
                   r.replicates.front().line.lab_composites.front().start_s,
               0)
      << " s; results.json lab_composites):\n";
  for (const auto& rep : r.replicates) {
    int taken = 0;
    double lo = 1e300, hi = 0, held = 0, overflow = 0;
    for (const auto& c : rep.line.lab_composites) {
      const double kg = plant::Sum(c.kg);
      overflow += plant::Sum(c.overflow_kg);
      if (!c.taken) {
        held = kg;
        continue;
      }
      ++taken;
      lo = std::min(lo, kg);
      hi = std::max(hi, kg);
    }
    out << "  replicate " << HumanNumber(rep.index) << ": " << taken << " taken away, "
        << (taken > 0 ? Fixed(lo, 3) + " to " + Fixed(hi, 3) + " kg each" : std::string("-"))
        << "; " << Fixed(held, 3) << " kg in the collector at the end; " << Fixed(overflow, 3)
        << " kg overflowed\n";
  }
}

// Per rule how many, then the first few of each: a long run warns in every cycle, and every
// warning is in results.json and the report.
void PrintWarnings(const RunVerdict& verdict, std::ostream& out) {
  if (verdict.warnings.empty()) return;
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Finding*>> by_rule;
  for (const Finding& w : verdict.warnings) {
    if (!by_rule.contains(w.rule)) order.push_back(w.rule);
    by_rule[w.rule].push_back(&w);
  }
  out << "\nWarnings (" << verdict.warnings.size() << "; the first " << kWarningsPerRule
      << " of each rule, all in results.json and report.html):\n";
  for (const std::string& rule : order) {
    const auto& list = by_rule[rule];
    out << "  " << rule << ": " << list.size() << "\n";
    for (std::size_t k = 0; k < list.size() && k < kWarningsPerRule; ++k)
      out << "    " << Where(list[k]->replicate, list[k]->cycle) << list[k]->text << "\n";
    if (list.size() > kWarningsPerRule)
      out << "    ... and " << list.size() - kWarningsPerRule << " more\n";
  }
}

}  // namespace

void PrintRunSummary(const RunResults& r, const RunVerdict& verdict, std::ostream& out) {
  out << "Scenario " << r.scenario << " (" << r.source << "): pass model " << r.pass_model << ", "
      << r.replicates.size() << " replicate(s) x " << r.cycles << " cycle(s), seed " << r.base_seed
      << ", sampleline " << r.version << "\n\n";
  PrintCycles(r, out);
  out << "\n";
  PrintSummaryTable(r, out);
  out << "\n";
  PrintTiming(r, out);
  out << "\n";
  PrintRules(r, out);
  out << "\n";
  PrintAlarms(r, out);
  PrintComposites(r, out);
  PrintWarnings(verdict, out);
}

void PrintOverall(const RunVerdict& verdict, std::ostream& out, const std::string& partial) {
  constexpr std::size_t kMax = 12;
  for (std::size_t k = 0; k < verdict.failures.size() && k < kMax; ++k) {
    const Finding& f = verdict.failures[k];
    out << "  FAIL " << Where(f.replicate, f.cycle);
    if (f.time_s >= 0) out << "t = " << Fixed(f.time_s, 3) << " s, ";
    out << f.rule << ": " << f.text << "\n";
  }
  if (verdict.failures.size() > kMax)
    out << "  ... and " << verdict.failures.size() - kMax << " more failure(s) (results.json)\n";
  out << "Overall: ";
  if (!partial.empty()) out << "PARTIAL: " << partial << "; of what completed, ";
  out << verdict.Headline() << "\n";
}

}  // namespace sampleline::twin
