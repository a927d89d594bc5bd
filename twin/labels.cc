#include "twin/labels.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace sampleline::twin {

std::string ClassLabel(double size_mm) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f", std::round(size_mm * 1e6) / 1e6);
  std::string s = text;
  // Shortest decimal: drop trailing zeros, then a bare point.
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s + " mm";
}

std::string ReplicateLogName(int index) {
  return "replicate_" + std::to_string(HumanNumber(index)) + ".lcmlog";
}

}  // namespace sampleline::twin
