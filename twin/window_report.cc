#include "twin/window_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "scenarios/scenario.h"
#include "twin/atomic_file.h"
#include "twin/sweep_point.h"
#include "twin/sweep_report.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

std::string Percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", 100.0 * share);
  return text;
}

// A setting for a person: 6 significant digits (window.json keeps every bit).
std::string Shown(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string Criterion(const WindowOptions& o) {
  return "a check holds when it fails in at most " + Percent(o.max_failure_rate) +
         " of the cycles (point estimate)";
}

std::string PredictedEdgeText(const WindowEdge& e, const std::string& unit) {
  return Shown(e.predicted) + " " + unit +
         (e.predicted_check.empty() ? " (the range's end)" : " (" + e.predicted_check + ")");
}

std::string SimulatedEdgeText(const WindowEdge& e, const std::string& unit) {
  if (e.at_range_end) return Shown(e.inside) + " " + unit + " (holds to the range's end)";
  return Shown(e.inside) + " " + unit + " (holds; " + Shown(e.outside) + " " + unit +
         " fails: " + e.limiting_check + " in " + Percent(e.limiting_rate) +
         " of the cycles, 95 % upper bound " + Percent(e.limiting_high) + ")";
}

json SettingJson(const SimulatedSetting& s) {
  json timing = json::array();
  for (const SweepCheckTally& t : s.verdict.timing)
    timing.push_back({{"rule", t.rule}, {"rate", t.rate.rate()}, {"high", t.rate.upper}});
  return {{"value", s.value},
          {"overall", s.holds ? "pass" : "fail"},
          {"worst_rule", s.worst_check},
          {"worst_rate", s.worst_rate},
          {"worst_high", s.worst_high},
          {"failures", s.failures},
          {"timing", timing}};
}

json EdgeJson(const WindowEdge& e) {
  return {{"predicted", e.predicted},
          {"predicted_check", e.predicted_check},
          {"at_range_end", e.at_range_end},
          {"inside", e.inside},
          {"outside", e.outside},
          {"limiting_check", e.limiting_check},
          {"limiting_rate", e.limiting_rate},
          {"limiting_high", e.limiting_high}};
}

// What an interrupted window did not finish: the bracket's centre, or the edges whose
// search had not ended.
std::vector<std::string> Missed(const WindowResult& w) {
  if (!w.found) return {"the bracket's centre"};
  std::vector<std::string> missed;
  if (!w.low.complete) missed.push_back("the low edge");
  if (!w.high.complete) missed.push_back("the high edge");
  return missed;
}

// An interrupted window's first line: what finished and what did not.
std::string PartialLine(const WindowResult& w) {
  std::string text = "PARTIAL: " + w.interrupted + ": " + std::to_string(w.settings.size()) +
                     " settings finished (" + std::to_string(w.resumed) + " resumed)";
  for (const std::string& m : Missed(w)) text += "; " + m + " not found";
  return text + "; run the same command again to resume";
}

json PartialJson(const WindowResult& w) {
  if (w.interrupted.empty()) return nullptr;
  return {{"reason", w.interrupted},
          {"settings_finished", w.settings.size()},
          {"settings_resumed", w.resumed},
          {"missed", Missed(w)}};
}

}  // namespace

std::vector<std::string> WindowLines(const WindowResult& w, const WindowOptions& o) {
  const std::string unit = ParameterUnit(w.key);
  const std::string range = Shown(w.range_low) + "-" + Shown(w.range_high) + " " + unit;
  std::vector<std::string> lines;
  if (!w.interrupted.empty()) lines.push_back(PartialLine(w));
  lines.push_back("window of " + w.key + " for " + w.scenario + " over " + range + ": " +
                  std::to_string(o.cycles) + " cycles a setting, " + o.pass_model +
                  " pass model; " + Criterion(o));
  for (const IndependentCheck& i : w.independent) {
    lines.push_back("no value of " + w.key + " in " + range + " clears " + i.check +
                    (i.constant ? ": it does not depend on it" : ": it fails across the range") +
                    " (" + i.text + "); the window below is for the checks that do");
  }
  if (!w.predicted) {
    lines.push_back("no window: " + w.not_found);
    return lines;
  }
  lines.push_back("closed forms: " + PredictedEdgeText(w.low, unit) + " to " +
                  PredictedEdgeText(w.high, unit));
  if (!w.found && w.interrupted.empty()) {
    lines.push_back("no window: " + w.not_found);
    return lines;
  }
  auto edge = [&](const WindowEdge& e) {
    return e.complete ? SimulatedEdgeText(e, unit) : std::string("not found (interrupted)");
  };
  if (w.found) {
    lines.push_back("simulated: from " + edge(w.low));
    lines.push_back("         to " + edge(w.high));
  }
  const std::string resumed =
      w.resumed > 0 ? " (" + std::to_string(w.resumed) + " resumed from the folder)" : "";
  lines.push_back(std::to_string(w.settings.size()) + " settings simulated" + resumed +
                  "; one vezin turn is " + Shown(w.turn_s) +
                  " s; the pile's trips: " + std::to_string(w.trips_reused) + " reused, " +
                  std::to_string(w.trips_computed) + " computed");
  return lines;
}

void WriteWindowFiles(const WindowResult& w, const WindowOptions& o, const std::string& version,
                      const std::string& request, const std::filesystem::path& dir) {
  json points = json::array();
  for (const SimulatedSetting& s : w.settings) points.push_back(SettingJson(s));
  json independent = json::array();
  for (const IndependentCheck& i : w.independent)
    independent.push_back({{"rule", i.check}, {"text", i.text}, {"constant", i.constant}});
  json data = {{"kind", "window"},
               {"key", w.key},
               {"scenario", w.scenario},
               {"axis_title", ParameterAxisTitle(w.key)},
               {"range", {w.range_low, w.range_high}},
               {"cycles", o.cycles},
               {"pass_model", o.pass_model},
               {"seed", o.seed ? std::to_string(*o.seed) : "the scenario's"},
               {"max_failure_rate", o.max_failure_rate},
               {"criterion", "point estimate"},
               {"version", version},
               {"request", request},
               {"predicted", w.predicted},
               {"found", w.found && w.independent.empty() && w.interrupted.empty()},
               {"partial", PartialJson(w)},
               {"window_found", w.found},
               {"not_found", w.not_found},
               {"turn_s", w.turn_s},
               {"low", EdgeJson(w.low)},
               {"high", EdgeJson(w.high)},
               {"independent", independent},
               {"pile_trips", {{"reused", w.trips_reused}, {"computed", w.trips_computed}}},
               {"lines", WindowLines(w, o)},
               {"points", points}};
  WriteFileAtomically(dir / "window.json", data.dump(1) + "\n");
  WriteFileAtomically(dir / "report.html", SweepPage("window " + w.key, data));
}

}  // namespace sampleline::twin
