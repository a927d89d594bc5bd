#include "twin/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "plant_models/extraction.h"
#include "twin/json_parts.h"
#include "twin/json_stream.h"
#include "twin/labels.h"
#include "twin/verdict.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

json Json(const plant::PerClass& v) { return json(v); }

json Json(const plant::Extraction& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(x ? json(*x) : json(nullptr));
  return a;
}

}  // namespace

json ResultsCheckJson(const plant::CheckResult& c) {
  json figures = json::object();
  for (const auto& [k, v] : c.figures) figures[k] = std::isfinite(v) ? json(v) : json(nullptr);
  return {{"rule", c.rule},
          {"verdict", plant::ToString(c.verdict)},
          {"text", c.text},
          {"cycle", c.cycle},
          {"figures", figures}};
}

namespace {

json Json(const plant::CheckResult& c) { return ResultsCheckJson(c); }

json Json(const std::optional<plant::ReplicateStats>& s) {
  if (!s) return nullptr;
  auto opt = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
  return {{"n", s->n},
          {"mean_pct", s->mean},
          {"std_pct", opt(s->stddev)},
          {"variance", opt(s->variance)},
          {"ci95_half_pct", opt(s->half_width)},
          {"low_pct", opt(s->low())},
          {"low_truncated_at_0", s->low_truncated()},
          {"high_pct", opt(s->high())}};
}

// A lab composite: when it was taken, its mass and make-up, the cycles in it.
json LabCompositeJson(const plant::LabComposite& c) {
  const double kg = plant::Sum(c.kg);
  json pct = json::array();
  for (const double m : c.kg) pct.push_back(kg > 0.0 ? json(100.0 * m / kg) : json(nullptr));
  return {{"composite", c.number},
          {"start_s", c.start_s},
          {"end_s", c.end_s},
          {"taken_away", c.taken},
          {"mass_kg", kg},
          {"class_mass_kg", Json(c.kg)},
          {"class_pct", pct},
          {"overflow_kg", plant::Sum(c.overflow_kg)},
          {"first_cycle", c.first_cycle >= 0 ? json(c.first_cycle) : json(nullptr)},
          {"last_cycle", c.last_cycle >= 0 ? json(c.last_cycle) : json(nullptr)}};
}

std::string Fixed(double v, int decimals) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

}  // namespace

ReplicateRecord MakeReplicate(int index, plant::LineResults line, CycleDigest digest,
                              std::shared_ptr<CycleSpool> spool) {
  ReplicateRecord rep;
  rep.index = index;
  rep.seed = line.seed;
  rep.digest = spool ? std::move(digest) : DigestOf(line.cycles, line.timing_checks);
  rep.spool = std::move(spool);
  rep.composite_pct = plant::ComputeExtraction(rep.digest.sample_kg(), rep.digest.lot_kg());
  rep.wall_seconds = line.stats.wall_seconds;
  rep.line = std::move(line);
  return rep;
}

void ComputeStatistics(RunResults* r) {
  const std::size_t classes = r->class_sizes_mm.size();
  r->class_stats.assign(classes, {});
  for (std::size_t j = 0; j < classes; ++j) {
    std::vector<double> values;
    for (const auto& rep : r->replicates) {
      if (j < rep.composite_pct.size() && rep.composite_pct[j])
        values.push_back(*rep.composite_pct[j]);
    }
    // An extraction cannot be negative: its interval is truncated at 0 (statistics.h).
    if (!values.empty())
      r->class_stats[j].stats = plant::ComputeReplicateStats(values, 0.95, /*floor=*/0.0);
  }
}

void PrintSummaryTable(const RunResults& r, std::ostream& out) {
  const std::size_t classes = r.class_sizes_mm.size();
  constexpr int kLabel = 16, kCol = 11;
  auto cell = [&](const std::string& s) { out << std::setw(kCol) << s; };
  out << "Extraction per size class (%), composite of each replicate, target 100 %\n";
  out << std::left << std::setw(kLabel) << "" << std::right;
  for (std::size_t j = 0; j < classes; ++j) cell(ClassLabel(r.class_sizes_mm[j]));
  out << "\n";
  auto row = [&](const std::string& label, auto value) {
    out << std::left << std::setw(kLabel) << label << std::right;
    for (std::size_t j = 0; j < classes; ++j) cell(value(j));
    out << "\n";
  };
  std::string none = "-";  // no extraction: never 0 or NaN
  for (const auto& rep : r.replicates) {
    row("replicate " + std::to_string(rep.index + 1), [&](std::size_t j) {
      return j < rep.composite_pct.size() && rep.composite_pct[j] ? Fixed(*rep.composite_pct[j], 2)
                                                                  : none;
    });
  }
  auto stat = [&](auto get) {
    return [&r, get, &none](std::size_t j) {
      const auto& s = r.class_stats[j].stats;
      if (!s) return none;
      const std::optional<double> v = get(*s);
      return v ? Fixed(*v, 2) : none;
    };
  };
  row("target", [](std::size_t) { return std::string("100.00"); });
  row("mean", stat([](const plant::ReplicateStats& s) { return std::optional<double>(s.mean); }));
  row("95% half-width", stat([](const plant::ReplicateStats& s) { return s.half_width; }));
  bool truncated = false;
  for (const auto& cs : r.class_stats)
    truncated = truncated || (cs.stats && cs.stats->low_truncated());
  row("lower limit", [&](std::size_t j) {
    const auto& s = r.class_stats[j].stats;
    if (!s || !s->low()) return none;
    return Fixed(*s->low(), 2) + (s->low_truncated() ? "*" : "");
  });
  row("upper limit", stat([](const plant::ReplicateStats& s) { return s.high(); }));
  row("std deviation", stat([](const plant::ReplicateStats& s) { return s.stddev; }));
  row("variance", stat([](const plant::ReplicateStats& s) { return s.variance; }));
  if (truncated) {
    out << "* cut at 0 %: the t-interval reached below 0, and an extraction cannot be "
           "negative\n";
  }
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("failed writing " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

// One cycle of results.json (its "cycles" array).
json ResultsCycleJson(const plant::CycleRecord& c) {
  json jc;
  jc["cycle"] = c.cycle;
  jc["complete"] = c.complete;
  if (c.cut) {
    const auto& p = c.primary;
    jc["primary_increment"] = {{"mass_kg", plant::Sum(p.increment_kg)},
                               {"class_mass_kg", Json(p.increment_kg)},
                               {"start_s", p.start_s},
                               {"enter_s", p.enter_s},
                               {"leave_s", p.leave_s},
                               {"end_s", p.end_s},
                               {"direction", p.direction},
                               {"speed_enter_m_per_s", p.speed_enter_m_per_s},
                               {"speed_leave_m_per_s", p.speed_leave_m_per_s},
                               {"constant_speed", p.constant_speed},
                               {"stalled", p.stalled}};
  }
  json incs = json::array();
  for (const auto& rec : c.increments) {
    const auto& inc = rec.event;
    incs.push_back({{"index", inc.index},
                    {"start_s", inc.enter_s},
                    {"end_s", inc.leave_s},
                    {"speed_m_per_s", inc.speed_m_per_s},
                    {"sample_kg", plant::Sum(inc.sample_kg)},
                    {"class_sample_kg", Json(inc.sample_kg)},
                    {"class_fed_kg", Json(inc.fed_kg)},
                    {"extraction_pct", Json(rec.extraction)},
                    {"model", rec.model}});
  }
  jc["vezin_increments"] = incs;
  jc["composite"] = {{"sample_kg", plant::Sum(c.sample_kg)},
                     {"class_sample_kg", Json(c.sample_kg)},
                     {"extraction_pct", Json(c.extraction)},
                     {"increments", static_cast<int>(c.increments.size())},
                     {"passes", c.passes}};
  auto opt = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
  jc["timeline"] = {{"primary_cut_s", c.cut ? json(c.primary.start_s) : json(nullptr)},
                    {"vezin_start_s", opt(c.vezin_start_s)},
                    {"vezin_stop_s", opt(c.vezin_stop_s)},
                    {"vezin_park_s", opt(c.vezin_park_s)},
                    {"park_angle_rad", opt(c.park_angle_rad)},
                    {"pile_head_s", opt(c.pile_head_s)},
                    {"pile_tail_s", opt(c.pile_tail_s)}};
  // The lot of this cycle and where it went; in_system is what had not yet reached
  // the collector or the rejects when the cycle was summarised.
  plant::PerClass in_system(c.lot_kg.size(), 0.0);
  for (std::size_t k = 0; k < c.lot_kg.size(); ++k) {
    in_system[k] = c.lot_kg[k] - (k < c.sample_kg.size() ? c.sample_kg[k] : 0.0) -
                   (k < c.reject_kg.size() ? c.reject_kg[k] : 0.0);
  }
  jc["mass_balance"] = {
      {"fed_kg", plant::Sum(c.lot_kg)},       {"sample_kg", plant::Sum(c.sample_kg)},
      {"reject_kg", plant::Sum(c.reject_kg)}, {"in_system_kg", plant::Sum(in_system)},
      {"lost_kg", plant::Sum(c.lost_kg)},     {"class_fed_kg", Json(c.lot_kg)},
      {"class_sample_kg", Json(c.sample_kg)}, {"class_reject_kg", Json(c.reject_kg)},
      {"class_in_system_kg", Json(in_system)}};
  json checks = json::array();
  for (const auto& ch : c.checks) checks.push_back(Json(ch));
  jc["checks"] = checks;
  return jc;
}

void WriteIncrementRows(std::ostream& os, int replicate, const plant::CycleRecord& c) {
  os << std::setprecision(10);
  for (const auto& rec : c.increments) {
    const auto& inc = rec.event;
    os << HumanNumber(replicate) << "," << HumanNumber(c.cycle) << "," << HumanNumber(inc.index)
       << "," << inc.enter_s << "," << inc.leave_s << "," << inc.speed_m_per_s << ","
       << plant::Sum(inc.sample_kg);
    for (const double m : inc.sample_kg) os << "," << m;
    for (const auto& e : rec.extraction) {
      os << ",";
      if (e) os << *e;  // empty cell: no extraction
    }
    os << "\n";
  }
}

void WriteResultsJson(const RunResults& r, const std::filesystem::path& path) {
  json j;
  j["scenario"] = r.scenario;
  j["source"] = r.source;
  j["pass_model"] = r.pass_model;
  j["version"] = r.version;
  j["base_seed"] = std::to_string(r.base_seed);  // a string, as the replicate seeds
  j["cycles"] = r.cycles;
  j["class_sizes_mm"] = r.class_sizes_mm;
  json labels = json::array();
  for (const double d : r.class_sizes_mm) labels.push_back(ClassLabel(d));
  j["class_labels"] = labels;
  j["parameters"] = ParametersJson(r.parameters);
  j["verdict"] = VerdictJson(JudgeRun(r), /*human_numbers=*/false);
  if (!r.sweep_parameter.empty()) {
    j["sweep"] = {{"parameter", r.sweep_parameter}, {"value", r.sweep_value}};
  }
  json reps = json::array();
  for (const auto& rep : r.replicates) {
    const plant::LineResults& line = rep.line;
    json jr;
    jr["replicate"] = rep.index;
    jr["seed"] = std::to_string(rep.seed);  // a string: 64-bit seeds exceed JSON's safe integers
    jr["wall_s"] = rep.wall_seconds;
    jr["simulated_s"] = line.stats.end_time.seconds();
    jr["events"] = line.stats.events_dispatched;
    jr["bus_messages"] = rep.bus_messages;
    if (!rep.log_file.empty()) jr["lcm_log"] = rep.log_file;
    if (!rep.error.empty()) jr["error"] = rep.error;
    jr["composite_extraction_pct"] = Json(rep.composite_pct);
    jr["cycles"] = nullptr;  // streamed below, one cycle at a time
    const auto& b = line.balance;
    jr["mass_balance"] = {{"fed_kg", plant::Sum(b.fed_kg)},
                          {"mill_feed_kg", plant::Sum(b.mill_feed_kg)},
                          {"on_primary_cutter_kg", plant::Sum(b.primary_cutter_kg)},
                          {"belt_1_kg", plant::Sum(b.belt_1_kg)},
                          {"belt_2_kg", plant::Sum(b.belt_2_kg)},
                          {"in_flight_kg", plant::Sum(b.in_flight_kg)},
                          {"sample_kg", plant::Sum(b.sample_kg)},
                          {"reject_kg", plant::Sum(b.reject_kg)},
                          {"max_relative_residual", b.MaxRelativeResidual()}};
    json alarms = json::array();
    for (const auto& a : line.alarms) {
      json figures = json::object();
      for (const auto& [k, v] : a.figures) figures[k] = std::isfinite(v) ? json(v) : json(nullptr);
      alarms.push_back({{"time_s", a.time.seconds()},
                        {"rule", a.rule},
                        {"severity", plant::ToString(a.severity)},
                        {"text", a.text},
                        {"figures", figures}});
    }
    jr["alarms"] = alarms;
    json composites = json::array();
    for (const auto& c : line.lab_composites) composites.push_back(LabCompositeJson(c));
    jr["lab_composites"] = composites;
    json checks = json::array();
    for (const auto& ch : line.timing_checks) checks.push_back(Json(ch));
    jr["timing_checks"] = checks;  // streamed below when spooled
    reps.push_back(std::move(jr));
  }
  j["replicates"] = nullptr;  // streamed below
  json stats = json::array();
  for (std::size_t k = 0; k < r.class_stats.size(); ++k) {
    json s = Json(r.class_stats[k].stats);
    if (!s.is_null()) s["size_mm"] = r.class_sizes_mm[k];
    stats.push_back(s);
  }
  j["statistics"] = stats;
  json rules = json::array();
  for (const auto& ch : r.rules) rules.push_back(Json(ch));
  j["rules"] = rules;
  // Written a replicate's header and a cycle at a time: the whole document as one tree
  // took ~65 kB per cycle (docs/performance.md); these bytes are the same as j.dump(1)'s.
  AtomicFile file(path);
  WriteObjectStreaming(
      file.stream(), j, "replicates", reps.size(),
      [&](std::ostream& out, std::size_t i, int depth) {
        const ReplicateRecord& rep = r.replicates[i];
        if (rep.spool) {
          WriteObjectWithMembers(
              out, reps[i],
              {{"cycles",
                [&rep](std::ostream& o, int) { rep.spool->Copy(CycleSpool::kResultsCycles, o); }},
               {"timing_checks",
                [&rep](std::ostream& o, int) { rep.spool->Copy(CycleSpool::kResultsTiming, o); }}},
              depth);
          return;
        }
        const auto& cycles = rep.line.cycles;
        WriteObjectStreaming(
            out, reps[i], "cycles", cycles.size(),
            [&cycles](std::ostream& o, std::size_t k, int d) {
              WriteJsonAt(o, ResultsCycleJson(cycles[k]), d);
            },
            depth);
      },
      0);
  file.stream() << "\n";
  file.Commit();
}

void WriteIncrementsCsv(const RunResults& r, const std::filesystem::path& path) {
  AtomicFile file(path);
  std::ostream& os = file.stream();
  os << "replicate,cycle,increment,start_s,end_s,speed_m_per_s,sample_kg";
  // Columns per class carry the class label people read everywhere (docs/outputs.md).
  for (const double d : r.class_sizes_mm) os << ",sample_kg " << ClassLabel(d);
  for (const double d : r.class_sizes_mm) os << ",extraction_pct " << ClassLabel(d);
  os << "\n";
  for (const auto& rep : r.replicates) {
    if (rep.spool) {
      rep.spool->Copy(CycleSpool::kIncrementRows, os);
      continue;
    }
    for (const auto& c : rep.line.cycles) WriteIncrementRows(os, rep.index, c);
  }
  file.Commit();
}

RunResults ReadResultsJson(const std::filesystem::path& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path.string());
  const json j = json::parse(f);
  RunResults r;
  r.scenario = j.at("scenario").get<std::string>();
  r.source = j.value("source", "");
  r.pass_model = j.value("pass_model", "");
  r.version = j.value("version", "");
  r.cycles = j.value("cycles", 0);
  r.class_sizes_mm = j.at("class_sizes_mm").get<std::vector<double>>();
  if (j.contains("sweep")) {
    r.sweep_parameter = j["sweep"].at("parameter").get<std::string>();
    r.sweep_value = j["sweep"].at("value").get<double>();
  }
  for (const auto& jr : j.at("replicates")) {
    ReplicateRecord rep;
    rep.index = jr.at("replicate").get<int>();
    rep.seed = std::stoull(jr.at("seed").get<std::string>());
    rep.wall_seconds = jr.value("wall_s", 0.0);
    for (const auto& e : jr.at("composite_extraction_pct")) {
      rep.composite_pct.push_back(e.is_null() ? std::nullopt
                                              : std::optional<double>(e.get<double>()));
    }
    r.replicates.push_back(std::move(rep));
  }
  for (const auto& jc : j.at("rules")) {
    plant::CheckResult c;
    c.rule = jc.at("rule").get<std::string>();
    const std::string v = jc.at("verdict").get<std::string>();
    c.verdict = v == "fail"   ? plant::Verdict::kFail
                : v == "warn" ? plant::Verdict::kWarn
                              : plant::Verdict::kPass;
    c.text = jc.value("text", "");
    for (const auto& [k, val] : jc.at("figures").items()) {
      c.figures.emplace_back(k, val.is_null() ? std::nan("") : val.get<double>());
    }
    r.rules.push_back(std::move(c));
  }
  ComputeStatistics(&r);
  return r;
}

}  // namespace sampleline::twin
