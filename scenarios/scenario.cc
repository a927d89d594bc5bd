#include "scenarios/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

namespace sampleline::scenarios {
namespace {

std::string FormatNumber(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// ---- The schema -----------------------------------------------------------------------

enum class Type { kNumber, kInteger, kBoolean, kText };

struct Param {
  std::string key;
  Type type = Type::kNumber;
  std::string unit;
  std::string meaning;
  double scale = 1.0;  // SI value = file value * scale (angles: deg -> rad, and so on)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
  bool required = false;
  std::vector<std::string> choices;  // kText with a closed set
  // Accessors on the scenario (exactly one is set, by type).
  std::function<double&(Scenario&)> number;
  std::function<int&(Scenario&)> integer;
  std::function<std::uint64_t&(Scenario&)> integer64;
  std::function<bool&(Scenario&)> boolean;
  std::function<std::string&(Scenario&)> text;
};

std::string AllowedText(const Param& p) {
  switch (p.type) {
    case Type::kBoolean:
      return "true or false";
    case Type::kText:
      if (p.choices.empty()) return "text";
      {
        std::string s = "one of";
        for (const auto& c : p.choices) s += " '" + c + "'";
        return s;
      }
    case Type::kNumber:
    case Type::kInteger: {
      std::string s = p.type == Type::kInteger ? "a whole number" : "a number";
      const bool has_min = std::isfinite(p.min), has_max = std::isfinite(p.max);
      if (has_min) s += std::string(p.min_inclusive ? " >= " : " > ") + FormatNumber(p.min);
      if (has_min && has_max) s += " and";
      if (has_max) s += std::string(p.max_inclusive ? " <= " : " < ") + FormatNumber(p.max);
      if (!p.unit.empty()) s += " (" + p.unit + ")";
      return s;
    }
  }
  return "";
}

// Builders keep the table below readable.
Param Number(std::string key, std::string unit, double scale, double min, double max,
             std::string meaning, std::function<double&(Scenario&)> field,
             bool min_inclusive = false) {
  Param p;
  p.key = std::move(key);
  p.unit = std::move(unit);
  p.scale = scale;
  p.min = min;
  p.max = max;
  p.min_inclusive = min_inclusive;
  p.meaning = std::move(meaning);
  p.number = std::move(field);
  return p;
}
Param NonNegative(std::string key, std::string unit, double scale, double max, std::string meaning,
                  std::function<double&(Scenario&)> field) {
  return Number(std::move(key), std::move(unit), scale, 0.0, max, std::move(meaning),
                std::move(field), /*min_inclusive=*/true);
}
Param Integer(std::string key, int min, int max, std::string meaning,
              std::function<int&(Scenario&)> field) {
  Param p;
  p.key = std::move(key);
  p.type = Type::kInteger;
  p.min = min;
  p.max = max;
  p.meaning = std::move(meaning);
  p.integer = std::move(field);
  return p;
}
Param Boolean(std::string key, std::string meaning, std::function<bool&(Scenario&)> field) {
  Param p;
  p.key = std::move(key);
  p.type = Type::kBoolean;
  p.meaning = std::move(meaning);
  p.boolean = std::move(field);
  return p;
}
Param Text(std::string key, std::vector<std::string> choices, std::string meaning,
           std::function<std::string&(Scenario&)> field) {
  Param p;
  p.key = std::move(key);
  p.type = Type::kText;
  p.choices = std::move(choices);
  p.meaning = std::move(meaning);
  p.text = std::move(field);
  return p;
}

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMm = 1e-3, kCm = 1e-2, kPct = 1e-2;
constexpr double kTph = 1000.0 / 3600.0;  // t/h -> kg/s
constexpr double kGcm3 = 1000.0;          // g/cm3 -> kg/m3
constexpr double kBig = 1e9;

const std::vector<Param>& Schema() {
  static const std::vector<Param> schema = [] {
    std::vector<Param> s;
    {
      Param name = Text("name", {}, "Name of the configuration (used in results and on the bus)",
                        [](Scenario& c) -> std::string& { return c.line.name; });
      name.required = true;
      s.push_back(std::move(name));
    }
    s.push_back(Text("description", {}, "Free text describing the configuration",
                     [](Scenario& c) -> std::string& { return c.description; }));
    {
      Param seed;
      seed.key = "seed";
      seed.type = Type::kInteger;
      seed.min = 0;
      seed.max = 1.8e19;
      seed.meaning =
          "Scenario seed; every component's random stream and each replicate's seed derive from it";
      seed.integer64 = [](Scenario& c) -> std::uint64_t& { return c.line.seed; };
      s.push_back(std::move(seed));
    }
    s.push_back(Integer("cycles", 1, 10000, "Primary cuts to simulate, each with its vezin cycle",
                        [](Scenario& c) -> int& { return c.line.cycles; }));
    s.push_back(Integer("replicates", 1, 1000, "Replicates of the run (differing only in seed)",
                        [](Scenario& c) -> int& { return c.replicates; }));
    s.push_back(Text(
        "pass_model", {"geometric", "dem"},
        "What resolves each vezin cutter pass: the geometric model or the Bullet particle stage",
        [](Scenario& c) -> std::string& { return c.pass_model; }));
    s.push_back(NonNegative("state_sample_period_s", "s", 1.0, 3600,
                            "Period of station-state samples on the bus (0: none)",
                            [](Scenario& c) -> double& { return c.line.state_sample_period_s; }));

    // Material (plant.md, "The ore").
    s.push_back(Number(
        "material.particle_density_g_per_cm3", "g/cm3", kGcm3, 0, 25, "Particle (solid) density",
        [](Scenario& c) -> double& { return c.line.material.particle_density_kg_per_m3; }));
    s.push_back(Number("material.bulk_density_g_per_cm3", "g/cm3", kGcm3, 0, 25,
                       "Bulk density of the ore as it lies on a belt", [](Scenario& c) -> double& {
                         return c.line.material.bulk_density_kg_per_m3;
                       }));
    s.push_back(
        NonNegative("material.moisture_pct", "%", kPct, 100, "Moisture, wet basis",
                    [](Scenario& c) -> double& { return c.line.material.moisture_fraction; }));
    s.push_back(Number(
        "material.internal_friction_angle_deg", "deg", kDeg, 0, 90, "Internal angle of friction",
        [](Scenario& c) -> double& { return c.line.material.internal_friction_angle_rad; }));
    s.push_back(Number("material.repose_angle_deg", "deg", kDeg, 0, 90,
                       "Angle of repose: the slope of the pile laid on belt 1",
                       [](Scenario& c) -> double& { return c.line.material.repose_angle_rad; }));
    s.push_back(Number("material.drawdown_angle_deg", "deg", kDeg, 0, 90, "Draw-down angle",
                       [](Scenario& c) -> double& { return c.line.material.drawdown_angle_rad; }));
    s.push_back(Number("material.top_size_mm", "mm", kMm, 0, 1000,
                       "Top size D (d95 / largest class) used by the sampling rules",
                       [](Scenario& c) -> double& { return c.line.material.top_size_m; }));

    // Feed.
    s.push_back(Number("feed.feed_rate_t_per_h", "t/h", kTph, 0, 10000,
                       "Combined solids rate of both feeders (studied range 60-120 t/h)",
                       [](Scenario& c) -> double& { return c.line.feed.total_rate_kg_per_s; }));
    s.push_back(NonNegative("feed.rate_fluctuation_pct", "%", kPct, 100,
                            "Relative amplitude of a sinusoidal feed-rate fluctuation",
                            [](Scenario& c) -> double& { return c.line.feed.rate_fluctuation; }));
    s.push_back(Number(
        "feed.rate_fluctuation_period_s", "s", 1.0, 0, kBig, "Period of the feed-rate fluctuation",
        [](Scenario& c) -> double& { return c.line.feed.rate_fluctuation_period_s; }));
    s.push_back(NonNegative("feed.composition_drift_pct", "%", kPct, 100,
                            "Slow shift of the fines fraction (absolute, percentage points)",
                            [](Scenario& c) -> double& { return c.line.feed.composition_drift; }));
    s.push_back(Number(
        "feed.composition_drift_period_s", "s", 1.0, 0, kBig, "Period of the size make-up drift",
        [](Scenario& c) -> double& { return c.line.feed.composition_drift_period_s; }));
    s.push_back(
        Number("feed.stream_width_mm", "mm", kMm, 0, 10000,
               "Width of the falling stream along the primary cutter's path (assumed 300 mm)",
               [](Scenario& c) -> double& { return c.line.feed.stream_width_m; }));

    // Primary cross-cut sampler.
    s.push_back(Number("primary.aperture_mm", "mm", kMm, 0, 1000,
                       "Primary cutter aperture (assumed 50 mm)",
                       [](Scenario& c) -> double& { return c.line.primary.aperture_m; }));
    s.push_back(Number("primary.cutter_speed_cm_per_s", "cm/s", kCm, 0, 500,
                       "Primary cutter travel speed across the stream (45 original, 34 improved)",
                       [](Scenario& c) -> double& { return c.line.primary.speed_m_per_s; }));
    s.push_back(
        Number("primary.acceleration_m_per_s2", "m/s2", 1.0, 0, 1000,
               "Primary cutter acceleration from park (assumed)",
               [](Scenario& c) -> double& { return c.line.primary.acceleration_m_per_s2; }));
    s.push_back(
        Number("primary.deceleration_m_per_s2", "m/s2", 1.0, 0, 1000,
               "Primary cutter deceleration into park (assumed)",
               [](Scenario& c) -> double& { return c.line.primary.deceleration_m_per_s2; }));
    s.push_back(
        NonNegative("primary.park_clearance_mm", "mm", kMm, 10000,
                    "Distance from each park position to the near edge of the stream (assumed)",
                    [](Scenario& c) -> double& { return c.line.primary.park_clearance_m; }));
    s.push_back(Number("primary.cut_interval_s", "s", 1.0, 0, kBig,
                       "Time between primary cuts (assumed 10 min)",
                       [](Scenario& c) -> double& { return c.line.primary.cut_interval_s; }));
    s.push_back(NonNegative("primary.first_cut_s", "s", 1.0, kBig, "Time of the first cut command",
                            [](Scenario& c) -> double& { return c.line.primary.first_cut_s; }));
    s.push_back(
        NonNegative("primary.discharge_delay_s", "s", 1.0, 3600,
                    "From the cutter leaving the stream to its discharge reaching belt 1",
                    [](Scenario& c) -> double& { return c.line.primary.discharge_delay_s; }));
    s.push_back(Number("primary.discharge_duration_s", "s", 1.0, 0, 3600,
                       "How long the cutter's continuous discharge onto belt 1 lasts",
                       [](Scenario& c) -> double& { return c.line.primary.discharge_duration_s; }));

    // Belts.
    for (int b = 1; b <= 2; ++b) {
      const std::string k = "belts.belt_" + std::to_string(b) + ".";
      auto belt = [b](Scenario& c) -> plant::BeltConfig& {
        return b == 1 ? c.line.belts.belt_1 : c.line.belts.belt_2;
      };
      s.push_back(Number(k + "speed_cm_per_s", "cm/s", kCm, 0, 1000,
                         b == 1 ? "Sample belt 1 speed (3 original, 1.5 improved)"
                                : "Sample belt 2 speed (assumed 10 cm/s)",
                         [belt](Scenario& c) -> double& { return belt(c).speed_m_per_s; }));
      s.push_back(Number(k + "length_m", "m", 1.0, 0, 1000,
                         "From where the burden lands to the head pulley (derived)",
                         [belt](Scenario& c) -> double& { return belt(c).length_m; }));
      s.push_back(Number(k + "width_mm", "mm", kMm, 0, 5000, "Belt width the pile spreads on",
                         [belt](Scenario& c) -> double& { return belt(c).width_m; }));
    }
    s.push_back(NonNegative("belts.transfer_time_s", "s", 1.0, 600,
                            "Drop time at the transfer point from belt 1 to belt 2",
                            [](Scenario& c) -> double& { return c.line.belts.transfer_time_s; }));
    s.push_back(Boolean("belts.segregation.enabled", "Size segregation of the pile on the belts",
                        [](Scenario& c) -> bool& { return c.line.belts.segregation.enabled; }));
    s.push_back(NonNegative(
        "belts.segregation.percolation_scale_m", "m", 1.0, 1,
        "Percolation velocity scale S0 (0: the model's documented default)",
        [](Scenario& c) -> double& { return c.line.belts.segregation.percolation_scale_m; }));
    s.push_back(NonNegative(
        "belts.segregation.belt_shear_rate_1_per_s", "1/s", 1.0, 1e4,
        "Shear rate in the pile on a moving belt (0: documented default)",
        [](Scenario& c) -> double& { return c.line.belts.segregation.belt_shear_rate_1_per_s; }));
    s.push_back(NonNegative("belts.segregation.transfer_shear_rate_1_per_s", "1/s", 1.0, 1e4,
                            "Shear rate at a transfer point (0: documented default)",
                            [](Scenario& c) -> double& {
                              return c.line.belts.segregation.transfer_shear_rate_1_per_s;
                            }));
    s.push_back(NonNegative(
        "belts.segregation.diffusion_scale", "", 1.0, 100,
        "Shear-diffusion coefficient scale k in D = k gamma_dot d^2 (0: default)",
        [](Scenario& c) -> double& { return c.line.belts.segregation.diffusion_scale; }));
    s.push_back(Integer("belts.segregation.grid_cells", 2, 2000, "Grid cells along the pile",
                        [](Scenario& c) -> int& { return c.line.belts.segregation.grid_cells; }));
    s.push_back(Integer("belts.segregation.grid_layers", 1, 200,
                        "Grid layers through the pile's depth",
                        [](Scenario& c) -> int& { return c.line.belts.segregation.grid_layers; }));

    // Vezin.
    s.push_back(Number("vezin.aperture_mm", "mm", kMm, 0, 1000,
                       "Vezin cutter aperture at the stream (60 mm; study sweep 15-60)",
                       [](Scenario& c) -> double& { return c.line.vezin.aperture_m; }));
    s.push_back(Number("vezin.edge_angle_deg", "deg", kDeg, 0, 90,
                       "Cutter edge angle gamma (70 deg; study sweep 1-70)",
                       [](Scenario& c) -> double& { return c.line.vezin.edge_angle_rad; }));
    s.push_back(Number("vezin.inclination_deg", "deg", kDeg, 0, 90,
                       "Cutter inclination alpha to the horizontal (70 deg)",
                       [](Scenario& c) -> double& { return c.line.vezin.inclination_rad; }));
    s.push_back(Number("vezin.cutter_speed_cm_per_s", "cm/s", kCm, 0, 1000,
                       "Cutter speed at the cutting radius (45 cm/s; study sweep 45-105)",
                       [](Scenario& c) -> double& { return c.line.vezin.cutter_speed_m_per_s; }));
    s.push_back(
        Number("vezin.cutting_radius_mm", "mm", kMm, 0, 5000,
               "Radius of the stream centre from the rotor axis (derived from the 10 % split)",
               [](Scenario& c) -> double& { return c.line.vezin.cutting_radius_m; }));
    s.push_back(Number("vezin.blade_height_mm", "mm", kMm, 0, 2000, "Cutter blade height (assumed)",
                       [](Scenario& c) -> double& { return c.line.vezin.blade_height_m; }));
    s.push_back(Number(
        "vezin.stream_angle_deg", "deg", kDeg, -360, 360,
        "Angular position of the feed stream's centre",
        [](Scenario& c) -> double& { return c.line.vezin.stream_angle_rad; },
        /*min_inclusive=*/true));
    s.push_back(Number("vezin.stream_width_mm", "mm", kMm, 0, 2000,
                       "Width of the feed stream along the cutter path (assumed)",
                       [](Scenario& c) -> double& { return c.line.vezin.stream_width_m; }));
    s.push_back(Number("vezin.rotor.inertia_kg_m2", "kg m2", 1.0, 0, 1e6, "Rotor inertia (assumed)",
                       [](Scenario& c) -> double& { return c.line.vezin.rotor_inertia_kg_m2; }));
    s.push_back(Number("vezin.rotor.drag_n_m_s", "N m s", 1.0, 0, 1e6,
                       "Viscous drag on the rotor (assumed)",
                       [](Scenario& c) -> double& { return c.line.vezin.rotor_drag_n_m_s; }));
    s.push_back(NonNegative("vezin.rotor.drive_torque_n_m", "N m", 1.0, 1e6,
                            "Drive torque (0: drag times the target angular speed)",
                            [](Scenario& c) -> double& { return c.line.vezin.drive_torque_n_m; }));
    s.push_back(Number("vezin.rotor.creep_speed_pct", "%", kPct, 0, 100,
                       "Speed after the stop command, until the sensor sees the park flag",
                       [](Scenario& c) -> double& { return c.line.vezin.creep_speed_fraction; }));
    s.push_back(Number("vezin.rotor.brake_torque_n_m", "N m", 1.0, 0, 1e6,
                       "Brake torque at the park flag",
                       [](Scenario& c) -> double& { return c.line.vezin.brake_torque_n_m; }));
    s.push_back(Number(
        "vezin.park_angle_deg", "deg", kDeg, -360, 360,
        "Angle of the park flag (must be outside the stream)",
        [](Scenario& c) -> double& { return c.line.vezin.park_angle_rad; },
        /*min_inclusive=*/true));
    s.push_back(NonNegative("vezin.delay_s", "s", 1.0, kBig,
                            "Vezin start after each primary cut (120 s)",
                            [](Scenario& c) -> double& { return c.line.vezin.start_delay_s; }));
    s.push_back(Number("vezin.run_s", "s", 1.0, 0, kBig,
                       "How long the vezin runs each cycle (120 s)",
                       [](Scenario& c) -> double& { return c.line.vezin.run_duration_s; }));
    s.push_back(Number("vezin.sensor_timeout_s", "s", 1.0, 0, 3600,
                       "Backup stop when the position sensor never sees the flag",
                       [](Scenario& c) -> double& { return c.line.vezin.sensor_timeout_s; }));
    s.push_back(Number("collector.capacity_kg", "kg", 1.0, 0, 1e6, "Sample collector capacity",
                       [](Scenario& c) -> double& { return c.line.collector.capacity_kg; }));

    // Sampling-rule thresholds (physics.md).
    s.push_back(Number("rules.min_aperture_top_sizes", "D", 1.0, 0, 100,
                       "Minimum aperture in top sizes (3 D)",
                       [](Scenario& c) -> double& { return c.line.rules.min_aperture_top_sizes; }));
    s.push_back(Number("rules.min_aperture_mm", "mm", kMm, 0, 1000,
                       "Minimum aperture in any case (10 mm)",
                       [](Scenario& c) -> double& { return c.line.rules.min_aperture_m; }));
    s.push_back(Number("rules.max_cutter_speed_cm_per_s", "cm/s", kCm, 0, 1000,
                       "Maximum falling-stream cutter speed (60 cm/s)", [](Scenario& c) -> double& {
                         return c.line.rules.max_cutter_speed_m_per_s;
                       }));
    s.push_back(Number("rules.min_edge_angle_deg", "deg", kDeg, 0, 90,
                       "Minimum cutter edge angle (50 deg: below it fines pile on blade tops)",
                       [](Scenario& c) -> double& { return c.line.rules.min_edge_angle_rad; }));
    s.push_back(Integer("rules.min_increments", 1, 1000,
                        "Minimum vezin increments per primary increment (7)",
                        [](Scenario& c) -> int& { return c.line.rules.min_increments; }));
    return s;
  }();
  return schema;
}

// List sections: described here, parsed by hand below.
const std::vector<ParameterInfo>& ListInfos() {
  static const std::vector<ParameterInfo> infos = {
      {"material.classes", "list", "", "5 classes of plant.md",
       "items {size_mm > 0, mass_fraction_pct >= 0}; fractions sum to 100",
       "Size classes of the ore, one DEM particle size each", false},
      {"feed.feeders", "list", "", "feeder_1 50 %, feeder_2 50 %",
       "items {name, share_pct >= 0}; shares sum to 100", "Feeders discharging at the common point",
       false},
      {"faults", "list", "", "none",
       "items {kind: sensor_miss|feeder_trip|belt_stop|primary_stall, time_s >= 0, "
       "duration_s >= 0, target, count >= 1}",
       "Faults injected at given times", false},
      {"dem", "map", "", "the particle stage's defaults",
       "key: number pairs, checked by the particle stage",
       "Particle stage settings (see docs/dem.md)", false},
  };
  return infos;
}

// ---- Errors, suggestions ----------------------------------------------------------------

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string Suggest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = std::numeric_limits<int>::max();
  for (const auto& c : candidates) {
    const int d = EditDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Only a close match is a useful suggestion (a third of the word may differ).
  if (best.empty() || best_d > std::max(2, static_cast<int>(word.size()) / 3)) return "";
  return best;
}

struct Context {
  std::string file;
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key, const std::string& value,
                         const std::string& problem, const std::string& allowed) const {
    const YAML::Mark m = node.Mark();
    const bool known = m.line >= 0 && !node.IsNull();
    throw ScenarioError(file, known ? m.line + 1 : 0, known ? m.column + 1 : 0, key, value, problem,
                        allowed);
  }
};

std::string Scalar(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsSequence()) return "<list>";
  if (n.IsMap()) return "<map>";
  return "<empty>";
}

double ReadNumber(const Context& ctx, const YAML::Node& node, const std::string& key,
                  const std::string& allowed) {
  if (!node.IsScalar()) ctx.Fail(node, key, Scalar(node), "expected a number", allowed);
  const std::string& text = node.Scalar();
  double v = 0.0;
  std::size_t used = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::out_of_range&) {
    ctx.Fail(node, key, text, "number too large", allowed);
  } catch (const std::exception&) {
    ctx.Fail(node, key, text, "expected a number", allowed);
  }
  if (used != text.size()) ctx.Fail(node, key, text, "expected a number", allowed);
  if (!std::isfinite(v)) ctx.Fail(node, key, text, "number is not finite", allowed);
  return v;
}

void CheckRange(const Context& ctx, const YAML::Node& node, const Param& p, double v) {
  const bool below = p.min_inclusive ? v < p.min : v <= p.min;
  const bool above = p.max_inclusive ? v > p.max : v >= p.max;
  if (below || above) ctx.Fail(node, p.key, Scalar(node), "out of range", AllowedText(p));
}

void ApplyParam(const Context& ctx, const YAML::Node& node, const Param& p, Scenario& sc) {
  const std::string allowed = AllowedText(p);
  switch (p.type) {
    case Type::kNumber: {
      const double v = ReadNumber(ctx, node, p.key, allowed);
      CheckRange(ctx, node, p, v);
      p.number(sc) = v * p.scale;
      break;
    }
    case Type::kInteger: {
      const double v = ReadNumber(ctx, node, p.key, allowed);
      if (v != std::floor(v))
        ctx.Fail(node, p.key, node.Scalar(), "expected a whole number", allowed);
      CheckRange(ctx, node, p, v);
      if (p.integer64) {
        // Parse exactly: a double loses digits of large seeds.
        try {
          p.integer64(sc) = std::stoull(node.Scalar());
        } catch (const std::exception&) {
          ctx.Fail(node, p.key, node.Scalar(), "expected a whole number", allowed);
        }
      } else {
        p.integer(sc) = static_cast<int>(v);
      }
      break;
    }
    case Type::kBoolean: {
      bool b = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b)) {
        ctx.Fail(node, p.key, Scalar(node), "expected true or false", allowed);
      }
      p.boolean(sc) = b;
      break;
    }
    case Type::kText: {
      if (!node.IsScalar()) ctx.Fail(node, p.key, Scalar(node), "expected text", allowed);
      const std::string& t = node.Scalar();
      if (!p.choices.empty() &&
          std::find(p.choices.begin(), p.choices.end(), t) == p.choices.end()) {
        const std::string hint = Suggest(t, p.choices);
        ctx.Fail(node, p.key, t,
                 hint.empty() ? "not a known choice"
                              : "not a known choice (did you mean '" + hint + "'?)",
                 allowed);
      }
      p.text(sc) = t;
      break;
    }
  }
}

const Param* FindParam(const std::string& key) {
  for (const Param& p : Schema()) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

// Keys one level below `prefix` ("" for the top), for suggestions and section checks.
std::vector<std::string> ChildKeys(const std::string& prefix) {
  std::set<std::string> out;
  auto add = [&](const std::string& key) {
    if (key.compare(0, prefix.size(), prefix) != 0) return;
    const std::string rest = key.substr(prefix.size());
    out.insert(rest.substr(0, rest.find('.')));
  };
  for (const Param& p : Schema()) add(p.key);
  for (const auto& i : ListInfos()) add(i.key);
  return {out.begin(), out.end()};
}

void RequireMap(const Context& ctx, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) {
    ctx.Fail(
        node, key, Scalar(node), "expected a mapping of keys", "keys:" + [&] {
          std::string s;
          for (const auto& k : ChildKeys(key.empty() ? "" : key + ".")) s += " " + k;
          return s;
        }());
  }
}

void CheckKeys(const Context& ctx, const YAML::Node& map, const std::string& where,
               const std::vector<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      const std::string hint = Suggest(k, allowed);
      std::string all;
      for (const auto& a : allowed) {
        if (!all.empty()) all += ", ";
        all += a;
      }
      std::string key = where;
      if (!key.empty()) key += ".";
      key += k;
      ctx.Fail(kv.first, key, k,
               hint.empty() ? "unknown key" : "unknown key (did you mean '" + hint + "'?)",
               "keys here: " + all);
    }
  }
}

void ParseClasses(const Context& ctx, const YAML::Node& node, Scenario& sc) {
  const std::string key = "material.classes";
  const std::string allowed = "a list of {size_mm, mass_fraction_pct}";
  if (!node.IsSequence() || node.size() == 0)
    ctx.Fail(node, key, Scalar(node), "expected a non-empty list", allowed);
  std::vector<plant::SizeClass> classes;
  double sum = 0.0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string ik = key + "[" + std::to_string(i) + "]";
    if (!item.IsMap())
      ctx.Fail(item, ik, Scalar(item), "expected {size_mm, mass_fraction_pct}", allowed);
    CheckKeys(ctx, item, ik, {"size_mm", "mass_fraction_pct"});
    for (const char* req : {"size_mm", "mass_fraction_pct"}) {
      if (!item[req])
        ctx.Fail(item, ik + "." + req, "<missing>", "required key is missing", allowed);
    }
    const double size = ReadNumber(ctx, item["size_mm"], ik + ".size_mm", "> 0 (mm)");
    if (size <= 0 || size > 1000)
      ctx.Fail(item["size_mm"], ik + ".size_mm", item["size_mm"].Scalar(), "out of range",
               "> 0 and <= 1000 (mm)");
    const double frac = ReadNumber(ctx, item["mass_fraction_pct"], ik + ".mass_fraction_pct",
                                   ">= 0 and <= 100 (%)");
    if (frac < 0 || frac > 100)
      ctx.Fail(item["mass_fraction_pct"], ik + ".mass_fraction_pct",
               item["mass_fraction_pct"].Scalar(), "out of range", ">= 0 and <= 100 (%)");
    classes.push_back({size * kMm, frac * kPct});
    sum += frac;
  }
  if (std::fabs(sum - 100.0) > 1e-6) {
    ctx.Fail(node, key, FormatNumber(sum) + " %", "mass fractions do not add up to 100 %",
             "fractions summing to 100");
  }
  sc.line.material.classes = std::move(classes);
}

void ParseFeeders(const Context& ctx, const YAML::Node& node, Scenario& sc) {
  const std::string key = "feed.feeders";
  const std::string allowed = "a list of {name, share_pct}";
  if (!node.IsSequence() || node.size() == 0)
    ctx.Fail(node, key, Scalar(node), "expected a non-empty list", allowed);
  std::vector<plant::FeederConfig> feeders;
  double sum = 0.0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string ik = key + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) ctx.Fail(item, ik, Scalar(item), "expected {name, share_pct}", allowed);
    CheckKeys(ctx, item, ik, {"name", "share_pct"});
    if (!item["name"] || !item["name"].IsScalar())
      ctx.Fail(item, ik + ".name", "<missing>", "required key is missing", "text");
    if (!item["share_pct"])
      ctx.Fail(item, ik + ".share_pct", "<missing>", "required key is missing",
               ">= 0 and <= 100 (%)");
    const double share =
        ReadNumber(ctx, item["share_pct"], ik + ".share_pct", ">= 0 and <= 100 (%)");
    if (share < 0 || share > 100)
      ctx.Fail(item["share_pct"], ik + ".share_pct", item["share_pct"].Scalar(), "out of range",
               ">= 0 and <= 100 (%)");
    feeders.push_back({item["name"].Scalar(), share * kPct});
    sum += share;
  }
  if (std::fabs(sum - 100.0) > 1e-6) {
    ctx.Fail(node, key, FormatNumber(sum) + " %", "feeder shares do not add up to 100 %",
             "shares summing to 100");
  }
  sc.line.feed.feeders = std::move(feeders);
}

void ParseFaults(const Context& ctx, const YAML::Node& node, Scenario& sc) {
  const std::string key = "faults";
  const std::vector<std::string> kinds = {"sensor_miss", "feeder_trip", "belt_stop",
                                          "primary_stall"};
  if (!node.IsSequence()) ctx.Fail(node, key, Scalar(node), "expected a list", "a list of faults");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string ik = key + "[" + std::to_string(i) + "]";
    if (!item.IsMap())
      ctx.Fail(item, ik, Scalar(item), "expected a fault mapping",
               "{kind, time_s, duration_s, target, count}");
    CheckKeys(ctx, item, ik, {"kind", "time_s", "duration_s", "target", "count"});
    if (!item["kind"])
      ctx.Fail(item, ik + ".kind", "<missing>", "required key is missing",
               "sensor_miss, feeder_trip, belt_stop or primary_stall");
    if (!item["time_s"])
      ctx.Fail(item, ik + ".time_s", "<missing>", "required key is missing", "a number >= 0 (s)");
    plant::FaultConfig f;
    const std::string kind = Scalar(item["kind"]);
    const auto it = std::find(kinds.begin(), kinds.end(), kind);
    if (it == kinds.end()) {
      const std::string hint = Suggest(kind, kinds);
      ctx.Fail(
          item["kind"], ik + ".kind", kind,
          hint.empty() ? "unknown fault kind" : "unknown fault kind (did you mean '" + hint + "'?)",
          "sensor_miss, feeder_trip, belt_stop or primary_stall");
    }
    f.kind = static_cast<plant::FaultConfig::Kind>(it - kinds.begin());
    f.time_s = ReadNumber(ctx, item["time_s"], ik + ".time_s", ">= 0 (s)");
    if (f.time_s < 0)
      ctx.Fail(item["time_s"], ik + ".time_s", item["time_s"].Scalar(), "out of range",
               "a number >= 0 (s)");
    if (item["duration_s"]) {
      f.duration_s = ReadNumber(ctx, item["duration_s"], ik + ".duration_s", ">= 0 (s)");
      if (f.duration_s < 0)
        ctx.Fail(item["duration_s"], ik + ".duration_s", item["duration_s"].Scalar(),
                 "out of range", "a number >= 0 (s)");
    }
    const bool needs_target = f.kind == plant::FaultConfig::Kind::kFeederTrip ||
                              f.kind == plant::FaultConfig::Kind::kBeltStop;
    if (item["target"]) f.target = Scalar(item["target"]);
    if (needs_target && f.target.empty()) {
      ctx.Fail(item, ik + ".target", "<missing>", "required for " + kind,
               kind == "belt_stop" ? "sample_belt_1 or sample_belt_2" : "a feeder name");
    }
    if (item["count"]) {
      const double c = ReadNumber(ctx, item["count"], ik + ".count", "a whole number >= 1");
      if (c < 1 || c != std::floor(c) || c > 1e6)
        ctx.Fail(item["count"], ik + ".count", item["count"].Scalar(), "out of range",
                 "a whole number >= 1");
      f.count = static_cast<int>(c);
    }
    sc.line.faults.push_back(f);
  }
}

void ParseDem(const Context& ctx, const YAML::Node& node, Scenario& sc) {
  if (!node.IsMap()) ctx.Fail(node, "dem", Scalar(node), "expected a mapping", "key: number pairs");
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    sc.dem[k] = ReadNumber(ctx, kv.second, "dem." + k, "a number");
  }
}

void Walk(const Context& ctx, const YAML::Node& map, const std::string& prefix, Scenario& sc,
          std::set<std::string>& seen) {
  CheckKeys(ctx, map, prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1), ChildKeys(prefix));
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.as<std::string>();
    const YAML::Node value = kv.second;
    if (const Param* p = FindParam(key)) {
      if (value.IsNull()) ctx.Fail(kv.first, key, "<empty>", "has no value", AllowedText(*p));
      ApplyParam(ctx, value, *p, sc);
      seen.insert(key);
    } else if (key == "material.classes") {
      ParseClasses(ctx, value, sc);
    } else if (key == "feed.feeders") {
      ParseFeeders(ctx, value, sc);
    } else if (key == "faults") {
      ParseFaults(ctx, value, sc);
    } else if (key == "dem") {
      ParseDem(ctx, value, sc);
    } else {
      RequireMap(ctx, value, key);
      Walk(ctx, value, key + ".", sc, seen);
    }
  }
}

Scenario Parse(const YAML::Node& root, const std::string& file) {
  const Context ctx{file};
  if (!root || root.IsNull()) {
    throw ScenarioError(file, 0, 0, "", "", "the file is empty", "a mapping with at least 'name'");
  }
  if (!root.IsMap())
    ctx.Fail(root, "", Scalar(root), "expected a mapping of keys at the top",
             "a mapping with at least 'name'");
  Scenario sc;
  sc.source = file;
  std::set<std::string> seen;
  Walk(ctx, root, "", sc, seen);
  for (const Param& p : Schema()) {
    if (p.required && !seen.count(p.key)) {
      throw ScenarioError(file, 1, 1, p.key, "<missing>", "required key is missing",
                          AllowedText(p));
    }
  }
  ValidateScenario(sc);
  return sc;
}

YAML::Node ParseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file, e.mark.line + 1, e.mark.column + 1, "", "",
                        "YAML syntax error: " + e.msg, "valid YAML");
  }
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ScenarioError(path.string(), 0, 0, "", "", "cannot open the file",
                        "a readable YAML file");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key,
                             std::string value, std::string problem, std::string allowed)
    : std::runtime_error([&] {
        std::string s = file;
        if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
        s += ": ";
        if (!key.empty()) s += key + ": ";
        s += problem;
        if (!value.empty() || !allowed.empty()) {
          s += " (";
          if (!value.empty()) s += "value " + value;
          if (!value.empty() && !allowed.empty()) s += "; ";
          if (!allowed.empty()) s += "allowed: " + allowed;
          s += ")";
        }
        return s;
      }()),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

std::vector<ParameterInfo> DescribeParameters() {
  std::vector<ParameterInfo> out;
  Scenario defaults;
  for (const Param& p : Schema()) {
    ParameterInfo info;
    info.key = p.key;
    info.unit = p.unit;
    info.allowed = AllowedText(p);
    info.meaning = p.meaning;
    info.required = p.required;
    switch (p.type) {
      case Type::kNumber:
        info.type = "number";
        info.default_text = FormatNumber(p.number(defaults) / p.scale);
        break;
      case Type::kInteger:
        info.type = "integer";
        info.default_text = p.integer64 ? std::to_string(p.integer64(defaults))
                                        : std::to_string(p.integer(defaults));
        break;
      case Type::kBoolean:
        info.type = "boolean";
        info.default_text = p.boolean(defaults) ? "true" : "false";
        break;
      case Type::kText:
        info.type = "text";
        info.default_text = p.required ? "(required)" : p.text(defaults);
        if (info.default_text.empty()) info.default_text = "(empty)";
        break;
    }
    out.push_back(std::move(info));
  }
  for (const auto& i : ListInfos()) out.push_back(i);
  return out;
}

std::vector<ResolvedParameter> ResolveParameters(const Scenario& scenario) {
  // The accessors take a mutable scenario; a copy keeps the caller's const.
  Scenario sc = scenario, defaults;
  auto value_text = [](const Param& p, Scenario& c) -> std::string {
    switch (p.type) {
      case Type::kNumber:
        return FormatNumber(p.number(c) / p.scale);
      case Type::kInteger:
        return p.integer64 ? std::to_string(p.integer64(c)) : std::to_string(p.integer(c));
      case Type::kBoolean:
        return p.boolean(c) ? "true" : "false";
      case Type::kText:
        return p.text(c);
    }
    return "";
  };
  std::vector<ResolvedParameter> out;
  for (const Param& p : Schema()) {
    ResolvedParameter r{p.key, p.unit, value_text(p, sc), value_text(p, defaults), false};
    r.is_default = r.value == r.default_value;
    out.push_back(std::move(r));
  }
  // The lists, written out item by item.
  auto classes = [](const Scenario& c) {
    std::string s;
    for (const auto& k : c.line.material.classes) {
      s += (s.empty() ? "" : ", ") + FormatNumber(k.diameter_m * 1e3) + " mm " +
           FormatNumber(k.mass_fraction * 100.0) + " %";
    }
    return s;
  };
  auto feeders = [](const Scenario& c) {
    std::string s;
    for (const auto& f : c.line.feed.feeders)
      s += (s.empty() ? "" : ", ") + f.name + " " + FormatNumber(f.share * 100.0) + " %";
    return s;
  };
  auto faults = [](const Scenario& c) {
    static const char* const kKinds[] = {"sensor_miss", "feeder_trip", "belt_stop",
                                         "primary_stall"};
    std::string s;
    for (const auto& f : c.line.faults) {
      s += (s.empty() ? "" : "; ") + std::string(kKinds[static_cast<int>(f.kind)]) + " at " +
           FormatNumber(f.time_s) + " s";
      if (f.duration_s > 0) s += " for " + FormatNumber(f.duration_s) + " s";
      if (!f.target.empty()) s += " on " + f.target;
      if (f.kind == plant::FaultConfig::Kind::kSensorMiss) s += " x" + std::to_string(f.count);
    }
    return s.empty() ? std::string("none") : s;
  };
  auto dem = [](const Scenario& c) {
    std::string s;
    for (const auto& [k, v] : c.dem) s += (s.empty() ? "" : ", ") + k + ": " + FormatNumber(v);
    return s.empty() ? std::string("defaults") : s;
  };
  auto list = [&](const char* key, const std::string& v, const std::string& d) {
    out.push_back({key, "", v, d, v == d});
  };
  list("material.classes", classes(sc), classes(defaults));
  list("feed.feeders", feeders(sc), feeders(defaults));
  list("faults", faults(sc), faults(defaults));
  list("dem", dem(sc), dem(defaults));
  return out;
}

Scenario LoadScenarioText(const std::string& text, const std::string& file_name) {
  return Parse(ParseYaml(text, file_name), file_name);
}

Scenario LoadScenario(const std::filesystem::path& path) {
  return LoadScenarioText(ReadFile(path), path.string());
}

void SetParameter(Scenario& scenario, const std::string& key, double value,
                  const std::string& origin) {
  const Param* p = FindParam(key);
  if (!p || p->type == Type::kText || p->type == Type::kBoolean) {
    std::vector<std::string> numeric;
    for (const Param& q : Schema()) {
      if (q.type == Type::kNumber || q.type == Type::kInteger) numeric.push_back(q.key);
    }
    const std::string hint = Suggest(key, numeric);
    throw ScenarioError(origin, 0, 0, "parameter", key,
                        hint.empty()
                            ? "not a numeric scenario parameter"
                            : "not a numeric scenario parameter (did you mean '" + hint + "'?)",
                        "a numeric key listed by 'sampleline describe'");
  }
  YAML::Node node(FormatNumber(value));
  ApplyParam(Context{origin}, node, *p, scenario);
  ValidateScenario(scenario);
}

void ValidateScenario(const Scenario& sc) {
  const auto& l = sc.line;
  auto fail = [&](const std::string& key, double v, const std::string& problem,
                  const std::string& allowed) {
    throw ScenarioError(sc.source, 0, 0, key, FormatNumber(v), problem, allowed);
  };
  if (l.vezin.start_delay_s >= l.primary.cut_interval_s) {
    fail("vezin.delay_s", l.vezin.start_delay_s,
         "the vezin delay is not shorter than the cut interval (" +
             FormatNumber(l.primary.cut_interval_s) + " s)",
         "a delay < primary.cut_interval_s");
  }
  if (l.material.top_size_m <= 0)
    fail("material.top_size_mm", l.material.top_size_m * 1e3, "must be > 0", "> 0 (mm)");
  double largest = 0.0;
  for (const auto& c : l.material.classes) largest = std::max(largest, c.diameter_m);
  if (largest > l.material.top_size_m * 1.0000001) {
    fail("material.top_size_mm", l.material.top_size_m * 1e3,
         "is smaller than the largest class (" + FormatNumber(largest * 1e3) + " mm)",
         ">= the largest class size");
  }
  if (l.primary.aperture_m >= l.feed.stream_width_m + 2 * l.primary.park_clearance_m) {
    fail("primary.aperture_mm", l.primary.aperture_m * 1e3,
         "is wider than the cutter's whole travel", "< stream width + 2 park clearances");
  }
  for (std::size_t i = 0; i < l.faults.size(); ++i) {
    const auto& f = l.faults[i];
    if (f.kind == plant::FaultConfig::Kind::kFeederTrip) {
      bool found = false;
      for (const auto& fd : l.feed.feeders) found = found || fd.name == f.target;
      if (!found) {
        throw ScenarioError(sc.source, 0, 0, "faults[" + std::to_string(i) + "].target", f.target,
                            "no feeder of that name", "a name from feed.feeders");
      }
    }
    if (f.kind == plant::FaultConfig::Kind::kBeltStop && f.target != l.belts.belt_1.name &&
        f.target != l.belts.belt_2.name) {
      throw ScenarioError(sc.source, 0, 0, "faults[" + std::to_string(i) + "].target", f.target,
                          "no belt of that name",
                          l.belts.belt_1.name + " or " + l.belts.belt_2.name);
    }
  }
}

// ---- Sweeps ---------------------------------------------------------------------------

namespace {

std::vector<SweepSpec> LoadSweepNode(const YAML::Node& root, const std::filesystem::path& path,
                                     int depth) {
  const std::string file = path.string();
  const Context ctx{file};
  if (!root || root.IsNull())
    throw ScenarioError(file, 0, 0, "", "", "the file is empty", "a sweep or a study file");
  if (!root.IsMap())
    ctx.Fail(root, "", Scalar(root), "expected a mapping", "a sweep or a study file");
  const auto dir = path.parent_path();
  if (root["include"]) {
    CheckKeys(ctx, root, "", {"name", "description", "include"});
    if (depth > 8)
      ctx.Fail(root["include"], "include", "", "includes nest too deep", "at most 8 levels");
    const YAML::Node inc = root["include"];
    if (!inc.IsSequence() || inc.size() == 0)
      ctx.Fail(inc, "include", Scalar(inc), "expected a non-empty list of files", "sweep files");
    std::vector<SweepSpec> out;
    for (const auto& item : inc) {
      if (!item.IsScalar())
        ctx.Fail(item, "include", Scalar(item), "expected a file name", "sweep files");
      const auto sub = dir / item.Scalar();
      if (!std::filesystem::exists(sub))
        ctx.Fail(item, "include", item.Scalar(), "no such file", "sweep files next to " + file);
      auto more = LoadSweepNode(ParseYaml(ReadFile(sub), sub.string()), sub, depth + 1);
      out.insert(out.end(), more.begin(), more.end());
    }
    return out;
  }
  CheckKeys(ctx, root, "",
            {"name", "description", "base", "parameter", "values", "replicates", "seed",
             "pass_model", "cycles"});
  for (const char* req : {"name", "base", "parameter", "values"}) {
    if (!root[req])
      throw ScenarioError(file, 1, 1, req, "<missing>", "required key is missing",
                          "see docs/scenarios.md");
  }
  SweepSpec spec;
  spec.source = file;
  spec.name = Scalar(root["name"]);
  const auto base_path = dir / Scalar(root["base"]);
  if (!std::filesystem::exists(base_path))
    ctx.Fail(root["base"], "base", Scalar(root["base"]), "no such file",
             "a scenario file, relative to the sweep file");
  spec.base = LoadScenario(base_path);
  spec.parameter = Scalar(root["parameter"]);
  const YAML::Node values = root["values"];
  if (!values.IsSequence() || values.size() == 0)
    ctx.Fail(values, "values", Scalar(values), "expected a non-empty list of numbers",
             "numbers in the parameter's unit");
  // Validate every value against the schema up front: a bad point fails before any run.
  for (const auto& v : values) {
    const double x = ReadNumber(ctx, v, "values", "numbers in the parameter's unit");
    Scenario probe = spec.base;
    try {
      SetParameter(probe, spec.parameter, x, file);
    } catch (const ScenarioError& e) {
      const YAML::Node where = e.key() == "parameter" ? root["parameter"] : YAML::Node(v);
      ctx.Fail(where, e.key() == "parameter" ? "parameter" : spec.parameter, e.value(),
               e.key() == "parameter" ? "not a numeric scenario parameter" : "value not allowed",
               e.allowed());
    }
    spec.values.push_back(x);
  }
  if (root["replicates"]) {
    const double r =
        ReadNumber(ctx, root["replicates"], "replicates", "a whole number from 1 to 1000");
    if (r < 1 || r > 1000 || r != std::floor(r))
      ctx.Fail(root["replicates"], "replicates", root["replicates"].Scalar(), "out of range",
               "a whole number from 1 to 1000");
    spec.replicates = static_cast<int>(r);
  }
  if (root["seed"]) {
    try {
      spec.seed = std::stoull(Scalar(root["seed"]));
    } catch (const std::exception&) {
      ctx.Fail(root["seed"], "seed", Scalar(root["seed"]), "expected a whole number",
               "0 to 2^64-1");
    }
  }
  if (root["pass_model"]) {
    const std::string m = Scalar(root["pass_model"]);
    if (m != "geometric" && m != "dem")
      ctx.Fail(root["pass_model"], "pass_model", m, "not a known choice", "'geometric' or 'dem'");
    spec.base.pass_model = m;
  }
  if (root["cycles"]) {
    const double c = ReadNumber(ctx, root["cycles"], "cycles", "a whole number from 1 to 10000");
    if (c < 1 || c > 10000 || c != std::floor(c))
      ctx.Fail(root["cycles"], "cycles", root["cycles"].Scalar(), "out of range",
               "a whole number from 1 to 10000");
    spec.base.line.cycles = static_cast<int>(c);
  }
  return {spec};
}

}  // namespace

std::vector<SweepSpec> LoadSweeps(const std::filesystem::path& path) {
  return LoadSweepNode(ParseYaml(ReadFile(path), path.string()), path, 0);
}

}  // namespace sampleline::scenarios
