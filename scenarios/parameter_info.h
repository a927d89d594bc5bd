#pragma once

// One entry of the schema as `describe` shows it (scenario.h, DescribeParameters).

#include <limits>
#include <string>

namespace sampleline::scenarios {

/// One entry of the schema, in plant units, for `describe` and error messages.
struct ParameterInfo {
  std::string key;   // "primary.cutter_speed_cm_per_s"
  std::string type;  // "number", "integer", "boolean", "text", "list"
  std::string unit;  // "cm/s"; empty when dimensionless
  std::string default_text;
  std::string allowed;  // "> 0 and <= 500"
  std::string meaning;
  bool required = false;
  /// Numbers and whole numbers: the inclusive range in plant units, and whether 0 is
  /// also allowed ("0: off"). NaN for other types.
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  bool zero_allowed = false;
};

}  // namespace sampleline::scenarios
