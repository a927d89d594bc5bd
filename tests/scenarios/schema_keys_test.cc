// No dead keys (issue 11) and no field without a key (issue 26). The fields are read from
// the headers themselves (tests/scenarios/struct_fields.h): the Scenario's own members
// (scenarios/scenario_config.h), the line's LineConfig and every struct it nests
// (plant_models/config.h) and the geometric model's options. Every field is bound by a
// schema row (SAMPLELINE_MEMBER names it) or listed below as deliberately no key, with
// why; every key, set to another value within its range, changes exactly the field it
// binds; and every field a key binds is read by a model's source. A field added to
// config.h without a key, or a key whose field no model reads, fails here without anyone
// updating a list of fields. The dem.* keys bind the engines' structs, which
// dem_fields_test.cc holds against their own headers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dem/dem_config.h"
#include "dem/lab/calibration_report.h"
#include "scenarios/scenario.h"
#include "scenarios/schema.h"
#include "tests/scenarios/struct_fields.h"
#include "twin/dem_factory.h"
#include "twin/run_fingerprint.h"

namespace sampleline::scenarios {
namespace {

namespace fs = std::filesystem;
using struct_fields::ReadsAsMember;

// The headers that define the Scenario and the structs below it, as one text.
std::string ScenarioHeaders() {
  const fs::path src = SAMPLELINE_SOURCE_DIR;
  return struct_fields::ReadText(src / "scenarios/scenario_config.h") +
         struct_fields::ReadText(src / "plant_models/config.h") +
         struct_fields::ReadText(src / "plant_models/stations/geometric_pass.h");
}

// The Scenario's fields that are deliberately no scalar key, and why.
const struct_fields::NotKeys& NotKeys() {
  static const struct_fields::NotKeys kNotKeys = {
      {"source", "the file the scenario came from (the loader's)"},
      {"where", "where each key that was given came from (the loader's)"},
      {"dem", "the engines' struct: dem_fields_test.cc holds its members against its header"},
      {"liggghts", "the LIGGGHTS engine's struct: dem_fields_test.cc, likewise"},
      {"line.material.moisture_fraction",
       "not modelled: no station or pass model reads it (material.moisture_pct is retired)"},
      {"line.material.drawdown_angle_rad",
       "not modelled by the line (material.drawdown_angle_deg is retired); the virtual lab's "
       "draw-down target defaults to it"},
      {"line.feed.feed_update_period_s", "numerics: the step the feed is constant over"},
      {"line.primary.capacity_m3", "no key yet: the assumed 6 L bucket (config.h)"},
      {"line.belts.belt_1.name", "the belt's name: fault targets and the bus name it"},
      {"line.belts.belt_2.name", "the belt's name: fault targets and the bus name it"},
      {"line.vezin.stream_depth_m", "no key yet: the assumed 40 mm of the stream's footprint"},
      {"line.vezin.drop_height_m", "no key yet: the assumed 0.3 m fall to the cutter lip"},
      {"line.vezin.radial_edges", "the cutter's edges are radial; a sampling rule checks it"},
      {"line.vezin.pass_motion_sample_period_s", "numerics: the rotor-motion samples' period"},
      {"line.reject_return.transit_s", "no key yet: the assumed 60 s return"},
      {"line.pile_profile_cells", "output, not physics: the bus's coarse pile profiles"},
  };
  return kNotKeys;
}

// The list sections (material.classes, feed.feeders, faults): keys of the file, no schema
// rows; the member each fills.
const std::map<std::string, std::string>& ListSections() {
  static const std::map<std::string, std::string> kLists = {
      {"line.material.classes", "material.classes"},
      {"line.feed.feeders", "feed.feeders"},
      {"line.faults", "faults"},
  };
  return kLists;
}

// Fields with a key that no model is meant to read, and why.
const std::map<std::string, std::string>& NotRead() {
  static const std::map<std::string, std::string> kNotRead = {
      {"description", "free text for the file's readers, like a comment"},
  };
  return kNotRead;
}

bool IsEngineMember(const std::string& member) {
  return member.rfind("dem.", 0) == 0 || member.rfind("liggghts.", 0) == 0;
}

// Every field of the Scenario, as `headers` define them ("line.vezin.aperture_m").
std::vector<std::string> HeaderFields(const std::string& headers) {
  const struct_fields::Structs structs = struct_fields::ParseStructs(headers);
  if (!structs.count("Scenario")) return {};
  return struct_fields::MemberPaths(structs, "Scenario", "");
}

// What is wrong between the headers' fields and the schema's rows (empty: nothing).
std::vector<std::string> FieldProblems(const std::string& headers) {
  const std::vector<std::string> fields = HeaderFields(headers);
  if (fields.empty()) return {"struct Scenario not found"};
  struct_fields::Rows rows;
  for (const detail::Param& p : detail::Schema()) {
    if (!IsEngineMember(p.member)) rows[p.member].push_back(p.key);
  }
  for (const auto& [member, key] : ListSections()) rows[member].push_back(key);
  return struct_fields::BindingProblems(fields, rows, NotKeys());
}

// The fields the models read: every field of the headers that a row binds, but those listed
// as no key or as read by no model; and the members the engines' rows bind.
const std::vector<std::string>& ModelFields() {
  static const std::vector<std::string> fields = [] {
    std::set<std::string> bound;
    for (const detail::Param& p : detail::Schema()) bound.insert(p.member);
    std::vector<std::string> out;
    for (const std::string& f : HeaderFields(ScenarioHeaders())) {
      if (bound.count(f) && !NotKeys().count(f) && !NotRead().count(f)) out.push_back(f);
    }
    for (const detail::Param& p : detail::Schema()) {
      if (IsEngineMember(p.member)) out.push_back(p.member);
    }
    return out;
  }();
  return fields;
}

// A row's value in `s`, as a number (a text by its hash).
double RowValue(const detail::Param& p, Scenario& s) {
  if (p.number) return p.number(s);
  if (p.integer) return p.integer(s);
  if (p.integer64) return static_cast<double>(p.integer64(s));
  if (p.boolean) return p.boolean(s) ? 1.0 : 0.0;
  return static_cast<double>(std::hash<std::string>{}(p.get_text(s)));
}

using Fields = std::map<std::string, double>;

// The fields the models read, by member path, with their values in `scenario`.
Fields Consumed(const Scenario& scenario) {
  Scenario s = scenario;  // the rows' accessors take a scenario they may write
  std::map<std::string, const detail::Param*> row_of;
  for (const detail::Param& p : detail::Schema()) row_of[p.member] = &p;
  Fields f;
  for (const std::string& field : ModelFields()) f[field] = RowValue(*row_of.at(field), s);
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
  if (p.key == "vezin.aperture_at" || p.key == "vezin.cutter_speed_at") return {"outer"};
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

// A radius of a stated vezin figure means something only with its reference at `radius`
// (validate.cc refuses it alone): it is set with its companion (the --set and the field that
// also moves); none for every other key.
struct Companion {
  std::string set;
  std::string member;
};
std::optional<Companion> CompanionOf(const std::string& key) {
  static const std::map<std::string, Companion> kWith = {
      {"vezin.aperture_radius_mm", {"vezin.aperture_at=radius", "line.vezin.aperture_at"}},
      {"vezin.cutter_speed_radius_mm",
       {"vezin.cutter_speed_at=radius", "line.vezin.cutter_speed_at"}}};
  const auto with = kWith.find(key);
  if (with == kWith.end()) return std::nullopt;
  return with->second;
}

// The first of Candidates(p) that loads as a --set (with its companion's) over the minimal
// scenario (a cross-field check may refuse some), with the scenario it gives; none: every
// candidate was refused.
struct Candidate {
  std::string value;
  Scenario scenario;
};
std::optional<Candidate> FirstLoadingCandidate(const ParameterInfo& p) {
  const std::optional<Companion> companion = CompanionOf(p.key);
  for (const std::string& value : Candidates(p)) {
    std::vector<std::string> sets = {p.key + "=" + value};
    if (companion) sets.push_back(companion->set);
    try {
      return Candidate{value, LoadScenarioText("name: t\n", "t.yaml", ParseOverrides(sets))};
    } catch (const ScenarioError&) {
      continue;  // a cross-field check refused this value; try the next
    }
  }
  return std::nullopt;
}

TEST(SchemaKeys, EveryKeyChangesWhatAModelReads) {
  const Scenario base = LoadScenarioText("name: t\n", "t.yaml");
  const Fields before = Consumed(base);
  int keys = 0;
  for (const ParameterInfo& p : DescribeParameters()) {
    if (p.type == "list") continue;  // list sections: ListsReachTheLine below
    const detail::Param* row = detail::FindParam(p.key);
    ASSERT_NE(row, nullptr) << p.key;
    if (NotRead().count(row->member)) continue;
    ++keys;
    std::vector<std::string> expected = {row->member};
    if (const auto companion = CompanionOf(p.key)) expected.push_back(companion->member);
    std::sort(expected.begin(), expected.end());
    const std::optional<Candidate> c = FirstLoadingCandidate(p);
    ASSERT_TRUE(c) << p.key << ": no value other than the default loads";
    auto changed = Changed(before, Consumed(c->scenario));
    std::sort(changed.begin(), changed.end());
    // Exactly one consumed field moves: the one the key binds (and its companion's).
    EXPECT_EQ(changed, expected) << p.key << "=" << c->value << " changed "
                                 << (changed.empty() ? "nothing a model reads" : changed[0]);
  }
  EXPECT_GT(keys, 80);
}

// The fingerprint that keys resumes and reruns (twin/run_fingerprint.h) comes from the same
// table: every key but the free-text description moves it, and so does a value that the
// 10 digits of results.json's parameters do not show (issue 33 finding 1).
TEST(SchemaKeys, EveryKeyChangesTheRunFingerprint) {
  const std::string before = twin::RunFingerprint(LoadScenarioText("name: t\n", "t.yaml"), false);
  int keys = 0;
  for (const ParameterInfo& p : DescribeParameters()) {
    if (p.type == "list" || p.key == "description") continue;
    const std::optional<Candidate> c = FirstLoadingCandidate(p);
    ASSERT_TRUE(c) << p.key << ": no value other than the default loads";
    EXPECT_NE(twin::RunFingerprint(c->scenario, false), before) << p.key << "=" << c->value;
    ++keys;
  }
  EXPECT_GT(keys, 80);
  auto fingerprint = [](const std::string& text) {
    return twin::RunFingerprint(LoadScenarioText("name: t\n" + text, "t.yaml"), false);
  };
  EXPECT_NE(fingerprint("vezin: {aperture_mm: 30.00000000001}\n"),
            fingerprint("vezin: {aperture_mm: 30}\n"));
  EXPECT_EQ(fingerprint("description: another text\n"), before);
  EXPECT_NE(fingerprint("material: {classes: [{size_mm: 2.5, mass_fraction_pct: 100}]}\n"), before);
  EXPECT_NE(fingerprint("feed: {feeders: [{name: a, share_pct: 100}]}\n"), before);
  EXPECT_NE(fingerprint("faults: [{kind: sensor_miss, time_s: 30}]\n"), before);
  // Whether state samples are sent moves results in the 11th digit (docs/outputs.md).
  EXPECT_NE(twin::RunFingerprint(LoadScenarioText("name: t\n", "t.yaml"), true), before);
}

// Every field of the headers has its row, or is listed as no key with why; every row binds
// a field; no field has two rows.
TEST(SchemaKeys, EveryFieldHasAKey) {
  for (const std::string& problem : FieldProblems(ScenarioHeaders())) ADD_FAILURE() << problem;
  EXPECT_GT(ModelFields().size(), 100u);  // about 75 of the line's and the run's, 35 engines'
}

TEST(SchemaKeys, EveryKeyNamesItsField) {
  for (const detail::Param& p : detail::Schema()) {
    EXPECT_FALSE(p.member.empty()) << p.key << ": built without SAMPLELINE_MEMBER";
  }
  std::set<std::string> lists;
  for (const auto& [member, key] : ListSections()) lists.insert(key);
  for (const ParameterInfo& info : detail::ListInfos()) {
    EXPECT_TRUE(lists.erase(info.key)) << info.key << ": a list section without its field";
  }
  EXPECT_TRUE(lists.empty()) << *lists.begin() << " is no list section";
}

// The check sees what a header change does: a field added to config.h without a row fails
// it (one in a comment does not), in a struct LineConfig holds and in one nested deeper; a
// field removed from under its row fails it too. Problems come in the headers' order.
TEST(SchemaKeys, AFieldWithoutAKeyIsFound) {
  std::string text = ScenarioHeaders();
  const auto insert_after = [&text](const std::string& anchor, const std::string& what) {
    const std::size_t at = text.find(anchor);
    ASSERT_NE(at, std::string::npos) << anchor;
    text.insert(at + anchor.size(), what);
  };
  insert_after("struct VezinConfig {",
               "\n  // double commented_out = 1.0;\n  /* int also_not = 2; */\n"
               "  double dummy_field_m = 0.5;\n");
  EXPECT_EQ(FieldProblems(text),
            std::vector<std::string>{"line.vezin.dummy_field_m has no schema row"});
  insert_after("struct SegregationConfig {", "\n  bool nested_dummy = false;\n");
  EXPECT_EQ(FieldProblems(text),
            (std::vector<std::string>{"line.belts.segregation.nested_dummy has no schema row",
                                      "line.vezin.dummy_field_m has no schema row"}));
  std::string removed = ScenarioHeaders();
  const std::string top_size = "double top_size_m = 0.015;";
  ASSERT_NE(removed.find(top_size), std::string::npos);
  removed.erase(removed.find(top_size), top_size.size());
  EXPECT_EQ(FieldProblems(removed),
            std::vector<std::string>{
                "material.top_size_mm binds line.material.top_size_m, not a parsed member"});
}

// The sources of the models: what reads a field (the schema's own folder, which sets and
// cross-checks every field, and the tests are no model).
const std::string& ModelSources() {
  static const std::string sources = [] {
    const fs::path src = SAMPLELINE_SOURCE_DIR;
    return struct_fields::SourcesBelow(
        {src / "plant_models", src / "dem", src / "messaging", src / "twin"});
  }();
  return sources;
}

// Every field a key binds is read as a member by a model's source (by its name alone: a
// name as common as `name` or `speed_m_per_s` is read somewhere whatever the key does; the
// test above ties each key to its field).
TEST(SchemaKeys, EveryFieldAKeyBindsHasAReader) {
  for (const std::string& field : ModelFields()) {
    const std::string leaf = field.substr(field.rfind('.') + 1);
    EXPECT_TRUE(ReadsAsMember(ModelSources(), leaf)) << field << ": no model source reads it";
  }
}

// The reader check can fail: the moisture, no key, is read by no model.
TEST(SchemaKeys, AFieldNoModelReadsHasNoReader) {
  EXPECT_FALSE(ReadsAsMember(ModelSources(), "moisture_fraction"));
  EXPECT_TRUE(ReadsAsMember(ModelSources(), "top_size_m"));  // the sampling rules'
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
