#include "twin/run_partial.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

std::string Plural(int n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

json RangesJson(const CycleRanges& ranges, int shift) {
  json a = json::array();
  for (const auto& [first, last] : ranges.ranges()) a.push_back({first + shift, last + shift});
  return a;
}

}  // namespace

std::vector<ReplicateShortfall> Shortfalls(const RunResults& r) {
  std::vector<ReplicateShortfall> list;
  if (r.interrupted.empty()) return list;
  for (const ReplicateRecord& rep : r.replicates) {
    if (!rep.interrupted) continue;
    list.push_back(
        {rep.index, true, rep.completed_cycles.count(), rep.completed_cycles.MissingOf(r.cycles)});
  }
  const int ran = static_cast<int>(r.replicates.size());
  for (int i = ran; i < r.replicates_planned; ++i) {
    CycleRanges all;
    if (r.cycles > 0) all = CycleRanges().MissingOf(r.cycles);
    list.push_back({i, false, 0, all});
  }
  return list;
}

json PartialJson(const RunResults& r, bool human_numbers) {
  if (r.interrupted.empty()) return nullptr;
  const int shift = human_numbers ? 1 : 0;
  const std::vector<ReplicateShortfall> missed = Shortfalls(r);
  json list = json::array();
  for (const ReplicateShortfall& s : missed) {
    list.push_back({{"replicate", s.replicate + shift},
                    {"started", s.started},
                    {"cycles_completed", s.cycles_completed},
                    {"missed_cycles", RangesJson(s.missed_cycles, shift)}});
  }
  return {{"reason", r.interrupted},
          {"replicates_planned", r.replicates_planned},
          {"replicates_completed", r.replicates_planned - static_cast<int>(missed.size())},
          {"cycles_planned", r.cycles},
          {"missed", list}};
}

void MarkVerdictPartial(const RunResults& r, json* verdict) {
  if (r.interrupted.empty()) return;
  (*verdict)["overall"] = "partial";
  (*verdict)["headline"] = "PARTIAL: " + PartialSummary(r) + "; of what completed, " +
                           (*verdict)["headline"].get<std::string>();
}

std::string PartialSummary(const RunResults& r) {
  if (r.interrupted.empty()) return "";
  const std::vector<ReplicateShortfall> missed = Shortfalls(r);
  std::string text = r.interrupted + ": " +
                     std::to_string(r.replicates_planned - static_cast<int>(missed.size())) +
                     " of " + Plural(r.replicates_planned, "replicate", "replicates") +
                     " completed";
  CycleRanges not_run;
  for (const ReplicateShortfall& s : missed) {
    if (!s.started) {
      not_run.Add(s.replicate);
      continue;
    }
    text += "; replicate " + std::to_string(s.replicate + 1) + " stopped after " +
            std::to_string(s.cycles_completed) + " of " + Plural(r.cycles, "cycle", "cycles");
    text += s.missed_cycles.count() == 1 ? " (cycle " : " (cycles ";
    text += s.missed_cycles.Text();
    text += " not completed)";
  }
  if (!not_run.empty()) {
    text += not_run.count() == 1 ? "; replicate " : "; replicates ";
    text += not_run.Text();
    text += " not run";
  }
  return text;
}

}  // namespace sampleline::twin
