#include "scenarios/schema.h"

#include <cmath>
#include <set>
#include <sstream>

#include "plant_models/number_text.h"

namespace sampleline::scenarios::detail {

std::string FormatNumber(double v) { return plant::Significant(v, 10); }

std::string AllowedText(const Param& p) {
  switch (p.type) {
    case Type::kBoolean:
      return "true or false";
    case Type::kText: {
      if (p.key == "name") return "1 to 64 of A-Z a-z 0-9 _ . -, starting with a letter or digit";
      if (p.choices.empty()) return "text";
      std::string s = "one of";
      for (const auto& c : p.choices) s += " '" + c + "'";
      return s;
    }
    case Type::kNumber:
    case Type::kInteger: {
      if (p.integer64) return "a whole number from 0 to 18446744073709551615";
      std::string s = p.type == Type::kInteger ? "a whole number" : "a number";
      if (p.zero_allowed) s = "0 or " + s;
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

Param Number(std::string key, std::string unit, double scale, double min, double max,
             std::string meaning, Ref<double> field, bool min_inclusive) {
  Param p;
  p.key = std::move(key);
  p.unit = std::move(unit);
  p.scale = scale;
  p.min = min;
  p.max = max;
  p.min_inclusive = min_inclusive;
  p.meaning = std::move(meaning);
  p.member = std::move(field.member);
  p.number = std::move(field.get);
  return p;
}

Param Integer(std::string key, int min, int max, std::string meaning, Ref<int> field) {
  Param p;
  p.key = std::move(key);
  p.type = Type::kInteger;
  p.min = min;
  p.max = max;
  p.meaning = std::move(meaning);
  p.member = std::move(field.member);
  p.integer = std::move(field.get);
  return p;
}

Param Boolean(std::string key, std::string meaning, Ref<bool> field) {
  Param p;
  p.key = std::move(key);
  p.type = Type::kBoolean;
  p.meaning = std::move(meaning);
  p.member = std::move(field.member);
  p.boolean = std::move(field.get);
  return p;
}

Param Text(std::string key, std::vector<std::string> choices, std::string meaning,
           Ref<std::string> field) {
  Param p;
  p.key = std::move(key);
  p.type = Type::kText;
  p.choices = std::move(choices);
  p.meaning = std::move(meaning);
  p.member = std::move(field.member);
  p.get_text = [get = field.get](Scenario& c) { return get(c); };
  p.set_text = [get = std::move(field.get)](Scenario& c, const std::string& t) { get(c) = t; };
  return p;
}

namespace {

// "0: off" keys: 0, or a value in [min, max].
Param ZeroOr(Param p) {
  p.zero_allowed = true;
  return p;
}

constexpr double kTph = 1000.0 / 3600.0;  // t/h -> kg/s
constexpr double kGcm3 = 1000.0;          // g/cm3 -> kg/m3
constexpr double kDay = 86400.0;

// The plant's keys, one function a section, in file order. Ranges are what the models are
// built for (each bound keeps a run finite and well posed: tests/scenarios/extremes_test.cc
// runs the line at every bound); a value outside them is an input error, located at its key.
void AddRunParams(std::vector<Param>& s) {
  {
    Param name = Text("name", {}, "Name of the configuration (results folder, bus, report)",
                      SAMPLELINE_MEMBER(line.name));
    name.required = true;
    s.push_back(std::move(name));
  }
  s.push_back(Text("description", {}, "Free text describing the configuration",
                   SAMPLELINE_MEMBER(description)));
  {
    Param seed;
    seed.key = "seed";
    seed.type = Type::kInteger;
    seed.min = 0;
    seed.max = 18446744073709551615.0;
    seed.meaning =
        "Scenario seed; every component's random stream and each replicate's seed derive from it";
    const Ref<std::uint64_t> field = SAMPLELINE_MEMBER(line.seed);
    seed.member = field.member;
    seed.integer64 = field.get;
    s.push_back(std::move(seed));
  }
  s.push_back(Integer("cycles", 1, 100000, "Primary cuts to simulate, each with its vezin cycle",
                      SAMPLELINE_MEMBER(line.cycles)));
  s.push_back(Integer("replicates", 1, 1000, "Replicates of the run (differing only in seed)",
                      SAMPLELINE_MEMBER(replicates)));
  s.push_back(
      Text("pass_model", {"geometric", "dem", "liggghts"},
           "What resolves each vezin cutter pass: the geometric model, the Bullet particle stage "
           "or the LIGGGHTS reference engine (same dem.* physics)",
           SAMPLELINE_MEMBER(pass_model)));
  s.push_back(ZeroOr(Number("state_sample_period_s", "s", 1.0, 0.001, 3600,
                            "Period of station-state samples on the bus (0: none)",
                            SAMPLELINE_MEMBER(line.state_sample_period_s))));
  s.push_back(Text("state_samples", {"auto", "on", "off"},
                   "Station-state samples (every state_sample_period_s) and a twin status every "
                   "second: 'auto' sends them on a live run (--lcm-url or --realtime) or when "
                   "state_sample_period_s is given, and leaves them out of a run that is only "
                   "logged (a status every 60 s instead); 'on' always; 'off' never",
                   SAMPLELINE_MEMBER(state_samples)));
}

void AddMaterialAndFeedParams(std::vector<Param>& s) {
  // Material (the study's ore: scenarios/cds_original.yaml).
  s.push_back(Number("material.particle_density_g_per_cm3", "g/cm3", kGcm3, 0.5, 25,
                     "Particle (solid) density",
                     SAMPLELINE_MEMBER(line.material.particle_density_kg_per_m3)));
  s.push_back(Number("material.bulk_density_g_per_cm3", "g/cm3", kGcm3, 0.1, 25,
                     "Bulk density of the ore as it lies on a belt (at most the particle density)",
                     SAMPLELINE_MEMBER(line.material.bulk_density_kg_per_m3)));
  s.push_back(Number("material.internal_friction_angle_deg", "deg", kDeg, 1, 89,
                     "Internal angle of friction",
                     SAMPLELINE_MEMBER(line.material.internal_friction_angle_rad)));
  s.push_back(Number("material.repose_angle_deg", "deg", kDeg, 5, 85,
                     "Angle of repose: the slope of the pile laid on belt 1",
                     SAMPLELINE_MEMBER(line.material.repose_angle_rad)));
  s.push_back(Number("material.top_size_mm", "mm", kMm, 0.1, 1000,
                     "Top size D (d95 / largest class) used by the sampling rules",
                     SAMPLELINE_MEMBER(line.material.top_size_m)));

  // Feed.
  s.push_back(Number("feed.feed_rate_t_per_h", "t/h", kTph, 0.1, 10000,
                     "Combined solids rate of both feeders (studied range 60-120 t/h)",
                     SAMPLELINE_MEMBER(line.feed.total_rate_kg_per_s)));
  s.push_back(Number("feed.rate_fluctuation_pct", "%", kPct, 0, 90,
                     "Relative amplitude of a sinusoidal feed-rate fluctuation",
                     SAMPLELINE_MEMBER(line.feed.rate_fluctuation)));
  s.push_back(Number("feed.rate_fluctuation_period_s", "s", 1.0, 1, 1e6,
                     "Period of the feed-rate fluctuation",
                     SAMPLELINE_MEMBER(line.feed.rate_fluctuation_period_s)));
  s.push_back(
      Number("feed.composition_drift_pct", "%", kPct, 0, 99,
             "Slow shift of the fines fraction (percentage points; less than the finest class's "
             "fraction and than 100 minus it)",
             SAMPLELINE_MEMBER(line.feed.composition_drift)));
  s.push_back(Number("feed.composition_drift_period_s", "s", 1.0, 1, 1e6,
                     "Period of the size make-up drift",
                     SAMPLELINE_MEMBER(line.feed.composition_drift_period_s)));
  s.push_back(Number("feed.stream_width_mm", "mm", kMm, 10, 10000,
                     "Width of the falling stream along the primary cutter's path (assumed 300 mm)",
                     SAMPLELINE_MEMBER(line.feed.stream_width_m)));
}

void AddPrimaryParams(std::vector<Param>& s) {
  // Primary cross-cut sampler.
  s.push_back(Number("primary.aperture_mm", "mm", kMm, 1, 1000,
                     "Primary cutter aperture (assumed 50 mm)",
                     SAMPLELINE_MEMBER(line.primary.aperture_m)));
  s.push_back(Number("primary.cutter_speed_cm_per_s", "cm/s", kCm, 1, 500,
                     "Primary cutter travel speed across the stream (45 original, 34 improved)",
                     SAMPLELINE_MEMBER(line.primary.speed_m_per_s)));
  s.push_back(Number("primary.acceleration_m_per_s2", "m/s2", 1.0, 0.01, 1000,
                     "Primary cutter acceleration from park (assumed)",
                     SAMPLELINE_MEMBER(line.primary.acceleration_m_per_s2)));
  s.push_back(Number("primary.deceleration_m_per_s2", "m/s2", 1.0, 0.01, 1000,
                     "Primary cutter deceleration into park (assumed)",
                     SAMPLELINE_MEMBER(line.primary.deceleration_m_per_s2)));
  s.push_back(Number("primary.park_clearance_mm", "mm", kMm, 0, 10000,
                     "Distance from each park position to the near edge of the stream (assumed)",
                     SAMPLELINE_MEMBER(line.primary.park_clearance_m)));
  s.push_back(Number("primary.cut_interval_s", "s", 1.0, 1, kDay,
                     "Time between primary cuts (assumed 10 min)",
                     SAMPLELINE_MEMBER(line.primary.cut_interval_s)));
  s.push_back(Number("primary.first_cut_s", "s", 1.0, 0, kDay, "Time of the first cut command",
                     SAMPLELINE_MEMBER(line.primary.first_cut_s)));
  s.push_back(Number("primary.discharge_delay_s", "s", 1.0, 0, 3600,
                     "From the cutter leaving the stream to its discharge reaching belt 1",
                     SAMPLELINE_MEMBER(line.primary.discharge_delay_s)));
  s.push_back(Number("primary.discharge_duration_s", "s", 1.0, 0.1, 3600,
                     "How long the cutter's continuous discharge onto belt 1 lasts",
                     SAMPLELINE_MEMBER(line.primary.discharge_duration_s)));
}

// One sample belt's keys; each row names its member (SAMPLELINE_MEMBER at the call).
void AddBelt(std::vector<Param>& s, int b, Ref<double> speed, Ref<double> length,
             Ref<double> width) {
  const std::string k = "belts.belt_" + std::to_string(b) + ".";
  s.push_back(Number(k + "speed_cm_per_s", "cm/s", kCm, 1, 200,
                     b == 1 ? "Sample belt 1 speed (3 original, 1.5 improved)"
                            : "Sample belt 2 speed (assumed 10 cm/s)",
                     std::move(speed)));
  s.push_back(Number(k + "length_m", "m", 1.0, 0, 50,
                     "From where the burden lands to the head pulley (derived)",
                     std::move(length)));
  s.push_back(Number(k + "width_mm", "mm", kMm, 10, 5000, "Belt width the pile spreads on",
                     std::move(width)));
}

void AddBeltParams(std::vector<Param>& s) {
  AddBelt(s, 1, SAMPLELINE_MEMBER(line.belts.belt_1.speed_m_per_s),
          SAMPLELINE_MEMBER(line.belts.belt_1.length_m),
          SAMPLELINE_MEMBER(line.belts.belt_1.width_m));
  AddBelt(s, 2, SAMPLELINE_MEMBER(line.belts.belt_2.speed_m_per_s),
          SAMPLELINE_MEMBER(line.belts.belt_2.length_m),
          SAMPLELINE_MEMBER(line.belts.belt_2.width_m));
  s.push_back(Number("belts.transfer_time_s", "s", 1.0, 0, 600,
                     "Drop time at the transfer point from belt 1 to belt 2",
                     SAMPLELINE_MEMBER(line.belts.transfer_time_s)));
  s.push_back(Boolean("belts.segregation.enabled", "Size segregation of the pile on the belts",
                      SAMPLELINE_MEMBER(line.belts.segregation.enabled)));
  s.push_back(ZeroOr(Number("belts.segregation.percolation_scale_m", "m", 1.0, 1e-5, 0.05,
                            "Percolation velocity scale S0 (0: the model's documented default)",
                            SAMPLELINE_MEMBER(line.belts.segregation.percolation_scale_m))));
  s.push_back(ZeroOr(Number("belts.segregation.belt_shear_rate_1_per_s", "1/s", 1.0, 0.001, 2,
                            "Shear rate in the pile on a moving belt (0: documented default)",
                            SAMPLELINE_MEMBER(line.belts.segregation.belt_shear_rate_1_per_s))));
  s.push_back(
      ZeroOr(Number("belts.segregation.transfer_shear_rate_1_per_s", "1/s", 1.0, 0.01, 100,
                    "Shear rate at a transfer point (0: documented default)",
                    SAMPLELINE_MEMBER(line.belts.segregation.transfer_shear_rate_1_per_s))));
  s.push_back(
      ZeroOr(Number("belts.segregation.diffusion_scale", "", 1.0, 1e-4, 1,
                    "Shear-diffusion coefficient scale k in D = k gamma_dot d^2 (0: default)",
                    SAMPLELINE_MEMBER(line.belts.segregation.diffusion_scale))));
  s.push_back(Integer("belts.segregation.grid_cells", 2, 100, "Grid cells along the pile",
                      SAMPLELINE_MEMBER(line.belts.segregation.grid_cells)));
  s.push_back(Integer("belts.segregation.grid_layers", 1, 20,
                      "Grid layers through the pile's depth",
                      SAMPLELINE_MEMBER(line.belts.segregation.grid_layers)));
  s.push_back(
      Number("belts.segregation.pile_overdispersion", "", 1.0, 0, 1e6,
             "Spread of each replicate's pile of whole particles around the model's mean: a cell's "
             "count variance over the multinomial's (1: independent particles, until particle runs "
             "measure it; 0: no draw, every replicate's pile the mean)",
             SAMPLELINE_MEMBER(line.belts.segregation.pile_overdispersion)));
}

void AddLandingParams(std::vector<Param>& s) {
  // The transfer's landing kernel (plant_models/pile/segregation_landing.h): every landing key
  // 0, the default, is the rigid stream; the particle runs' measurement (WithMeasuredLanding)
  // is an option (docs/segregation.md, "What is shipped").
  s.push_back(Number("belts.segregation.landing_spread_mm", "mm", kMm, 0, 2000,
                     "Sd of a grain's landing displacement along belt 2 from the rigid stream's "
                     "place, at the feed's mean diameter (0 with every landing key 0: the rigid "
                     "stream, re-poured)",
                     SAMPLELINE_MEMBER(line.belts.segregation.landing_spread_m)));
  s.push_back(Number("belts.segregation.landing_spread_exponent", "", 1.0, -5, 5,
                     "The landing sd's power of the class diameter over the feed's mean diameter",
                     SAMPLELINE_MEMBER(line.belts.segregation.landing_spread_exponent)));
  s.push_back(Number("belts.segregation.landing_shift_mm", "mm", kMm, -2000, 2000,
                     "Mean landing displacement along belt 2 at the feed's mean diameter "
                     "(+ towards the head)",
                     SAMPLELINE_MEMBER(line.belts.segregation.landing_shift_m)));
  s.push_back(Number(
      "belts.segregation.landing_shift_per_ln_d_mm", "mm", kMm, -2000, 2000,
      "The mean landing displacement's change per unit ln(class diameter / feed mean diameter)",
      SAMPLELINE_MEMBER(line.belts.segregation.landing_shift_per_ln_d_m)));
  s.push_back(Boolean("belts.segregation.landing_laplace",
                      "The landing kernel is Laplace (true, as the particle runs' grains are) or "
                      "normal (false)",
                      SAMPLELINE_MEMBER(line.belts.segregation.landing_laplace)));
  s.push_back(Number(
      "belts.segregation.landing_asymmetry", "", 1.0, 0.05, 20,
      "The Laplace landing kernel's tail scale towards belt 2's tail over that towards its head",
      SAMPLELINE_MEMBER(line.belts.segregation.landing_asymmetry)));
}

// Where the vezin's aperture and speed are stated (plant_models/config.h, StreamRadius):
// the study gives no radius for either; the defaults (the stream's inner edge) give the
// derived cutting radius and the plant's 8 increments a cycle (docs/scenarios.md).
void AddStatedRadiusParams(std::vector<Param>& s) {
  const std::vector<std::pair<std::string, plant::StreamRadius>> words = {
      {"inner", plant::StreamRadius::kInner},
      {"centre", plant::StreamRadius::kCentre},
      {"outer", plant::StreamRadius::kOuter},
      {"radius", plant::StreamRadius::kRadius}};
  s.push_back(Choice<plant::StreamRadius>(
      "vezin.aperture_at", words,
      "Where the cutter's opening is vezin.aperture_mm: the stream's inner edge (the narrowest "
      "opening it meets; default), its centre, its outer edge, or vezin.aperture_radius_mm",
      SAMPLELINE_MEMBER(line.vezin.aperture_at)));
  s.push_back(ZeroOr(Number("vezin.aperture_radius_mm", "mm", kMm, 10, 5000,
                            "Radius of the stated aperture with vezin.aperture_at: radius (0: not "
                            "used)",
                            SAMPLELINE_MEMBER(line.vezin.aperture_radius_m))));
  s.push_back(Choice<plant::StreamRadius>(
      "vezin.cutter_speed_at", words,
      "Where the cutter moves at vezin.cutter_speed_cm_per_s: the stream's inner edge (default: "
      "0.74 turns/s, the plant's 8 increments), its centre, its outer edge, or "
      "vezin.cutter_speed_radius_mm",
      SAMPLELINE_MEMBER(line.vezin.cutter_speed_at)));
  s.push_back(ZeroOr(Number("vezin.cutter_speed_radius_mm", "mm", kMm, 10, 5000,
                            "Radius of the stated cutter speed with vezin.cutter_speed_at: radius "
                            "(0: not used)",
                            SAMPLELINE_MEMBER(line.vezin.cutter_speed_radius_m))));
}

void AddVezinAndCollectorParams(std::vector<Param>& s) {
  // Vezin.
  s.push_back(
      Number("vezin.aperture_mm", "mm", kMm, 1, 1000,
             "Vezin cutter aperture at the stream (60 mm, at vezin.aperture_at; study sweep 15-60)",
             SAMPLELINE_MEMBER(line.vezin.aperture_m)));
  s.push_back(Number("vezin.edge_angle_deg", "deg", kDeg, 1, 89,
                     "Cutter edge angle gamma (70 deg; study sweep 1-70)",
                     SAMPLELINE_MEMBER(line.vezin.edge_angle_rad)));
  s.push_back(Number("vezin.cutter_speed_cm_per_s", "cm/s", kCm, 1, 1000,
                     "Cutter speed at vezin.cutter_speed_at (45 cm/s, the study's Vmax; study "
                     "sweep 45-105)",
                     SAMPLELINE_MEMBER(line.vezin.cutter_speed_m_per_s)));
  AddStatedRadiusParams(s);
  s.push_back(
      Number("vezin.cutting_radius_mm", "mm", kMm, 10, 5000,
             "Effective cutting radius: the stream's inner edge, which spans this to this + "
             "the stream depth (97.1 mm: the 60 mm aperture at the 10 % split's 36 deg sector)",
             SAMPLELINE_MEMBER(line.vezin.cutting_radius_m)));
  s.push_back(Number("vezin.blade_height_mm", "mm", kMm, 1, 2000, "Cutter blade height (assumed)",
                     SAMPLELINE_MEMBER(line.vezin.blade_height_m)));
  s.push_back(Number("vezin.lip_width_mm", "mm", kMm, 0.5, 100,
                     "Width of each cutter lip's bevelled top, the blade top (assumed: 8 mm)",
                     SAMPLELINE_MEMBER(line.vezin.lip_width_m)));
  s.push_back(Number("vezin.inclination_deg", "deg", kDeg, 1, 90,
                     "Inclination alpha of the sample chute below the cutter (70 deg; below "
                     "the rolling angle material rests in it)",
                     SAMPLELINE_MEMBER(line.vezin.inclination_rad)));
  s.push_back(Number("vezin.stream_angle_deg", "deg", kDeg, -360, 360,
                     "Angular position of the feed stream's centre",
                     SAMPLELINE_MEMBER(line.vezin.stream_angle_rad)));
  s.push_back(Number("vezin.stream_width_mm", "mm", kMm, 1, 2000,
                     "Width of the feed stream along the cutter path (assumed)",
                     SAMPLELINE_MEMBER(line.vezin.stream_width_m)));
  s.push_back(Number("vezin.rotor.inertia_kg_m2", "kg m2", 1.0, 0.01, 1000,
                     "Rotor inertia (assumed)", SAMPLELINE_MEMBER(line.vezin.rotor_inertia_kg_m2)));
  s.push_back(Number("vezin.rotor.drag_n_m_s", "N m s", 1.0, 0.01, 100,
                     "Viscous drag on the rotor (assumed)",
                     SAMPLELINE_MEMBER(line.vezin.rotor_drag_n_m_s)));
  s.push_back(ZeroOr(Number("vezin.rotor.drive_torque_n_m", "N m", 1.0, 0.01, 1000,
                            "Drive torque (0: drag times the target angular speed; its steady "
                            "cutter speed, torque / drag x radius, at most 10 m/s)",
                            SAMPLELINE_MEMBER(line.vezin.drive_torque_n_m))));
  s.push_back(Number("vezin.rotor.creep_speed_pct", "%", kPct, 1, 100,
                     "Speed after the stop command, until the sensor sees the park flag",
                     SAMPLELINE_MEMBER(line.vezin.creep_speed_fraction)));
  s.push_back(Number("vezin.rotor.brake_torque_n_m", "N m", 1.0, 0.01, 1e5,
                     "Brake torque at the park flag",
                     SAMPLELINE_MEMBER(line.vezin.brake_torque_n_m)));
  s.push_back(Number("vezin.park_angle_deg", "deg", kDeg, -360, 360,
                     "Angle of the park flag (must be outside the stream)",
                     SAMPLELINE_MEMBER(line.vezin.park_angle_rad)));
  s.push_back(Number("vezin.delay_s", "s", 1.0, 0, kDay,
                     "Vezin start after each primary cut (120 s; less than the cut interval)",
                     SAMPLELINE_MEMBER(line.vezin.start_delay_s)));
  s.push_back(Number("vezin.run_s", "s", 1.0, 1, kDay,
                     "How long the vezin runs each cycle (120 s; with the sensor timeout, less "
                     "than the cut interval)",
                     SAMPLELINE_MEMBER(line.vezin.run_duration_s)));
  s.push_back(Number("vezin.sensor_timeout_s", "s", 1.0, 0.1, 3600,
                     "Backup stop when the position sensor never sees the flag",
                     SAMPLELINE_MEMBER(line.vezin.sensor_timeout_s)));
  s.push_back(Number("collector.capacity_kg", "kg", 1.0, 0.01, 1e6, "Sample collector capacity",
                     SAMPLELINE_MEMBER(line.collector.capacity_kg)));
  s.push_back(ZeroOr(Number("collector.change_period_s", "s", 1.0, 60, 365 * kDay,
                            "The lab's change-over: every this long the composite is taken "
                            "away and an empty collector put in place (28800 s: an 8 h "
                            "shift; 0: never)",
                            SAMPLELINE_MEMBER(line.collector.change_period_s))));
}

void AddRulesParams(std::vector<Param>& s) {
  // Sampling-rule thresholds (docs/plant_model.md, "Sampling rules of a configuration"):
  // they change verdicts, never the run.
  s.push_back(Number("rules.min_aperture_top_sizes", "D", 1.0, 0, 100,
                     "Minimum aperture in top sizes (3 D)",
                     SAMPLELINE_MEMBER(line.rules.min_aperture_top_sizes)));
  s.push_back(Number("rules.min_aperture_mm", "mm", kMm, 0, 1000,
                     "Minimum aperture in any case (10 mm)",
                     SAMPLELINE_MEMBER(line.rules.min_aperture_m)));
  s.push_back(Number("rules.max_cutter_speed_cm_per_s", "cm/s", kCm, 0, 1000,
                     "Maximum falling-stream cutter speed (60 cm/s)",
                     SAMPLELINE_MEMBER(line.rules.max_cutter_speed_m_per_s)));
  s.push_back(Number("rules.min_edge_angle_deg", "deg", kDeg, 0, 90,
                     "Minimum cutter edge angle (50 deg: below it fines pile on blade tops)",
                     SAMPLELINE_MEMBER(line.rules.min_edge_angle_rad)));
  s.push_back(Integer("rules.min_increments", 1, 1000,
                      "Minimum vezin increments per primary increment (7)",
                      SAMPLELINE_MEMBER(line.rules.min_increments)));
}

}  // namespace

const std::vector<Param>& Schema() {
  static const std::vector<Param> schema = [] {
    std::vector<Param> s;
    AddRunParams(s);
    AddMaterialAndFeedParams(s);
    AddPrimaryParams(s);
    AddBeltParams(s);
    AddLandingParams(s);
    AddVezinAndCollectorParams(s);
    AddRulesParams(s);
    AddStageParams(s);
    return s;
  }();
  return schema;
}

const std::vector<ParameterInfo>& ListInfos() {
  static const std::vector<ParameterInfo> infos = {
      {"material.classes", "list", "", "5 classes of docs/plant.md",
       "1 to 127 items {size_mm > 0 and <= 1000, mass_fraction_pct >= 0 and <= 100}, sizes "
       "distinct; fractions sum to 100",
       "Size classes of the ore, one DEM particle size each", false},
      {"feed.feeders", "list", "", "feeder_1 50 %, feeder_2 50 %",
       "1 to 16 items {name, share_pct >= 0 and <= 100}, names distinct; shares sum to 100",
       "Feeders discharging at the common point", false},
      {"faults", "list", "", "none",
       "at most 1000 items {kind: sensor_miss|feeder_trip|belt_stop|primary_stall, time_s >= 0 "
       "and before the last cycle ends, duration_s > 0 (trip, stop, stall), target, count >= 1}",
       "Faults injected at given times", false},
  };
  return infos;
}

const std::vector<RetiredKey>& RetiredKeys() {
  static const std::vector<RetiredKey> keys = {
      {"material.moisture_pct", "is not modelled: no station or pass model reads the moisture", ""},
      {"material.drawdown_angle_deg",
       "is not modelled: no station or pass model reads the draw-down angle", ""},
      {"dem.edge_rebound_fraction", "belongs to the geometric model",
       "geometric.edge_rebound_fraction"},
      {"dem.lip_width_m", "is the cutter's: the lip width is part of the vezin's geometry",
       "vezin.lip_width_mm"},
  };
  return keys;
}

const Param* FindParam(const std::string& key) {
  for (const Param& p : Schema()) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

const RetiredKey* FindRetired(const std::string& key) {
  for (const RetiredKey& r : RetiredKeys()) {
    if (r.key == key) return &r;
  }
  return nullptr;
}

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

}  // namespace sampleline::scenarios::detail
