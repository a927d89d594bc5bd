#pragma once

// Scenario files: YAML in plant units, converted once into the SI config structs of
// plant_models/config.h. Every key is described by the schema (DescribeParameters), which
// also drives validation and `sampleline describe`.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/dem_config.h"
#include "dem/liggghts/liggghts_config.h"
#include "plant_models/config.h"
#include "plant_models/pile/segregation_landing.h"
#include "plant_models/stations/geometric_pass.h"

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

/// Where a value came from: a file position, or a `--set KEY=VALUE` flag (line 0).
struct Location {
  std::string file;
  int line = 0;  // 1-based; 0 when not known
  int column = 0;
};

/// A loaded, validated configuration.
struct Scenario {
  std::string source;       // file it came from ("<string>" for text)
  std::string description;  // free text from the file
  /// The line: LineConfig's defaults, the rigid stream at the transfer. The landing kernel
  /// the particle runs measured (plant::WithMeasuredLanding) is an option, set by its keys,
  /// not the default: the plant takes 8 vezin increments a cycle in its original settings
  /// and the rigid stream gives 8, the kernel 18; it was measured with a material that
  /// drains at 9-22 deg where the ore stands at 67 deg (issue 31), so the plant's
  /// observation is evidence against that material, not for the kernel
  /// (docs/segregation.md, "What is shipped").
  plant::LineConfig line;
  std::string pass_model = "geometric";  // "geometric" or "dem"
  /// Station-state samples and the 1 s twin status: "auto" (on for a live run, off for a
  /// run that is only logged), "on" or "off" (twin/twin.h, StateSamplesOn).
  std::string state_samples = "auto";
  int replicates = 1;
  /// The LIGGGHTS engine's own settings (`dem.liggghts_ranks`, `dem.liggghts_hostfile`);
  /// its `dem` member is not read: twin/dem_factory gives the engine `dem` below.
  dem::liggghts::LiggghtsConfig liggghts;
  /// The particle stage's configuration (`dem:`): the schema binds its keys to the engines'
  /// struct itself, so every default is dem/dem_config.h's. twin/dem_factory adds what the
  /// plant gives (belt 2 throws the stream) and the soft law's time step.
  dem::DemConfig dem;
  /// The geometric pass model's settings (`geometric:`): the edge rebound as measured on
  /// the particle stage unless the scenario says otherwise.
  plant::GeometricPassOptions geometric{.edge_rebound_fraction =
                                            plant::kMeasuredEdgeReboundFraction};
  /// Where each key that was given came from (schema key, or list key such as
  /// "faults[0].time_s"): the cross-field checks blame a key at its own position.
  std::map<std::string, Location> where;
};

/// One `--set KEY=VALUE` flag: applied over the loaded file before validation.
struct Override {
  std::string key;
  std::string value;   // YAML text: a number, a word, or a flow list for list keys
  std::string origin;  // "--set KEY=VALUE", as the user typed it (for messages)
};

/// Parses the text of `--set` flags ("KEY=VALUE"). @throws ScenarioError naming the flag.
std::vector<Override> ParseOverrides(const std::vector<std::string>& flags);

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

/// The cross-field checks (the one place for them), after every change (also run by
/// LoadScenario). Each error is located at the key it blames (Scenario::where).
void ValidateScenario(const Scenario& scenario);

/// Whether `path` holds a sweep or study file (a mapping with `base` or `include`) rather
/// than a scenario. Never throws: an unreadable file is "not a sweep".
bool IsSweepFile(const std::filesystem::path& path);

/// Caps on what a file may make the loader do (docs/scenarios.md, "Validation and caps").
inline constexpr std::size_t kMaxFileBytes = 1 << 20;  // 1 MiB per scenario or sweep file
inline constexpr int kMaxNesting = 32;                 // mappings/lists inside each other
inline constexpr std::size_t kMaxNodes = 100000;       // YAML nodes walked per file
inline constexpr int kMaxIncludeDepth = 4;             // study -> study -> ... -> sweep
inline constexpr int kMaxIncludedFiles = 64;           // files read through include: per load
inline constexpr std::size_t kMaxSweeps = 256;         // sweeps per study
inline constexpr std::size_t kMaxSweepValues = 1000;   // values per sweep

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
/// `overrides` apply to every sweep's base scenario.
std::vector<SweepSpec> LoadSweeps(const std::filesystem::path& path,
                                  const std::vector<Override>& overrides = {});

}  // namespace sampleline::scenarios
