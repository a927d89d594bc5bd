#include "twin/run_summary.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "plant_models/extraction.h"
#include "twin/labels.h"
#include "twin/summary_table.h"

namespace sampleline::twin {
namespace {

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
      << "  cycles with a failed timing check: " << failed << " of " << rows << "\n";
  PrintTotals(r, out);
}

void PrintTiming(const RunResults& r, std::ostream& out) {
  // By rule, in the order the checks come: how many cycles pass, and the failures.
  std::vector<std::string> order;
  std::map<std::string, std::pair<int, int>> tally;  // rule -> (passed or warned, total)
  std::map<std::string, plant::Verdict> worst;
  std::map<std::string, std::vector<std::string>> bad;
  std::map<std::string, int> bad_count;
  for (const auto& rep : r.replicates) {
    for (const RuleTally& t : rep.digest.timing_by_rule()) {
      if (!tally.count(t.rule)) order.push_back(t.rule);
      auto& n = tally[t.rule];
      n.first += t.passed;
      n.second += t.total;
      auto& w = worst.try_emplace(t.rule, plant::Verdict::kPass).first->second;
      if (static_cast<int>(t.worst) > static_cast<int>(w)) w = t.worst;
      bad_count[t.rule] += t.bad;
      for (const auto& b : t.first_bad)
        bad[t.rule].push_back(Where(rep.index, b.cycle) + plant::ToString(b.verdict) + ", " +
                              b.text);
    }
  }
  out << "Timing checks (cycles passed of cycles checked, all replicates):\n";
  for (const auto& rule : order) {
    const auto& t = tally[rule];
    out << "  " << std::left << std::setw(5) << plant::ToString(worst[rule]) << " " << std::setw(37)
        << rule << std::right << " " << t.first << "/" << t.second << "\n";
    const auto& lines = bad[rule];
    for (std::size_t k = 0; k < lines.size() && k < 3; ++k) out << "          " << lines[k] << "\n";
    const int more = bad_count[rule] - 3;
    if (more > 0) out << "          ... and " << more << " more (results.json)\n";
  }
}

void PrintRules(const RunResults& r, std::ostream& out) {
  if (!r.cutter_lines.empty()) {
    out << "The cutters where they meet the stream:\n";
    for (const auto& line : r.cutter_lines) out << "  " << line << "\n";
    out << "\n";
  }
  int passed = 0;
  for (const auto& c : r.rules) passed += c.verdict == plant::Verdict::kPass ? 1 : 0;
  out << "Sampling rules of the configuration (" << passed << " of " << r.rules.size()
      << " pass):\n";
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
  if (!verdict.warnings.empty()) {
    out << "\nWarnings:\n";
    for (const auto& w : verdict.warnings) {
      out << "  " << Where(w.replicate, w.cycle) << w.rule << ": " << w.text << "\n";
    }
  }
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
