#pragma once

// Scenario files: YAML in plant units, converted once into the SI config structs of
// plant_models/config.h. Every key is described by the schema (DescribeParameters), which
// also drives validation and `sampleline describe`.

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "plant_models/config.h"

namespace sampleline::scenarios {

/// A located input error: one line, "FILE:LINE:COL: KEY: PROBLEM (value V; allowed: A)".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key, std::string value,
                std::string problem, std::string allowed);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when not known
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string file_;
  int line_, column_;
  std::string key_, value_, allowed_;
};

/// A loaded, validated configuration.
struct Scenario {
  std::string source;       // file it came from ("<string>" for text)
  std::string description;  // free text from the file
  plant::LineConfig line;
  std::string pass_model = "geometric";  // "geometric" or "dem"
  int replicates = 1;
  /// Settings of the particle stage, by key (plant units as written); validated by dem/.
  std::map<std::string, double> dem;
};

/// One entry of the schema, in plant units, for `describe` and error messages.
struct ParameterInfo {
  std::string key;   // "primary.cutter_speed_cm_per_s"
  std::string type;  // "number", "integer", "boolean", "text", "list"
  std::string unit;  // "cm/s"; empty when dimensionless
  std::string default_text;
  std::string allowed;  // "> 0 and <= 500"
  std::string meaning;
  bool required = false;
};

/// The whole schema, in file order.
std::vector<ParameterInfo> DescribeParameters();

/// A parameter's value in a loaded scenario, in plant units, for results and reports.
struct ResolvedParameter {
  std::string key;
  std::string unit;
  std::string value;          // as `describe` prints a default ("60", "true", "2.5 mm 25 %")
  std::string default_value;  // the schema's default, same format
  bool is_default = false;    // value == default_value
};

/// Every schema parameter (lists and the dem map included) with its value in `scenario`,
/// in schema order.
std::vector<ResolvedParameter> ResolveParameters(const Scenario& scenario);

/// @throws ScenarioError on any problem with the file (never anything else for bad input).
Scenario LoadScenario(const std::filesystem::path& path);
/// `file_name` is used in error messages.
Scenario LoadScenarioText(const std::string& text, const std::string& file_name);

/// Sets one schema parameter by key in plant units (as a sweep does), with the same
/// validation as in a file. @throws ScenarioError naming `origin`.
void SetParameter(Scenario& scenario, const std::string& key, double value,
                  const std::string& origin);

/// Cross-field checks after every change (also run by LoadScenario).
void ValidateScenario(const Scenario& scenario);

// ---- Sweeps ----------------------------------------------------------------------------

/// One sweep: a base scenario, one parameter, its values, replicates (seeds derived).
struct SweepSpec {
  std::string name;
  std::string source;  // the sweep file
  Scenario base;
  std::string parameter;  // schema key, plant units
  std::vector<double> values;
  int replicates = 3;
  std::uint64_t seed = 1;
};

/// A sweep file, or a study file that includes several sweep files (`include:`).
/// @throws ScenarioError.
std::vector<SweepSpec> LoadSweeps(const std::filesystem::path& path);

}  // namespace sampleline::scenarios
