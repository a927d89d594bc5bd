#include "plant_models/checks/check_margin.h"

#include <algorithm>
#include <map>

namespace sampleline::plant {
namespace {

std::optional<double> Figure(const CheckResult& c, const std::string& name) {
  for (const auto& [key, value] : c.figures)
    if (key == name) return value;
  return std::nullopt;
}

// a - b, when both figures are there.
std::optional<double> Difference(const CheckResult& c, const std::string& a, const std::string& b) {
  const auto x = Figure(c, a), y = Figure(c, b);
  if (!x || !y) return std::nullopt;
  return *x - *y;
}

}  // namespace

std::optional<double> CheckMargin(const CheckResult& c) {
  const std::string& r = c.rule;
  if (r == "increment_head_after_vezin_start") return Figure(c, "head_margin_s");
  if (r == "vezin_at_speed_at_head") return Difference(c, "head_after_start_s", "rotor_settle_s");
  if (r == "increment_tail_before_vezin_stop") {
    // The tail must come after the start and before the stop: the nearer limit counts.
    const auto stop = Figure(c, "tail_margin_s");
    const auto start = Difference(c, "tail_s", "vezin_start_s");
    if (!stop || !start) return stop;
    return std::min(*stop, *start);
  }
  if (r == "cycles_do_not_overlap") return Difference(c, "next_cut_s", "cycle_end_s");
  if (r == "primary_constant_speed") {
    const auto enter = Difference(c, "speed_enter_m_per_s", "full_speed_min_m_per_s");
    const auto leave = Difference(c, "speed_leave_m_per_s", "full_speed_min_m_per_s");
    if (!enter || !leave) return std::nullopt;
    return std::min(*enter, *leave);
  }
  if (r == "vezin_constant_speed")
    return Difference(c, "slowest_m_per_s", "full_speed_min_m_per_s");
  if (r == "min_increments_per_primary") return Difference(c, "increments", "min_increments");
  return std::nullopt;
}

std::string CheckMarginUnit(const std::string& rule) {
  static const std::map<std::string, std::string> kUnits = {
      {"increment_head_after_vezin_start", "s"},   {"vezin_at_speed_at_head", "s"},
      {"increment_tail_before_vezin_stop", "s"},   {"cycles_do_not_overlap", "s"},
      {"primary_constant_speed", "m/s"},           {"vezin_constant_speed", "m/s"},
      {"min_increments_per_primary", "increments"}};
  const auto it = kUnits.find(rule);
  return it == kUnits.end() ? "" : it->second;
}

}  // namespace sampleline::plant
