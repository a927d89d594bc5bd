#include "twin/sweep_summary.h"

#include <algorithm>
#include <cstdio>

#include "scenarios/scenario.h"
#include "twin/sweep_point.h"

namespace sampleline::twin {
namespace {

std::string ValueLabel(const std::string& key, double value) {
  const std::string unit = ParameterUnit(key);
  return SweepValueText(value) + (unit.empty() ? "" : " " + unit);
}

std::string Percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", 100.0 * share);
  return text;
}

// "timing RULE" or "sampling rule RULE": one check's name across points.
std::string CheckName(const SweepCheckTally& t) {
  return (t.kind == "rule" ? "sampling rule " : "timing ") + t.rule;
}

// The checks that fail at every point of a sweep of more than one point, in the first
// point's order.
std::vector<std::string> FailingEverywhere(const SweepOutcome& outcome) {
  std::vector<std::string> names;
  if (outcome.verdicts.size() < 2) return names;
  for (const SweepCheckTally* t : outcome.verdicts.front().FailedChecks()) {
    const std::string name = CheckName(*t);
    const bool everywhere =
        std::all_of(outcome.verdicts.begin(), outcome.verdicts.end(), [&name](const auto& v) {
          const auto failed = v.FailedChecks();
          return std::any_of(failed.begin(), failed.end(),
                             [&name](const SweepCheckTally* x) { return CheckName(*x) == name; });
        });
    if (everywhere) names.push_back(name);
  }
  return names;
}

// Point k's failures but those in `skip`: the failed checks' descriptions and the other
// failures (alarms, cycles without increment, errors).
std::vector<std::string> FailuresOf(const SweepPointVerdict& v,
                                    const std::vector<std::string>& skip) {
  std::vector<std::string> out;
  for (const SweepCheckTally* t : v.FailedChecks()) {
    if (std::find(skip.begin(), skip.end(), CheckName(*t)) == skip.end())
      out.push_back(DescribeFailedCheck(*t));
  }
  out.insert(out.end(), v.other_failures.begin(), v.other_failures.end());
  return out;
}

std::string Joined(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

std::string Checks(std::size_t n) { return std::to_string(n) + (n == 1 ? " check" : " checks"); }

}  // namespace

std::string SweepPointLabel(const SweepOutcome& outcome, std::size_t k) {
  std::string label = outcome.parameter + " " + ValueLabel(outcome.parameter, outcome.values[k]);
  if (!outcome.parameter_2.empty())
    label +=
        ", " + outcome.parameter_2 + " " + ValueLabel(outcome.parameter_2, outcome.values_2[k]);
  return label;
}

std::string DescribeFailedCheck(const SweepCheckTally& t) {
  if (t.kind == "rule") return "sampling rule " + t.rule + " failed";
  return "timing " + t.rule + " failed " + std::to_string(t.failed) + " of " +
         std::to_string(t.checked) + " cycles (" + Percent(t.rate.rate()) + " %; 95 % interval " +
         Percent(t.rate.lower) + "-" + Percent(t.rate.upper) + " %)";
}

std::vector<std::string> SweepVerdictLines(const SweepOutcome& outcome) {
  const std::size_t n = outcome.verdicts.size();
  const int failed = outcome.FailedPoints();
  if (failed == 0)
    return {"all " + std::to_string(n) + " points pass every timing check and sampling rule"};
  std::vector<std::string> lines;
  const std::vector<std::string> everywhere = FailingEverywhere(outcome);
  const std::string swept =
      outcome.parameter + (outcome.parameter_2.empty() ? "" : " or " + outcome.parameter_2);
  std::string head = std::to_string(failed) + " of " + std::to_string(n) + " points fail";
  if (!everywhere.empty()) {
    lines.push_back(head);
    lines.push_back("  at every point: " + Joined(everywhere, ", ") + " (no value of " + swept +
                    " in the sweep clears it)");
  }
  // The points that fail besides what fails everywhere, with how many checks each.
  std::vector<std::string> named;
  std::vector<std::size_t> failing;
  for (std::size_t k = 0; k < n; ++k) {
    const std::vector<std::string> f = FailuresOf(outcome.verdicts[k], everywhere);
    if (f.empty()) continue;
    failing.push_back(k);
    const std::string label = SweepPointLabel(outcome, k);
    // One parameter: the key once, then the values ("vezin.delay_s 125 s, 130 s").
    const bool short_label = outcome.parameter_2.empty() && !named.empty();
    named.push_back((short_label ? ValueLabel(outcome.parameter, outcome.values[k]) : label) +
                    " (" + Checks(f.size()) + ")");
  }
  if (everywhere.empty()) {
    lines.push_back(head + ": " + Joined(named, outcome.parameter_2.empty() ? ", " : "; "));
  } else if (failing.empty()) {
    lines.push_back("  besides it, every point passes");
  } else {
    lines.push_back("  besides it, " + std::to_string(failing.size()) + " of " + std::to_string(n) +
                    " points fail: " + Joined(named, outcome.parameter_2.empty() ? ", " : "; "));
  }
  for (const std::size_t k : failing) {
    lines.push_back("  " + SweepPointLabel(outcome, k) + ": " +
                    Joined(FailuresOf(outcome.verdicts[k], everywhere), "; "));
  }
  return lines;
}

}  // namespace sampleline::twin
