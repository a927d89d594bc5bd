#include "twin/window_prediction.h"

#include <exception>

namespace sampleline::twin {

std::string RuleCheckName(const std::string& rule) { return "sampling rule " + rule; }
std::string TimingCheckName(const std::string& rule) { return "timing " + rule; }

PredictedSetting PredictSetting(const scenarios::Scenario& base, const std::string& key,
                                double value) {
  PredictedSetting s;
  s.value = value;
  scenarios::Scenario sc = base;
  try {
    scenarios::SetParameter(sc, key, value, "window");
    s.rules = plant::CheckSamplingRules(sc.line);
    s.cycle = plant::PredictCycle(sc.line);
  } catch (const std::exception& e) {
    s.invalid = e.what();
    return s;
  }
  for (const plant::CheckResult& r : s.rules) {
    if (r.verdict == plant::Verdict::kFail) s.failing.push_back(RuleCheckName(r.rule));
  }
  const plant::VezinConfig& v = sc.line.vezin;
  if (s.cycle.head_after_cut_s <= v.start_delay_s)
    s.failing.push_back(TimingCheckName("increment_head_after_vezin_start"));
  if (s.cycle.tail_after_cut_s >= v.start_delay_s + v.run_duration_s)
    s.failing.push_back(TimingCheckName("increment_tail_before_vezin_stop"));
  return s;
}

}  // namespace sampleline::twin
