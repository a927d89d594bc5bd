#include "twin/analysis/csv_fields.h"

#include <cmath>
#include <cstdlib>
#include <iomanip>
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

std::size_t CsvSizeClass(const std::filesystem::path& path, int line, const std::string& class_text,
                         const std::string& diameter_text, const plant::MaterialConfig& material) {
  const auto classes = static_cast<long>(material.classes.size());
  char* end = nullptr;
  const long c = std::strtol(class_text.c_str(), &end, 10);
  if (class_text.empty() || *end != '\0' || c < 0 || c >= classes) {
    BadCsvField(
        path, line, "class", class_text,
        "expected a class index 0.." + std::to_string(classes - 1) + " of the scenario's material");
  }
  const double d = CsvNumber(path, line, "diameter_m", diameter_text);
  const double want = material.classes[static_cast<std::size_t>(c)].diameter_m;
  if (std::fabs(d - want) > 1e-6 * want) {
    std::ostringstream m;
    m << std::setprecision(9) << want;
    BadCsvField(path, line, "diameter_m", diameter_text,
                "class " + class_text + " of the scenario's material is " + m.str() + " m");
  }
  return static_cast<std::size_t>(c);
}

std::vector<std::string> SplitCsvRow(const std::string& text) {
  std::vector<std::string> f;
  std::stringstream row(text);
  for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
  if (!text.empty() && text.back() == ',') f.emplace_back();
  return f;
}

}  // namespace sampleline::twin
