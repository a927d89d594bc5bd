#include "twin/report.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "plant_models/extraction.h"
#include "twin/json_parts.h"
#include "twin/json_stream.h"
#include "twin/labels.h"
#include "twin/verdict.h"

namespace sampleline::twin {

extern const char* const kChartJs;     // Chart.js UMD build, embedded at build time
extern const char* const kReportPage;  // twin/report_page.html, embedded at build time

namespace {

using nlohmann::json;

// The page numbers cycles, replicates and increments from 1 (labels.h): every index is
// turned into a number here, so the script never adds 1 itself.
json Opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json ExtractionJson(const plant::Extraction& e) {
  json a = json::array();
  for (const auto& x : e) a.push_back(Opt(x));
  return a;
}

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
                 {"half", Opt(s.half_width)},
                 {"low", Opt(s.low())},
                 {"low_truncated", s.low_truncated()},
                 {"high", Opt(s.high())},
                 {"std", Opt(s.stddev)},
                 {"variance", Opt(s.variance)}});
  }
  return a;
}

json ChecksJson(const std::vector<plant::CheckResult>& checks) {
  json a = json::array();
  for (const auto& c : checks) a.push_back(ReportCheckJson(c));
  return a;
}

}  // namespace

json ReportCheckJson(const plant::CheckResult& c) {
  return {{"rule", c.rule},
          {"verdict", plant::ToString(c.verdict)},
          {"text", c.text},
          {"cycle", c.cycle >= 0 ? json(HumanNumber(c.cycle)) : json(nullptr)}};
}

json ReportCycleJson(const plant::CycleRecord& c) {
  json jc;
  jc["number"] = HumanNumber(c.cycle);
  jc["complete"] = c.complete && !c.cut_short;
  jc["t0"] = c.cut ? json(c.primary.start_s) : json(nullptr);
  jc["primary"] =
      c.cut
          ? json::array({c.primary.start_s, c.primary.enter_s, c.primary.leave_s, c.primary.end_s})
          : json(nullptr);
  jc["vezin_start"] = Opt(c.vezin_start_s);
  jc["vezin_stop"] = Opt(c.vezin_stop_s);
  jc["vezin_park"] = Opt(c.vezin_park_s);
  jc["pile_head"] = Opt(c.pile_head_s);
  jc["pile_tail"] = Opt(c.pile_tail_s);
  jc["composite"] = ExtractionJson(c.extraction);
  jc["lot_kg"] = c.lot_kg;
  jc["sample_kg"] = c.sample_kg;
  json incs = json::array();
  for (const auto& inc : c.increments) {
    incs.push_back({{"number", HumanNumber(inc.event.index)},
                    {"start", inc.event.enter_s},
                    {"end", inc.event.leave_s},
                    {"speed", inc.event.speed_m_per_s},
                    {"sample_kg", plant::Sum(inc.event.sample_kg)},
                    {"extraction", ExtractionJson(inc.extraction)}});
  }
  jc["increments"] = incs;
  return jc;
}

// "</" inside a script tag would end it early; JSON allows "<\/".
std::string ScriptSafe(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3)
    text.replace(at, 2, "<\\/");
  return text;
}

namespace {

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
  j["rules"] = ChecksJson(r.rules);
  j["verdict"] = VerdictJson(JudgeRun(r), /*human_numbers=*/true);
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
PageParts Page(const std::string& title) {
  std::string page = kReportPage;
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
  if (js != std::string::npos) parts.after.replace(js, 9, kChartJs);
  return parts;
}

std::string Fill(const std::string& title, const json& data) {
  const PageParts page = Page(title);
  return page.before + ScriptSafe(data.dump()) + page.after;
}

// "Vezin cutter aperture at the stream (mm)" for "vezin.aperture_mm": the schema's
// meaning (without its parenthesised notes) and unit, so a sweep axis says what was
// varied and in what unit.
std::string AxisTitle(const std::string& key) {
  for (const auto& p : scenarios::DescribeParameters()) {
    if (p.key != key) continue;
    std::string name = p.meaning.substr(0, p.meaning.find(" ("));
    return (name.empty() ? key : name) + (p.unit.empty() ? "" : " (" + p.unit + ")");
  }
  return key;
}

}  // namespace

void WriteReport(const RunResults& results, const std::filesystem::path& path) {
  json data = RunJson(results);
  data["kind"] = "run";
  // A replicate and a cycle at a time, as results.json: the whole data as one tree was
  // the largest part of a long run's memory (docs/performance.md).
  json reps = std::move(data["replicates"]);
  data["replicates"] = nullptr;
  const PageParts page = Page(results.scenario);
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

void WriteSweepReport(const std::string& sweep_name, const std::vector<RunResults>& points,
                      const std::filesystem::path& path) {
  json data;
  data["kind"] = "sweep";
  data["name"] = sweep_name;
  data["parameter"] = points.empty() ? "" : points.front().sweep_parameter;
  data["axis_title"] = AxisTitle(data["parameter"].get<std::string>());
  json labels = json::array();
  if (!points.empty())
    for (const double d : points.front().class_sizes_mm) labels.push_back(ClassLabel(d));
  data["labels"] = labels;
  data["version"] = points.empty() ? "" : points.front().version;
  json a = json::array();
  for (const auto& p : points) {
    a.push_back({{"value", Finite(p.sweep_value)},
                 {"classes", p.class_sizes_mm},
                 {"stats", StatsJson(p)},
                 {"rules", ChecksJson(p.rules)}});
  }
  data["points"] = a;
  WriteFileAtomically(path, Fill(sweep_name, data));
}

}  // namespace sampleline::twin
