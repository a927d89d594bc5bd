#include "twin/results_json.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "plant_models/extraction.h"
#include "twin/atomic_file.h"
#include "twin/cycle_pieces.h"
#include "twin/json_parts.h"
#include "twin/json_stream.h"
#include "twin/labels.h"
#include "twin/run_partial.h"
#include "twin/verdict.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

// A class's statistics over the replicates (null: no replicate had an extraction).
json StatsJson(const std::optional<plant::ReplicateStats>& s) {
  if (!s) return nullptr;
  return {{"n", s->n},
          {"mean_pct", s->mean},
          {"std_pct", OptionalJson(s->stddev)},
          {"variance", OptionalJson(s->variance)},
          {"ci95_half_pct", OptionalJson(s->half_width)},
          {"low_pct", OptionalJson(s->low())},
          {"low_truncated_at_0", s->low_truncated()},
          {"high_pct", OptionalJson(s->high())}};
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
          {"class_mass_kg", json(c.kg)},
          {"class_pct", pct},
          {"overflow_kg", plant::Sum(c.overflow_kg)},
          {"first_cycle", c.first_cycle >= 0 ? json(c.first_cycle) : json(nullptr)},
          {"last_cycle", c.last_cycle >= 0 ? json(c.last_cycle) : json(nullptr)}};
}

// The run's members but its replicates (null: streamed in their place).
json RunHeaderJson(const RunResults& r) {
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
  if (!r.fingerprint.empty()) j["fingerprint"] = r.fingerprint;
  const RunVerdict verdict = JudgeRun(r);
  j["verdict"] = VerdictJson(verdict, /*human_numbers=*/false);
  MarkVerdictPartial(r, &j["verdict"]);
  if (!r.interrupted.empty()) j["partial"] = PartialJson(r, /*human_numbers=*/false);
  if (!r.sweep_parameter.empty()) {
    j["sweep"] = {{"parameter", r.sweep_parameter}, {"value", r.sweep_value}};
  }
  j["replicates"] = nullptr;  // streamed
  json stats = json::array();
  for (std::size_t k = 0; k < r.class_stats.size(); ++k) {
    json s = StatsJson(r.class_stats[k].stats);
    if (!s.is_null()) s["size_mm"] = r.class_sizes_mm[k];
    stats.push_back(s);
  }
  j["statistics"] = stats;
  json counts = json::array();
  for (const auto& cs : r.class_stats) counts.push_back(ExpectedCountJson(cs));
  j["expected_counts"] = counts;
  json rules = json::array();
  for (const auto& ch : r.rules) rules.push_back(ResultsCheckJson(ch));
  j["rules"] = rules;
  j["rule_counts"] = CountsJson(CountVerdicts(r.rules));
  j["cycle_check_rates"] = CheckRatesJson(verdict.cycle_checks, /*human_numbers=*/false);
  j["cutters"] = CuttersJson(r.cutters);
  return j;
}

// A replicate's members but its cycles (null: streamed in their place); its timing checks
// are empty here when they were spooled.
json ReplicateHeaderJson(const ReplicateRecord& rep) {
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
  if (rep.interrupted) jr["interrupted"] = true;
  jr["composite_extraction_pct"] = ExtractionJson(rep.composite_pct);
  jr["composite_expected_count"] = rep.digest.expected_count();
  jr["cycles"] = nullptr;  // streamed, one cycle at a time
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
    alarms.push_back({{"time_s", a.time.seconds()},
                      {"rule", a.rule},
                      {"severity", plant::ToString(a.severity)},
                      {"text", a.text},
                      {"figures", FiguresJson(a.figures)}});
  }
  jr["alarms"] = alarms;
  json composites = json::array();
  for (const auto& c : line.lab_composites) composites.push_back(LabCompositeJson(c));
  jr["lab_composites"] = composites;
  json checks = json::array();
  for (const auto& ch : line.timing_checks) checks.push_back(ResultsCheckJson(ch));
  jr["timing_checks"] = checks;  // streamed when spooled
  return jr;
}

// A replicate at `depth`: its header with the cycles (and, spooled, the timing checks)
// copied from the spool or written from the kept records.
void WriteReplicate(std::ostream& out, const ReplicateRecord& rep, const json& header, int depth) {
  if (rep.spool) {
    WriteObjectWithMembers(
        out, header,
        {{"cycles",
          [&rep](std::ostream& o, int) { rep.spool->Copy(CycleSpool::kResultsCycles, o); }},
         {"timing_checks",
          [&rep](std::ostream& o, int) { rep.spool->Copy(CycleSpool::kResultsTiming, o); }}},
        depth);
    return;
  }
  const auto& cycles = rep.line.cycles;
  WriteObjectStreaming(
      out, header, "cycles", cycles.size(),
      [&cycles](std::ostream& o, std::size_t k, int d) {
        WriteJsonAt(o, ResultsCycleJson(cycles[k]), d);
      },
      depth);
}

}  // namespace

void WriteResultsJson(const RunResults& r, const std::filesystem::path& path) {
  const json j = RunHeaderJson(r);
  std::vector<json> reps;
  for (const auto& rep : r.replicates) reps.push_back(ReplicateHeaderJson(rep));
  // Written a replicate's header and a cycle at a time: the whole document as one tree
  // took ~65 kB per cycle (docs/performance.md); these bytes are the same as j.dump(1)'s.
  AtomicFile file(path);
  WriteObjectStreaming(
      file.stream(), j, "replicates", reps.size(),
      [&](std::ostream& out, std::size_t i, int depth) {
        WriteReplicate(out, r.replicates[i], reps[i], depth);
      },
      0);
  file.stream() << "\n";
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
  r.fingerprint = j.value("fingerprint", "");
  if (j.contains("parameters")) r.parameters = ParametersFromJson(j["parameters"]);
  r.class_sizes_mm = j.at("class_sizes_mm").get<std::vector<double>>();
  if (j.contains("partial") && !j["partial"].is_null()) {
    r.interrupted = j["partial"].at("reason").get<std::string>();
    r.replicates_planned = j["partial"].at("replicates_planned").get<int>();
  }
  if (j.contains("sweep")) {
    r.sweep_parameter = j["sweep"].at("parameter").get<std::string>();
    r.sweep_value = j["sweep"].at("value").get<double>();
  }
  for (const auto& jr : j.at("replicates")) {
    ReplicateRecord rep;
    rep.index = jr.at("replicate").get<int>();
    rep.seed = std::stoull(jr.at("seed").get<std::string>());
    rep.wall_seconds = jr.value("wall_s", 0.0);
    rep.error = jr.value("error", "");
    rep.interrupted = jr.value("interrupted", false);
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
