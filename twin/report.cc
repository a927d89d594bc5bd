#include "twin/report.h"

#include <nlohmann/json.hpp>
#include <string>

#include "plant_models/extraction.h"
#include "twin/atomic_file.h"
#include "twin/cycle_pieces.h"
#include "twin/json_parts.h"
#include "twin/json_stream.h"
#include "twin/labels.h"
#include "twin/report_assets.h"
#include "twin/run_partial.h"
#include "twin/verdict.h"

namespace sampleline::twin {

namespace {

using nlohmann::json;

json StatsJson(const RunResults& r) {
  json a = json::array();
  for (const auto& cs : r.class_stats) {
    if (!cs.stats) {
      a.push_back(nullptr);
      continue;
    }
    const auto& s = *cs.stats;
    a.push_back({{"n", s.n},
                 {"mean", s.mean},
                 {"half", OptionalJson(s.half_width)},
                 {"low", OptionalJson(s.low())},
                 {"low_truncated", s.low_truncated()},
                 {"high", OptionalJson(s.high())},
                 {"std", OptionalJson(s.stddev)},
                 {"variance", OptionalJson(s.variance)}});
  }
  return a;
}

json ChecksJson(const std::vector<plant::CheckResult>& checks) {
  json a = json::array();
  for (const auto& c : checks) a.push_back(ReportCheckJson(c));
  return a;
}

json RunJson(const RunResults& r) {
  json j;
  j["scenario"] = r.scenario;
  j["source"] = r.source;
  j["pass_model"] = r.pass_model;
  j["version"] = r.version;
  j["seed"] = std::to_string(r.base_seed);
  j["cycles"] = r.cycles;
  j["classes"] = r.class_sizes_mm;
  json labels = json::array();
  for (const double d : r.class_sizes_mm) labels.push_back(ClassLabel(d));
  j["labels"] = labels;
  j["feed_pct"] = r.class_feed_pct;
  j["stats"] = StatsJson(r);
  json counts = json::array();
  for (const auto& cs : r.class_stats) counts.push_back(ExpectedCountJson(cs));
  j["expected_counts"] = counts;
  j["rules"] = ChecksJson(r.rules);
  j["cutters"] = CuttersJson(r.cutters);
  j["cutter_lines"] = r.cutter_lines;
  const RunVerdict verdict = JudgeRun(r);
  j["verdict"] = VerdictJson(verdict, /*human_numbers=*/true);
  j["rule_counts"] = CountsJson(CountVerdicts(r.rules));
  j["cycle_check_rates"] = CheckRatesJson(verdict.cycle_checks, /*human_numbers=*/true);
  MarkVerdictPartial(r, &j["verdict"]);
  j["partial"] = PartialJson(r, /*human_numbers=*/true);
  j["parameters"] = ParametersJson(r.parameters);
  json reps = json::array();
  for (const auto& rep : r.replicates) {
    json jr;
    jr["number"] = HumanNumber(rep.index);
    jr["seed"] = std::to_string(rep.seed);
    jr["composite"] = ExtractionJson(rep.composite_pct);
    jr["error"] = rep.error;
    jr["cycles"] = nullptr;  // streamed by WriteReport, a cycle at a time
    jr["timing"] = ChecksJson(rep.line.timing_checks);
    json alarms = json::array();
    for (const auto& a : rep.line.alarms) {
      alarms.push_back({{"time_s", a.time.seconds()},
                        {"severity", plant::ToString(a.severity)},
                        {"rule", a.rule},
                        {"text", a.text}});
    }
    jr["alarms"] = alarms;
    reps.push_back(jr);
  }
  j["replicates"] = reps;
  return j;
}

// The page around its data: the template with the title and Chart.js filled in, split
// where the data goes (%DATA% comes before %CHARTJS% in report_page.html).
struct PageParts {
  std::string before, after;
};
PageParts Page(const std::string& asset, const std::string& title) {
  std::string page(ReportAsset(asset));
  auto replace = [&page](const std::string& key, const std::string& value) {
    const auto at = page.find(key);
    if (at != std::string::npos) page.replace(at, key.size(), value);
  };
  std::string safe_title;
  for (const char c : title)
    safe_title += c == '<'   ? std::string("&lt;")
                  : c == '&' ? std::string("&amp;")
                             : std::string(1, c);
  replace("%TITLE%", safe_title);
  const std::size_t at = page.find("%DATA%");
  PageParts parts;
  parts.before = page.substr(0, at);
  parts.after = at == std::string::npos ? "" : page.substr(at + 6);
  const std::size_t js = parts.after.find("%CHARTJS%");
  if (js != std::string::npos) parts.after.replace(js, 9, ReportAsset("chart.umd.js"));
  return parts;
}

std::string Fill(const std::string& asset, const std::string& title, const json& data) {
  const PageParts page = Page(asset, title);
  return page.before + ScriptSafe(data.dump()) + page.after;
}

}  // namespace

void WriteReport(const RunResults& results, const std::filesystem::path& path) {
  json data = RunJson(results);
  data["kind"] = "run";
  // A replicate and a cycle at a time, as results.json: the whole data as one tree was
  // the largest part of a long run's memory (docs/performance.md).
  json reps = std::move(data["replicates"]);
  data["replicates"] = nullptr;
  const PageParts page = Page("report_page.html", results.scenario);
  AtomicFile file(path);
  file.stream() << page.before;
  WriteCompactObjectStreaming(
      file.stream(), data, "replicates", reps.size(),
      [&](std::ostream& out, std::size_t i) {
        const ReplicateRecord& rep = results.replicates[i];
        if (rep.spool) {
          WriteCompactObjectWithMembers(
              out, reps[i],
              {{"cycles",
                [&rep](std::ostream& o) { rep.spool->Copy(CycleSpool::kReportCycles, o); }},
               {"timing",
                [&rep](std::ostream& o) { rep.spool->Copy(CycleSpool::kReportTiming, o); }}},
              ScriptSafe);
          return;
        }
        const auto& cycles = rep.line.cycles;
        WriteCompactObjectStreaming(
            out, reps[i], "cycles", cycles.size(),
            [&cycles](std::ostream& o, std::size_t k) {
              o << ScriptSafe(ReportCycleJson(cycles[k]).dump());
            },
            ScriptSafe);
      },
      ScriptSafe);
  file.stream() << page.after;
  file.Commit();
}

nlohmann::json ReportRunJson(const RunResults& results) { return RunJson(results); }

std::string ReportPage(const std::string& title, const nlohmann::json& data) {
  return Fill("report_page.html", title, data);
}

std::string PageFromTemplate(const std::string& asset, const std::string& title,
                             const nlohmann::json& data) {
  return Fill(asset, title, data);
}

}  // namespace sampleline::twin
