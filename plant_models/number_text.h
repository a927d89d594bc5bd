#pragma once

// How a figure is written in a message, a table or a report: the one pair of number
// formats every layer above the kernel uses (checks' texts, the lab's reports, the
// schema's defaults, the twin's tables). Header-only, part of the plant's boundary
// (sampleline_plant_boundary), so that the engines and the lab use it without the stations.

#include <iomanip>
#include <sstream>
#include <string>

namespace sampleline::plant {

/// `value` with `decimals` digits after the point, as the tables print figures:
/// Fixed(12.5, 2) -> "12.50" (iostream's std::fixed).
inline std::string Fixed(double value, int decimals) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << value;
  return os.str();
}

/// `value` in at most `digits` significant digits, as iostream's default format prints it:
/// Significant(0.000125, 2) -> "0.00013", Significant(2.5e-7, 3) -> "2.5e-07".
inline std::string Significant(double value, int digits) {
  std::ostringstream os;
  os << std::setprecision(digits) << value;
  return os.str();
}

}  // namespace sampleline::plant
