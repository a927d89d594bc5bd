#include "twin/sweep_point.h"

#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace sampleline::twin {

std::string SweepValueText(double value) {
  std::string text;
  for (int digits = 10; digits <= 17; ++digits) {
    std::ostringstream os;
    os << std::setprecision(digits) << value;
    text = os.str();
    if (std::strtod(text.c_str(), nullptr) == value) break;
  }
  return text;
}

std::string ParameterUnit(const std::string& key) {
  for (const auto& p : scenarios::DescribeParameters())
    if (p.key == key) return p.unit;
  return "";
}

std::string PointDirName(const scenarios::SweepSpec& spec, std::size_t k) {
  std::string name = spec.parameter + "=" + SweepValueText(spec.Value(k));
  if (spec.grid()) name += "," + spec.parameter_2 + "=" + SweepValueText(spec.Value2(k));
  return name;
}

scenarios::Scenario PointScenario(const scenarios::SweepSpec& spec, std::size_t k) {
  scenarios::Scenario sc = spec.base;
  scenarios::SetParameter(sc, spec.parameter, spec.Value(k), spec.source);
  if (spec.grid()) scenarios::SetParameter(sc, spec.parameter_2, spec.Value2(k), spec.source);
  return sc;
}

}  // namespace sampleline::twin
