#include "twin/verdict.h"

#include <cstdio>
#include <map>

#include "twin/labels.h"

namespace sampleline::twin {
namespace {

std::string Plural(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string Param(const RunResults& r, const std::string& key) {
  for (const auto& p : r.parameters)
    if (p.key == key) return p.value;
  return "";
}

}  // namespace

std::string IdenticalReplicatesReason(const RunResults& r) {
  if (r.replicates.size() < 2) return "";
  const plant::Extraction& first = r.replicates.front().composite_pct;
  bool any = false;
  for (const auto& e : first) any = any || e.has_value();
  if (!any) return "";
  for (const auto& rep : r.replicates) {
    if (rep.composite_pct != first) return "";
  }
  const bool steady = (Param(r, "feed.rate_fluctuation_pct") == "0" ||
                       Param(r, "feed.rate_fluctuation_pct").empty()) &&
                      (Param(r, "feed.composition_drift_pct") == "0" ||
                       Param(r, "feed.composition_drift_pct").empty());
  std::string why = "the " + std::to_string(r.replicates.size()) +
                    " replicates gave identical extractions, so the 95 % half-width of 0 "
                    "says nothing about the spread";
  // Each replicate draws its own pile unless the key is 0 (plant_models/pile/pile_realisation.h).
  const bool mean_pile = Param(r, "belts.segregation.pile_overdispersion") == "0";
  if (r.pass_model == "geometric" && steady && mean_pile) {
    why +=
        ": the geometric pass model is deterministic, the feed is steady "
        "(feed.rate_fluctuation_pct and feed.composition_drift_pct are 0) and every replicate "
        "discharges the mean pile (belts.segregation.pile_overdispersion is 0); run the "
        "particle stage (--pass-model dem), give the feed a fluctuation or draw the pile";
  }
  return why;
}

RunVerdict JudgeRun(const RunResults& r) {
  RunVerdict v;
  auto add = [&v](bool fail, const Finding& f) { (fail ? v.failures : v.warnings).push_back(f); };
  for (const auto& c : r.rules) {
    if (c.verdict == plant::Verdict::kPass) continue;
    add(c.verdict == plant::Verdict::kFail, {"rule", c.rule, -1, -1, -1, c.text});
  }
  for (const auto& rep : r.replicates) {
    // An interrupted replicate is no failure of the plant: the results say what it missed
    // (run_partial.h).
    if (!rep.error.empty() && !rep.interrupted) {
      add(true, {"error", "run_error", rep.index, -1, rep.line.stats.end_time.seconds(),
                 "stopped at " + std::to_string(rep.line.stats.end_time.seconds()) +
                     " s simulated: " + rep.error});
    }
    // Gathered as the cycles retired (cycle_digest.h): the timing checks, then the
    // per-cycle checks and the cycles without an increment.
    for (const auto* list : {&rep.digest.timing_findings(), &rep.digest.cycle_findings()}) {
      for (const CycleFinding& f : *list) {
        Finding found = f.finding;
        found.replicate = rep.index;
        add(f.fail, found);
      }
    }
    for (const auto& a : rep.line.alarms) {
      const bool error =
          a.severity == plant::Severity::kAlarm || a.severity == plant::Severity::kCritical;
      if (a.severity == plant::Severity::kInfo) continue;
      int cycle = -1;
      for (const auto& [k, x] : a.figures)
        if (k == "cycle") cycle = static_cast<int>(x);
      add(error, {"alarm", a.rule, rep.index, cycle, a.time.seconds(),
                  std::string(plant::ToString(a.severity)) + ": " + a.text});
    }
  }
  v.cycle_checks = CycleCheckRates(r);
  const std::string same = IdenticalReplicatesReason(r);
  if (!same.empty()) add(false, {"replicates", "identical_replicates", -1, -1, -1, same});
  return v;
}

namespace {

// "7 of 5400 cycle checks failed, in 7 of 600 cycles: 1.17 % (95 % CI ...); worst RULE, ..."
// (the rule whose worst failure lost the most material, then had the lowest margin).
std::string CycleChecksText(const CheckRates& rates) {
  if (rates.total.failed == 0) return "";
  const CheckRate* worst = nullptr;
  for (const CheckRate& c : rates.by_rule) {
    if (!c.worst_failure) continue;
    const WorstFailure& w = *c.worst_failure;
    if (worst == nullptr || IsWorseFailure(w.lost_kg, w.margin, worst->worst_failure->lost_kg,
                                           worst->worst_failure->margin))
      worst = &c;
  }
  std::string s = std::to_string(rates.total.failed) + " of " +
                  Plural(rates.total.checked, "cycle check", "cycle checks") + " failed, in " +
                  std::to_string(rates.cycles_failed) + " of " +
                  Plural(rates.cycles, "cycle", "cycles") + ": " + RateText(rates.cycle_rate);
  if (worst != nullptr) s += "; worst " + worst->rule + ", " + WorstFailureText(*worst);
  return s;
}

}  // namespace

std::string RunVerdict::Headline() const {
  std::map<std::string, std::size_t> count;
  for (const auto& f : failures) {
    // A per-cycle rule check (cutter overflow) is a cycle check, counted below.
    if (f.kind == "rule" && f.cycle >= 0) continue;
    ++count[f.kind];
  }
  auto part = [&count](const std::string& kind, const std::string& one, const std::string& many) {
    const auto it = count.find(kind);
    return it == count.end() ? std::string() : Plural(it->second, one, many);
  };
  std::string s;
  for (const std::string& p :
       {part("rule", "sampling rule failed", "sampling rules failed"),
        CycleChecksText(cycle_checks),
        part("increments", "cycle took no increment", "cycles took no increment"),
        part("alarm", "alarm", "alarms"),
        part("error", "replicate stopped on an error", "replicates stopped on an error")}) {
    if (!p.empty()) s += (s.empty() ? "" : ", ") + p;
  }
  const std::string warn =
      warnings.empty() ? "" : " (" + Plural(warnings.size(), "warning", "warnings") + ")";
  if (failed()) return "FAIL: " + s + warn;
  return "pass: every sampling rule and timing check passed, no alarm" + warn;
}

}  // namespace sampleline::twin
