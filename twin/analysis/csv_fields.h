#pragma once

// Reading the fields of a data CSV (the particle runs' files that `sampleline calibrate`
// commands read): every bad field is reported as `file:line: column 'value': what is
// allowed` (std::invalid_argument).

#include <filesystem>
#include <string>
#include <vector>

#include "plant_models/config.h"

namespace sampleline::twin {

[[noreturn]] void BadCsvField(const std::filesystem::path& path, int line,
                              const std::string& column, const std::string& value,
                              const std::string& allowed);

/// A finite number, the whole field.
double CsvNumber(const std::filesystem::path& path, int line, const std::string& column,
                 const std::string& text);

/// An integer, the whole field.
long long CsvInteger(const std::filesystem::path& path, int line, const std::string& column,
                     const std::string& text);

/// The size class of a row: `class_text` an index into `material`'s classes and
/// `diameter_text` that class's diameter (m, to 1e-6 relative). Returns the index.
std::size_t CsvSizeClass(const std::filesystem::path& path, int line, const std::string& class_text,
                         const std::string& diameter_text, const plant::MaterialConfig& material);

/// The comma-separated fields of a row (no quoting: the files hold numbers and words).
std::vector<std::string> SplitCsvRow(const std::string& text);

}  // namespace sampleline::twin
