#include "twin/sweep_report.h"

#include <cmath>

#include "scenarios/scenario.h"
#include "twin/atomic_file.h"
#include "twin/labels.h"
#include "twin/report.h"
#include "twin/sweep_summary.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json Optional(const std::optional<double>& v) { return v ? Finite(*v) : json(nullptr); }

json ClassStatsJson(const RunResults& r) {
  json a = json::array();
  for (const ClassStats& cs : r.class_stats) {
    if (!cs.stats) {
      a.push_back(nullptr);
      continue;
    }
    const plant::ReplicateStats& s = *cs.stats;
    a.push_back({{"mean", Finite(s.mean)},
                 {"half", Optional(s.half_width)},
                 {"low", Optional(s.low())},
                 {"high", Optional(s.high())}});
  }
  return a;
}

json TalliesJson(const std::vector<SweepCheckTally>& tallies) {
  json a = json::array();
  for (const SweepCheckTally& t : tallies) {
    a.push_back({{"rule", t.rule},
                 {"checked", t.checked},
                 {"failed", t.failed},
                 {"warned", t.warned},
                 {"rate", t.rate.rate()},
                 {"low", t.rate.lower},
                 {"high", t.rate.upper}});
  }
  return a;
}

json PointJson(const SweepOutcome& outcome, std::size_t k) {
  const SweepPointVerdict& v = outcome.verdicts[k];
  json failed = json::array();
  for (const SweepCheckTally* t : v.FailedChecks()) failed.push_back(DescribeFailedCheck(*t));
  for (const std::string& f : v.other_failures) failed.push_back(f);
  json p = {{"value", Finite(outcome.values[k])},
            {"label", SweepPointLabel(outcome, k)},
            {"folder", outcome.point_names[k]},
            {"overall", v.failed ? "fail" : "pass"},
            {"headline", v.headline},
            {"failures", failed},
            {"timing", TalliesJson(v.timing)},
            {"rules", TalliesJson(v.rules)},
            {"stats", ClassStatsJson(outcome.points[k])}};
  if (!outcome.parameter_2.empty()) p["value_2"] = Finite(outcome.values_2[k]);
  return p;
}

}  // namespace

std::string ParameterAxisTitle(const std::string& key) {
  for (const auto& p : scenarios::DescribeParameters()) {
    if (p.key != key) continue;
    std::string name = p.meaning.substr(0, p.meaning.find(" ("));
    return (name.empty() ? key : name) + (p.unit.empty() ? "" : " (" + p.unit + ")");
  }
  return key;
}

std::string SweepPage(const std::string& title, const json& data) {
  return PageFromTemplate("sweep_page.html", title, data);
}

void WriteSweepReport(const SweepOutcome& outcome, const std::filesystem::path& path) {
  json data;
  data["kind"] = outcome.parameter_2.empty() ? "sweep" : "grid";
  data["name"] = outcome.name;
  data["parameter"] = outcome.parameter;
  data["axis_title"] = ParameterAxisTitle(outcome.parameter);
  if (!outcome.parameter_2.empty()) {
    data["parameter_2"] = outcome.parameter_2;
    data["axis_title_2"] = ParameterAxisTitle(outcome.parameter_2);
  }
  json labels = json::array();
  for (const double d : outcome.points.front().class_sizes_mm) labels.push_back(ClassLabel(d));
  data["labels"] = labels;
  data["version"] = outcome.points.front().version;
  data["failed_points"] = outcome.FailedPoints();
  data["verdict_lines"] = SweepVerdictLines(outcome);
  json points = json::array();
  for (std::size_t k = 0; k < outcome.points.size(); ++k) points.push_back(PointJson(outcome, k));
  data["points"] = points;
  WriteFileAtomically(path, SweepPage("sweep " + outcome.name, data));
}

}  // namespace sampleline::twin
