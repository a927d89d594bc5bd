#include "twin/sweep_tables.h"

#include <algorithm>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "twin/atomic_file.h"
#include "twin/labels.h"
#include "twin/sweep_point.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

json TallyJson(const SweepCheckTally& t) {
  return {{"kind", t.kind},
          {"rule", t.rule},
          {"checked", t.checked},
          {"failed", t.failed},
          {"warned", t.warned},
          {"failure_rate", t.rate.rate()},
          {"failure_rate_low95", t.rate.lower},
          {"failure_rate_high95", t.rate.upper}};
}

json VerdictJson(const SweepPointVerdict& v) {
  json failed = json::array(), timing = json::array();
  for (const SweepCheckTally* t : v.FailedChecks()) failed.push_back(t->kind + " " + t->rule);
  for (const SweepCheckTally& t : v.timing) timing.push_back(TallyJson(t));
  return {{"overall", v.failed ? "fail" : "pass"},
          {"headline", v.headline},
          {"failed_checks", failed},
          {"other_failures", v.other_failures},
          {"timing", timing}};
}

// Every timing rule any point checked, in the order they first appear.
std::vector<std::string> TimingRules(const SweepOutcome& outcome) {
  std::vector<std::string> rules;
  for (const SweepPointVerdict& v : outcome.verdicts) {
    for (const SweepCheckTally& t : v.timing) {
      if (std::find(rules.begin(), rules.end(), t.rule) == rules.end()) rules.push_back(t.rule);
    }
  }
  return rules;
}

// "rule 4/4;rule 2/4": the tallies whose count `of` is not 0, with it over the checked.
template <class Of>
std::string Listed(const std::vector<SweepCheckTally>& tallies, Of of, bool with_counts) {
  std::string out;
  for (const SweepCheckTally& t : tallies) {
    if (of(t) == 0) continue;
    if (!out.empty()) out += ';';
    out += t.rule;
    if (with_counts) {
      out += ' ';
      out += std::to_string(of(t));
      out += '/';
      out += std::to_string(t.checked);
    }
  }
  return out;
}

std::string Optional(const std::optional<double>& x) {
  return x ? std::to_string(*x) : std::string();
}

void CsvHeader(const SweepOutcome& outcome, const std::vector<std::string>& timing_rules,
               std::ostream& csv) {
  csv << "parameter,value";
  if (!outcome.parameter_2.empty()) csv << ",parameter_2,value_2";
  for (const double d : outcome.points.front().class_sizes_mm) {
    for (const char* k : {"mean_pct", "std_pct", "variance", "ci95_half_pct"})
      csv << "," << k << " " << ClassLabel(d);
  }
  csv << ",rules_failed,rules_warned,verdict,failed_checks,timing_failed,timing_warned";
  for (const std::string& rule : timing_rules) {
    for (const char* k :
         {"failed", "checked", "failure_rate", "failure_rate_low95", "failure_rate_high95"})
      csv << "," << k << " " << rule;
  }
  csv << "\n";
}

// Point k's row: values, class statistics, rules, verdict, each timing rule's rate.
void CsvRow(const SweepOutcome& outcome, std::size_t k,
            const std::vector<std::string>& timing_rules, std::ostream& csv) {
  const RunResults& p = outcome.points[k];
  const SweepPointVerdict& v = outcome.verdicts[k];
  csv << outcome.parameter << "," << SweepValueText(outcome.values[k]);
  if (!outcome.parameter_2.empty())
    csv << "," << outcome.parameter_2 << "," << SweepValueText(outcome.values_2[k]);
  for (const ClassStats& c : p.class_stats) {
    if (!c.stats) {
      csv << ",,,,";
      continue;
    }
    csv << "," << c.stats->mean << "," << Optional(c.stats->stddev) << ","
        << Optional(c.stats->variance) << "," << Optional(c.stats->half_width);
  }
  csv << ","
      << Listed(
             v.rules, [](const SweepCheckTally& t) { return t.failed; }, false)
      << ","
      << Listed(
             v.rules, [](const SweepCheckTally& t) { return t.warned; }, false)
      << "," << (v.failed ? "fail" : "pass") << "," << v.FailedChecks().size() << ","
      << Listed(
             v.timing, [](const SweepCheckTally& t) { return t.failed; }, true)
      << ","
      << Listed(
             v.timing, [](const SweepCheckTally& t) { return t.warned; }, true);
  for (const std::string& rule : timing_rules) {
    const auto t = std::find_if(v.timing.begin(), v.timing.end(),
                                [&rule](const SweepCheckTally& x) { return x.rule == rule; });
    if (t == v.timing.end()) {
      csv << ",,,,,";
      continue;
    }
    csv << "," << t->failed << "," << t->checked << "," << t->rate.rate() << "," << t->rate.lower
        << "," << t->rate.upper;
  }
  csv << "\n";
}

json PointJson(const SweepOutcome& outcome, std::size_t k) {
  const RunResults& p = outcome.points[k];
  json row;
  row["parameter"] = outcome.parameter;
  row["value"] = outcome.values[k];
  if (!outcome.parameter_2.empty()) {
    row["parameter_2"] = outcome.parameter_2;
    row["value_2"] = outcome.values_2[k];
  }
  row["folder"] = outcome.point_names[k];
  row["verdict"] = VerdictJson(outcome.verdicts[k]);
  auto opt = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
  json stats = json::array();
  for (std::size_t j = 0; j < p.class_stats.size(); ++j) {
    const auto& s = p.class_stats[j].stats;
    if (!s) {
      stats.push_back(nullptr);
      continue;
    }
    stats.push_back({{"size_mm", p.class_sizes_mm[j]},
                     {"mean_pct", s->mean},
                     {"std_pct", opt(s->stddev)},
                     {"variance", opt(s->variance)},
                     {"ci95_half_pct", opt(s->half_width)}});
  }
  row["statistics"] = stats;
  json rules = json::array();
  for (const auto& c : p.rules)
    rules.push_back({{"rule", c.rule}, {"verdict", plant::ToString(c.verdict)}, {"text", c.text}});
  row["rules"] = rules;
  return row;
}

}  // namespace

void WriteSweepTables(const SweepOutcome& outcome, const std::filesystem::path& dir) {
  const std::vector<std::string> timing_rules = TimingRules(outcome);
  std::ostringstream csv;
  csv << std::setprecision(10);
  CsvHeader(outcome, timing_rules, csv);
  json rows = json::array(), timing = json::array();
  for (std::size_t k = 0; k < outcome.points.size(); ++k) {
    CsvRow(outcome, k, timing_rules, csv);
    rows.push_back(PointJson(outcome, k));
    json t = json::array();
    for (const auto& rep : outcome.points[k].replicates) t.push_back(rep.wall_seconds);
    timing.push_back({{"value", outcome.values[k]}, {"replicate_wall_s", t}});
    if (!outcome.parameter_2.empty()) timing.back()["value_2"] = outcome.values_2[k];
  }
  WriteFileAtomically(
      dir / "sweep.json",
      json({{"sweep", outcome.name}, {"points_failed", outcome.FailedPoints()}, {"points", rows}})
              .dump(1) +
          "\n");
  WriteFileAtomically(dir / "sweep.csv", csv.str());
  WriteFileAtomically(dir / "timing.json", json({{"sweep", outcome.name},
                                                 {"wall_s", outcome.wall_seconds},
                                                 {"points_run", outcome.ran},
                                                 {"points_resumed", outcome.resumed},
                                                 {"points", timing}})
                                                   .dump(1) +
                                               "\n");
}

}  // namespace sampleline::twin
