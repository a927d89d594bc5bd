#pragma once

// Scenario files: YAML in plant units, converted once into the SI config structs of
// plant_models/config.h. Every key is described by the schema (DescribeParameters), which
// also drives validation and `sampleline describe`.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/input_caps.h"
#include "scenarios/override.h"
#include "scenarios/parameter_info.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_error.h"
#include "scenarios/validate.h"

namespace sampleline::scenarios {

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

/// Every schema parameter (the lists included) with its value in `scenario`,
/// in schema order.
std::vector<ResolvedParameter> ResolveParameters(const Scenario& scenario);
/// The same with every number written exactly (the shortest text that reads back as the
/// same double), for a configuration's fingerprint (twin/run_fingerprint.h).
std::vector<ResolvedParameter> ExactParameters(const Scenario& scenario);

/// @throws ScenarioError on any problem with the file or an override (never anything
/// else for bad input).
Scenario LoadScenario(const std::filesystem::path& path,
                      const std::vector<Override>& overrides = {});
/// `file_name` is used in error messages.
Scenario LoadScenarioText(const std::string& text, const std::string& file_name,
                          const std::vector<Override>& overrides = {});
/// The built-in defaults with `overrides` applied and validated (check-timing --log
/// without a scenario file).
Scenario DefaultScenario(const std::vector<Override>& overrides);

/// Sets one schema parameter by key in plant units (as a sweep does), with the same
/// validation as in a file. @throws ScenarioError naming `origin`.
void SetParameter(Scenario& scenario, const std::string& key, double value,
                  const std::string& origin);

/// Whether `path` holds a sweep or study file (a mapping with `base` or `include`) rather
/// than a scenario. Never throws: an unreadable file is "not a sweep".
bool IsSweepFile(const std::filesystem::path& path);

// ---- Sweeps ----------------------------------------------------------------------------

/// One sweep: a base scenario, one parameter and its values (or a grid: two), replicates
/// (seeds derived).
struct SweepSpec {
  std::string name;
  std::string source;  // the sweep file
  Scenario base;
  std::string parameter;  // schema key, plant units
  std::vector<double> values;
  /// A grid's second parameter (the sweep file's `by:`) and its values; "": one parameter.
  /// The points are every pair, the first parameter's values outer.
  std::string parameter_2;
  std::vector<double> values_2;
  int replicates = 3;
  std::uint64_t seed = 1;

  bool grid() const { return !parameter_2.empty(); }
  std::size_t PointCount() const { return values.size() * (grid() ? values_2.size() : 1); }
  /// Point k's values: the first parameter's and (a grid) the second's.
  double Value(std::size_t k) const { return values[grid() ? k / values_2.size() : k]; }
  double Value2(std::size_t k) const { return values_2[k % values_2.size()]; }
};

/// A sweep file, or a study file that includes several sweep files (`include:`).
/// @throws ScenarioError.
/// `overrides` apply to every sweep's base scenario.
std::vector<SweepSpec> LoadSweeps(const std::filesystem::path& path,
                                  const std::vector<Override>& overrides = {});

}  // namespace sampleline::scenarios
