#include "twin/cycle_pieces.h"

#include <cmath>
#include <iomanip>
#include <string>
#include <utility>
#include <vector>

#include "plant_models/extraction.h"
#include "twin/labels.h"

namespace sampleline::twin {

using nlohmann::json;

json OptionalJson(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json ExtractionJson(const plant::Extraction& e) {
  json a = json::array();
  for (const auto& x : e) a.push_back(OptionalJson(x));
  return a;
}

json FiguresJson(const std::vector<std::pair<std::string, double>>& figures) {
  json j = json::object();
  for (const auto& [k, v] : figures) j[k] = std::isfinite(v) ? json(v) : json(nullptr);
  return j;
}

json ResultsCheckJson(const plant::CheckResult& c) {
  return {{"rule", c.rule},
          {"verdict", plant::ToString(c.verdict)},
          {"text", c.text},
          {"cycle", c.cycle},
          {"figures", FiguresJson(c.figures)}};
}

namespace {

json Json(const plant::PerClass& v) { return json(v); }
json Json(const plant::Extraction& v) { return ExtractionJson(v); }
json Json(const plant::CheckResult& c) { return ResultsCheckJson(c); }

}  // namespace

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
                    {"class_expected_count", Json(rec.expected_count)},
                    {"model", rec.model}});
  }
  jc["vezin_increments"] = incs;
  jc["composite"] = {{"sample_kg", plant::Sum(c.sample_kg)},
                     {"class_sample_kg", Json(c.sample_kg)},
                     {"extraction_pct", Json(c.extraction)},
                     {"class_expected_count", Json(c.expected_count)},
                     {"increments", static_cast<int>(c.increments.size())},
                     {"passes", c.passes}};
  jc["timeline"] = {{"primary_cut_s", c.cut ? json(c.primary.start_s) : json(nullptr)},
                    {"vezin_start_s", OptionalJson(c.vezin_start_s)},
                    {"vezin_stop_s", OptionalJson(c.vezin_stop_s)},
                    {"vezin_park_s", OptionalJson(c.vezin_park_s)},
                    {"park_angle_rad", OptionalJson(c.park_angle_rad)},
                    {"pile_head_s", OptionalJson(c.pile_head_s)},
                    {"pile_tail_s", OptionalJson(c.pile_tail_s)}};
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
    for (const double n : rec.expected_count) os << "," << n;
    os << "\n";
  }
}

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
  jc["vezin_start"] = OptionalJson(c.vezin_start_s);
  jc["vezin_stop"] = OptionalJson(c.vezin_stop_s);
  jc["vezin_park"] = OptionalJson(c.vezin_park_s);
  jc["pile_head"] = OptionalJson(c.pile_head_s);
  jc["pile_tail"] = OptionalJson(c.pile_tail_s);
  jc["composite"] = ExtractionJson(c.extraction);
  jc["expected"] = c.expected_count;
  jc["lot_kg"] = c.lot_kg;
  jc["sample_kg"] = c.sample_kg;
  json incs = json::array();
  for (const auto& inc : c.increments) {
    incs.push_back({{"number", HumanNumber(inc.event.index)},
                    {"start", inc.event.enter_s},
                    {"end", inc.event.leave_s},
                    {"speed", inc.event.speed_m_per_s},
                    {"sample_kg", plant::Sum(inc.event.sample_kg)},
                    {"extraction", ExtractionJson(inc.extraction)},
                    {"expected", inc.expected_count}});
  }
  jc["increments"] = incs;
  return jc;
}

}  // namespace sampleline::twin
