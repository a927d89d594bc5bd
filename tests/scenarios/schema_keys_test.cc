// No dead keys (issue 11): every schema key, set to another value within its range,
// changes a field that a model reads. "What a model reads" is the list below: each entry
// is a config field with the file that consumes it. A key that maps to a field no model
// reads (the cutter inclination, moisture and draw-down angle were such keys) changes
// nothing here and fails the test. The dem.* keys bind the engines' structs themselves;
// dem_fields_test.cc checks their members against the structs' definitions.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "dem/dem_config.h"
#include "dem/lab/calibration_report.h"
#include "scenarios/scenario.h"
#include "twin/dem_factory.h"

namespace sampleline::scenarios {
namespace {

using Fields = std::map<std::string, double>;

// The fields the models consume, by name.
Fields Consumed(const Scenario& s) {
  const auto& l = s.line;
  Fields f;
  f["line.name"] = static_cast<double>(std::hash<std::string>{}(l.name));  // results, bus
  f["line.seed"] = static_cast<double>(l.seed);                            // RandomStreams
  f["line.cycles"] = l.cycles;                                             // line.cc
  f["replicates"] = s.replicates;                                          // twin.cc
  f["pass_model"] = s.pass_model == "dem" ? 1.0 : 0.0;                     // twin.cc
  f["state_samples"] = static_cast<double>(std::hash<std::string>{}(s.state_samples));  // twin.cc
  f["line.state_sample_period_s"] = l.state_sample_period_s;                            // line.cc
  const auto& m = l.material;
  f["material.particle_density"] = m.particle_density_kg_per_m3;    // dem stream, contact law
  f["material.bulk_density"] = m.bulk_density_kg_per_m3;            // line.cc, segregation.cc
  f["material.internal_friction"] = m.internal_friction_angle_rad;  // checks.cc
  f["material.repose"] = m.repose_angle_rad;                        // pile_shape.cc
  f["material.top_size"] = m.top_size_m;                            // checks.cc
  const auto& fd = l.feed;
  f["feed.rate"] = fd.total_rate_kg_per_s;                      // feeders.cc
  f["feed.fluctuation"] = fd.rate_fluctuation;                  // feeders.cc
  f["feed.fluctuation_period"] = fd.rate_fluctuation_period_s;  // feeders.cc
  f["feed.drift"] = fd.composition_drift;                       // feeders.cc
  f["feed.drift_period"] = fd.composition_drift_period_s;       // feeders.cc
  f["feed.stream_width"] = fd.stream_width_m;                   // primary_cutter.cc
  const auto& p = l.primary;
  f["primary.aperture"] = p.aperture_m;                      // primary_cutter.cc
  f["primary.speed"] = p.speed_m_per_s;                      // primary_cutter.cc
  f["primary.acceleration"] = p.acceleration_m_per_s2;       // primary_cutter.cc
  f["primary.deceleration"] = p.deceleration_m_per_s2;       // primary_cutter.cc
  f["primary.park_clearance"] = p.park_clearance_m;          // primary_cutter.cc
  f["primary.cut_interval"] = p.cut_interval_s;              // line.cc
  f["primary.first_cut"] = p.first_cut_s;                    // line.cc
  f["primary.discharge_delay"] = p.discharge_delay_s;        // line.cc
  f["primary.discharge_duration"] = p.discharge_duration_s;  // pile_shape.cc
  for (int b = 1; b <= 2; ++b) {
    const auto& belt = b == 1 ? l.belts.belt_1 : l.belts.belt_2;
    const std::string k = "belt_" + std::to_string(b) + ".";
    f[k + "speed"] = belt.speed_m_per_s;  // line.cc, segregation.cc
    f[k + "length"] = belt.length_m;      // line.cc
    f[k + "width"] = belt.width_m;        // pile_shape.cc
  }
  const auto& g = l.belts.segregation;
  f["belts.transfer_time"] = l.belts.transfer_time_s;                // line.cc
  f["segregation.enabled"] = g.enabled;                              // line.cc
  f["segregation.percolation"] = g.percolation_scale_m;              // segregation.cc
  f["segregation.belt_shear"] = g.belt_shear_rate_1_per_s;           // segregation.cc
  f["segregation.transfer_shear"] = g.transfer_shear_rate_1_per_s;   // segregation.cc
  f["segregation.diffusion"] = g.diffusion_scale;                    // segregation.cc
  f["segregation.cells"] = g.grid_cells;                             // segregation.cc
  f["segregation.layers"] = g.grid_layers;                           // segregation.cc
  f["segregation.overdispersion"] = g.pile_overdispersion;           // belts.cc
  f["segregation.landing_spread"] = g.landing_spread_m;              // segregation_landing.cc
  f["segregation.landing_exponent"] = g.landing_spread_exponent;     // segregation_landing.cc
  f["segregation.landing_shift"] = g.landing_shift_m;                // segregation_landing.cc
  f["segregation.landing_shift_ln_d"] = g.landing_shift_per_ln_d_m;  // segregation_landing.cc
  f["segregation.landing_laplace"] = g.landing_laplace;              // segregation_landing.cc
  f["segregation.landing_asymmetry"] = g.landing_asymmetry;          // segregation_landing.cc
  const auto& v = l.vezin;
  f["vezin.aperture"] = v.aperture_m;                          // vezin.cc, pass models
  f["vezin.edge_angle"] = v.edge_angle_rad;                    // dem/cutter.cc, checks.cc
  f["vezin.speed"] = v.cutter_speed_m_per_s;                   // vezin.cc
  f["vezin.radius"] = v.cutting_radius_m;                      // vezin.cc, dem/cutter.cc
  f["vezin.blade_height"] = v.blade_height_m;                  // dem/cutter.cc
  f["vezin.lip_width"] = v.lip_width_m;                        // vezin.cc, dem/cutter.cc
  f["vezin.inclination"] = v.inclination_rad;                  // dem/cutter.cc (the chute)
  f["vezin.stream_angle"] = v.stream_angle_rad;                // vezin.cc
  f["vezin.stream_width"] = v.stream_width_m;                  // vezin.cc
  f["vezin.inertia"] = v.rotor_inertia_kg_m2;                  // vezin.cc
  f["vezin.drag"] = v.rotor_drag_n_m_s;                        // vezin.cc
  f["vezin.drive_torque"] = v.drive_torque_n_m;                // vezin.cc
  f["vezin.creep"] = v.creep_speed_fraction;                   // vezin.cc
  f["vezin.brake"] = v.brake_torque_n_m;                       // vezin.cc
  f["vezin.park_angle"] = v.park_angle_rad;                    // vezin.cc
  f["vezin.delay"] = v.start_delay_s;                          // line.cc
  f["vezin.run"] = v.run_duration_s;                           // line.cc
  f["vezin.sensor_timeout"] = v.sensor_timeout_s;              // line.cc
  f["collector.capacity"] = l.collector.capacity_kg;           // line.cc
  f["collector.change_period"] = l.collector.change_period_s;  // collector.cc
  const auto& r = l.rules;
  f["rules.top_sizes"] = r.min_aperture_top_sizes;                  // checks.cc
  f["rules.aperture"] = r.min_aperture_m;                           // checks.cc
  f["rules.speed"] = r.max_cutter_speed_m_per_s;                    // checks.cc
  f["rules.edge_angle"] = r.min_edge_angle_rad;                     // checks.cc
  f["rules.increments"] = r.min_increments;                         // checks.cc
  f["geometric.edge_rebound"] = s.geometric.edge_rebound_fraction;  // geometric_pass.cc
  // The engines read dem::DemConfig and the LIGGGHTS engine's settings, which the dem.*
  // rows bind directly: each row's value is its member's. dem_fields_test.cc checks that
  // every member has its row and an engine source that reads it.
  for (const ResolvedParameter& key : ResolveParameters(s)) {
    if (key.key.rfind("dem.", 0) == 0)
      f[key.key] = static_cast<double>(std::hash<std::string>{}(key.value));
  }
  return f;
}

std::vector<std::string> Changed(const Fields& a, const Fields& b) {
  std::vector<std::string> out;
  for (const auto& [k, v] : a) {
    if (b.at(k) != v) out.push_back(k);
  }
  return out;
}

std::string Text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

// Values to try for a key, all within its range, none equal to the default.
std::vector<std::string> Candidates(const ParameterInfo& p) {
  if (p.type == "boolean") return {p.default_text == "true" ? "false" : "true"};
  if (p.key == "pass_model") return {p.default_text == "dem" ? "geometric" : "dem"};
  if (p.key == "state_samples") return {"on", "off"};
  if (p.key == "dem.contact_law") return {"hertz_mindlin"};
  if (p.key == "dem.stream_model") return {"uniform_footprint"};
  if (p.type == "text") return {"another_text"};
  const double d = std::stod(p.default_text);
  const double step = 0.01 * (p.max - p.min);
  std::vector<double> v = {d * 1.05,          d * 0.95,          d + step, d - step,
                           0.5 * (d + p.max), 0.5 * (d + p.min), p.min,    p.max};
  std::vector<std::string> out;
  for (double x : v) {
    if (p.type == "integer") x = std::round(x);
    if (x != d && x >= p.min && x <= p.max) out.push_back(Text(x));
  }
  return out;
}

TEST(SchemaKeys, EveryKeyChangesWhatAModelReads) {
  const Scenario base = LoadScenarioText("name: t\n", "t.yaml");
  const Fields before = Consumed(base);
  int keys = 0;
  for (const ParameterInfo& p : DescribeParameters()) {
    if (p.type == "list") continue;  // list sections: ListsReachTheLine below
    // Free text for readers of the file, like a comment; no model is meant to read it.
    if (p.key == "description") continue;
    ++keys;
    bool tried = false;
    for (const std::string& value : Candidates(p)) {
      Scenario s;
      try {
        s = LoadScenarioText("name: t\n", "t.yaml", ParseOverrides({p.key + "=" + value}));
      } catch (const ScenarioError&) {
        continue;  // a cross-field check refused this value; try the next
      }
      tried = true;
      const auto changed = Changed(before, Consumed(s));
      // Exactly one consumed field moves: the one the key maps to.
      EXPECT_EQ(changed.size(), 1u) << p.key << "=" << value << " changed "
                                    << (changed.empty() ? "nothing a model reads" : changed[0]);
      break;
    }
    EXPECT_TRUE(tried) << p.key << ": no value other than the default loads";
  }
  EXPECT_GT(keys, 80);
}

// The check above cannot pass by accident: a field that no model reads (here the moisture
// and the draw-down angle) changes nothing in the consumed list, so a key mapped to it
// would fail.
TEST(SchemaKeys, AFieldNoModelReadsIsInvisible) {
  Scenario a = LoadScenarioText("name: t\n", "t.yaml");
  Scenario b = a;
  b.line.material.moisture_fraction *= 2.0;
  b.line.material.drawdown_angle_rad *= 0.5;
  EXPECT_TRUE(Changed(Consumed(a), Consumed(b)).empty());
}

TEST(SchemaKeys, KeysNoModelReadsAreRejectedWithALocation) {
  for (const std::string key :
       {"material: {moisture_pct: 2.3}", "material: {drawdown_angle_deg: 67}"}) {
    try {
      LoadScenarioText("name: t\n" + key + "\n", "t.yaml");
      ADD_FAILURE() << key << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.line(), 2) << e.what();
      EXPECT_NE(std::string(e.what()).find("is not modelled"), std::string::npos) << e.what();
    }
  }
  try {
    LoadScenarioText("name: t\ndem: {edge_rebound_fraction: 0.5}\n", "t.yaml");
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.yaml:2:7: dem.edge_rebound_fraction: belongs to the geometric model (allowed: "
              "write geometric.edge_rebound_fraction instead)");
  }
  // The lip width has one source, the cutter's geometry (issue 12): the particle stage's
  // old key names it.
  try {
    LoadScenarioText("name: t\ndem: {lip_width_m: 0.008}\n", "t.yaml");
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.yaml:2:7: dem.lip_width_m: is the cutter's: the lip width is part of the "
              "vezin's geometry (allowed: write vezin.lip_width_mm instead)");
  }
}

TEST(SchemaKeys, ListsReachTheLine) {
  const Scenario s = LoadScenarioText(
      "name: t\nmaterial: {top_size_mm: 20, classes: [{size_mm: 20, mass_fraction_pct: 100}]}\n"
      "feed: {feeders: [{name: a, share_pct: 100}]}\n"
      "faults: [{kind: belt_stop, time_s: 30, duration_s: 5, target: sample_belt_1}]\n",
      "t.yaml");
  ASSERT_EQ(s.line.material.classes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.line.material.classes[0].diameter_m, 0.020);
  ASSERT_EQ(s.line.feed.feeders.size(), 1u);
  EXPECT_EQ(s.line.feed.feeders[0].name, "a");
  ASSERT_EQ(s.line.faults.size(), 1u);
  EXPECT_EQ(s.line.faults[0].target, "sample_belt_1");
}

// The soft law's own heap knobs (dem.contact.soft_rolling_scale, soft_friction_scale): read
// from a scenario, refused out of range with the file, line, key, value and what is allowed,
// and what `sampleline calibrate --law hertz_mindlin` writes as its chosen knobs loads back.
TEST(SchemaKeys, SoftLawKnobsLoadAndAreRangeChecked) {
  const Scenario s = LoadScenarioText(
      "name: t\ndem:\n  contact_law: hertz_mindlin\n  contact:\n    soft_rolling_scale: 0.5\n"
      "    soft_friction_scale: 1.05\n",
      "test.yaml");
  const dem::DemConfig& c = s.dem;
  EXPECT_EQ(c.knobs.soft_rolling_scale, 0.5);
  EXPECT_EQ(c.knobs.soft_friction_scale, 1.05);
  EXPECT_EQ(c.knobs.rolling_scale, dem::ContactKnobs{}.rolling_scale);  // the impulse law's
  try {
    LoadScenarioText("name: t\ndem: {contact: {soft_friction_scale: -0.1}}\n", "test.yaml");
    ADD_FAILURE() << "a negative soft_friction_scale was accepted";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("test.yaml:2:", 0), 0u) << what;
    EXPECT_NE(what.find("soft_friction_scale: out of range (value -0.1; allowed: a number >= 0 "
                        "and <= 10"),
              std::string::npos)
        << what;
  }
  dem::CalibrationRecord record;
  record.design.law = "hertz_mindlin";
  record.design.factors = {{"soft_rolling_scale", 0.1, 0.9}, {"soft_friction_scale", 0.7, 1.1}};
  record.design.chosen.soft_rolling_scale = 0.26;
  record.design.chosen.soft_friction_scale = 0.88;
  record.design.chosen.soft_restitution_scale = 0.574236;
  const dem::DemConfig chosen = LoadScenarioText(dem::ChosenKnobsYaml(record), "chosen.yaml").dem;
  EXPECT_EQ(chosen.contact_law, dem::ContactLawKind::kHertzMindlin);
  EXPECT_EQ(chosen.knobs.soft_rolling_scale, 0.26);
  EXPECT_EQ(chosen.knobs.soft_friction_scale, 0.88);
  EXPECT_EQ(chosen.knobs.soft_restitution_scale, 0.574236);
}

// Every particle-stage key at each end of its range builds the stage: the schema's
// ranges are inside what dem/'s constructors assert.
TEST(SchemaKeys, EveryDemBoundBuildsTheParticleStage) {
  int built = 0;
  for (const ParameterInfo& p : DescribeParameters()) {
    if (p.key.rfind("dem.", 0) != 0 || std::isnan(p.min)) continue;
    for (const double v : {p.min, p.max}) {
      const std::string flag = p.key + "=" + Text(v);
      Scenario s;
      try {
        s = LoadScenarioText("name: t\npass_model: dem\n", "t.yaml", ParseOverrides({flag}));
      } catch (const ScenarioError& e) {
        EXPECT_EQ(e.file(), "--set " + flag) << e.what();  // a cross-field check, located
        continue;
      }
      EXPECT_NO_THROW(twin::MakeDemPassModel(s)) << flag;
      ++built;
    }
  }
  EXPECT_GT(built, 40);
}

}  // namespace
}  // namespace sampleline::scenarios
