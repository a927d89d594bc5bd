#include "twin/csv_fields.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace sampleline::twin {

void BadCsvField(const std::filesystem::path& path, int line, const std::string& column,
                 const std::string& value, const std::string& allowed) {
  throw std::invalid_argument(path.string() + ":" + std::to_string(line) + ": " + column + " '" +
                              value + "': " + allowed);
}

double CsvNumber(const std::filesystem::path& path, int line, const std::string& column,
                 const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    BadCsvField(path, line, column, text, "expected a finite number");
  }
  return v;
}

long long CsvInteger(const std::filesystem::path& path, int line, const std::string& column,
                     const std::string& text) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') BadCsvField(path, line, column, text, "expected an integer");
  return v;
}

std::vector<std::string> SplitCsvRow(const std::string& text) {
  std::vector<std::string> f;
  std::stringstream row(text);
  for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
  if (!text.empty() && text.back() == ',') f.emplace_back();
  return f;
}

}  // namespace sampleline::twin
