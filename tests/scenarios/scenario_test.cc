#include "scenarios/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace sampleline::scenarios {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    LoadScenarioText(text, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Scenario, ConvertsPlantUnitsToSiOnce) {
  const Scenario s = LoadScenarioText(
      "name: t\n"
      "feed: {feed_rate_t_per_h: 73}\n"
      "primary: {cutter_speed_cm_per_s: 34, aperture_mm: 50}\n"
      "vezin: {edge_angle_deg: 70, delay_s: 120}\n",
      "test.yaml");
  EXPECT_DOUBLE_EQ(s.line.feed.total_rate_kg_per_s, 73.0 * 1000.0 / 3600.0);  // t/h -> kg/s
  EXPECT_DOUBLE_EQ(s.line.primary.speed_m_per_s, 0.34);                       // cm/s -> m/s
  EXPECT_DOUBLE_EQ(s.line.primary.aperture_m, 0.050);                         // mm -> m
  EXPECT_DOUBLE_EQ(s.line.vezin.edge_angle_rad, 70.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(s.line.vezin.start_delay_s, 120.0);
}

// Each error class, with the exact one-line shape FILE:LINE:COL: KEY: PROBLEM (value; allowed).
TEST(Scenario, UnknownKeySuggestsTheNearestKnownOne) {
  EXPECT_EQ(ErrorOf("name: t\nprimary:\n  cutter_sped_cm_per_s: 45\n"),
            "test.yaml:3:3: primary.cutter_sped_cm_per_s: unknown key (did you mean "
            "'cutter_speed_cm_per_s'?) (value cutter_sped_cm_per_s; allowed: keys here: "
            "acceleration_m_per_s2, aperture_mm, cut_interval_s, cutter_speed_cm_per_s, "
            "deceleration_m_per_s2, discharge_delay_s, discharge_duration_s, first_cut_s, "
            "park_clearance_mm)");
}

TEST(Scenario, UnknownTopLevelKeyWithoutCloseMatch) {
  const std::string e = ErrorOf("name: t\nzzzzzzzz: 1\n");
  EXPECT_EQ(e.rfind("test.yaml:2:1: zzzzzzzz: unknown key (value zzzzzzzz; allowed: keys here:", 0),
            0u)
      << e;
}

TEST(Scenario, WrongType) {
  EXPECT_EQ(ErrorOf("name: t\nprimary: {cutter_speed_cm_per_s: fast}\n"),
            "test.yaml:2:34: primary.cutter_speed_cm_per_s: expected a number (value fast; "
            "allowed: a number >= 1 and <= 500 (cm/s))");
  // 'maybe' starts at column 32 of "belts: {segregation: {enabled: maybe}}".
  EXPECT_EQ(ErrorOf("name: t\nbelts: {segregation: {enabled: maybe}}\n"),
            "test.yaml:2:32: belts.segregation.enabled: expected true or false (value maybe; "
            "allowed: true or false)");
  EXPECT_EQ(ErrorOf("name: t\nprimary: 45\n"),
            "test.yaml:2:10: primary: expected a mapping of keys (value 45; allowed: keys: "
            "acceleration_m_per_s2 aperture_mm cut_interval_s cutter_speed_cm_per_s "
            "deceleration_m_per_s2 discharge_delay_s discharge_duration_s first_cut_s "
            "park_clearance_mm)");
}

TEST(Scenario, MissingRequiredKey) {
  EXPECT_EQ(ErrorOf("seed: 3\n"),
            "test.yaml:1:1: name: required key is missing (value <missing>; allowed: 1 to 64 of "
            "A-Z a-z 0-9 _ . -, starting with a letter or digit)");
  EXPECT_EQ(ErrorOf("name: t\nfaults: [{kind: feeder_trip}]\n"),
            "test.yaml:2:10: faults[0].time_s: required key is missing (value <missing>; "
            "allowed: {kind, time_s, duration_s, target, count})");
}

TEST(Scenario, OutOfRangeValues) {
  EXPECT_EQ(ErrorOf("name: t\nprimary: {cutter_speed_cm_per_s: -45}\n"),
            "test.yaml:2:34: primary.cutter_speed_cm_per_s: out of range (value -45; allowed: "
            "a number >= 1 and <= 500 (cm/s))");
  EXPECT_EQ(ErrorOf("name: t\nvezin: {aperture_mm: 0}\n"),
            "test.yaml:2:22: vezin.aperture_mm: out of range (value 0; allowed: a number >= 1 "
            "and <= 1000 (mm))");
  // The pile's overdispersion factor (issue 14 item 4): 0 is allowed (no draw), not below.
  EXPECT_EQ(ErrorOf("name: t\nbelts: {segregation: {pile_overdispersion: -1}}\n"),
            "test.yaml:2:44: belts.segregation.pile_overdispersion: out of range (value -1; "
            "allowed: a number >= 0 and <= 1000000)");
  EXPECT_EQ(ErrorOf("name: t\ncycles: 2.5\n"),
            "test.yaml:2:9: cycles: expected a whole number (decimal digits only) (value 2.5; "
            "allowed: a whole number >= 1 and <= 100000)");
}

TEST(Scenario, HugeNumbers) {
  EXPECT_EQ(ErrorOf("name: t\nfeed: {feed_rate_t_per_h: 1e400}\n"),
            "test.yaml:2:27: feed.feed_rate_t_per_h: out of range (too large to represent) (value "
            "1e400; allowed: a number >= 0.1 and <= 10000 (t/h))");
  EXPECT_EQ(ErrorOf("name: t\nfeed: {feed_rate_t_per_h: 1e9}\n"),
            "test.yaml:2:27: feed.feed_rate_t_per_h: out of range (value 1e9; allowed: a number "
            ">= 0.1 and <= 10000 (t/h))");
}

TEST(Scenario, CrossFieldDelayLongerThanCutInterval) {
  EXPECT_EQ(ErrorOf("name: t\nprimary: {cut_interval_s: 100}\nvezin: {delay_s: 120}\n"),
            "test.yaml:3:18: vezin.delay_s: the vezin delay is not shorter than the cut "
            "interval (100 s) (value 120; allowed: a delay < primary.cut_interval_s)");
}

TEST(Scenario, ClassFractionsMustSumTo100) {
  EXPECT_EQ(ErrorOf("name: t\nmaterial:\n  top_size_mm: 15\n  classes:\n"
                    "    - {size_mm: 2.5, mass_fraction_pct: 50}\n"
                    "    - {size_mm: 15, mass_fraction_pct: 40}\n"),
            "test.yaml:5:5: material.classes: mass fractions do not add up to 100 % (value 90 "
            "%; allowed: fractions summing to 100)");
}

TEST(Scenario, FaultKindSuggestion) {
  EXPECT_EQ(ErrorOf("name: t\nfaults: [{kind: sensor_mis, time_s: 5}]\n"),
            "test.yaml:2:17: faults[0].kind: unknown fault kind (did you mean 'sensor_miss'?) "
            "(value sensor_mis; allowed: sensor_miss, feeder_trip, belt_stop or primary_stall)");
}

// Malformed files: each gives a one-line located message (never a crash).
TEST(Scenario, MalformedFilesGiveOneLineLocatedErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated", "name: t\nprimary: {cutter_speed_cm_per_s: 45\n"},
      {"bad indentation", "name: t\nprimary:\n  aperture_mm: 50\n   cut_interval_s: 600\n"},
      {"tab", "name: t\nprimary:\n\taperture_mm: 50\n"},
      {"list at top", "- a\n- b\n"},
      {"scalar at top", "just text\n"},
      {"empty", ""},
      {"comment only", "# nothing here\n"},
      // (An unclosed double quote is not here: yaml-cpp 0.7 reads it as a scalar that runs
      // to the end of the file, and the loader then sees a valid name.)
      {"unclosed bracket", "name: t\nprimary: {aperture_mm: [50}\n"},
  };
  for (const auto& [what, text] : cases) {
    const std::string e = ErrorOf(text);
    EXPECT_NE(e, "(no error)") << what;
    EXPECT_EQ(e.find('\n'), std::string::npos) << what << ": " << e;
    EXPECT_EQ(e.rfind("test.yaml", 0), 0u) << what << ": " << e;
  }
}

TEST(Scenario, SetParameterValidatesLikeAFile) {
  Scenario s = LoadScenarioText("name: t\n", "test.yaml");
  SetParameter(s, "vezin.aperture_mm", 22.5, "sweep.yaml");
  EXPECT_DOUBLE_EQ(s.line.vezin.aperture_m, 0.0225);
  EXPECT_THROW(SetParameter(s, "vezin.aperture_mm", -1, "sweep.yaml"), ScenarioError);
  try {
    SetParameter(s, "vezin.apertur_mm", 1, "sweep.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'vezin.aperture_mm'"), std::string::npos)
        << e.what();
  }
}

TEST(Scenario, DescribeListsEveryParameterWithUnitDefaultAndMeaning) {
  const auto params = DescribeParameters();
  ASSERT_GT(params.size(), 50u);
  for (const auto& p : params) {
    EXPECT_FALSE(p.meaning.empty()) << p.key;
    EXPECT_FALSE(p.allowed.empty()) << p.key;
    EXPECT_FALSE(p.default_text.empty()) << p.key;
  }
  // Defaults are shown in plant units: the original cutter speed 0.45 m/s is 45 cm/s.
  const auto it = std::find_if(params.begin(), params.end(), [](const auto& p) {
    return p.key == "vezin.cutter_speed_cm_per_s";
  });
  ASSERT_NE(it, params.end());
  EXPECT_EQ(it->default_text, "45");
  EXPECT_EQ(it->unit, "cm/s");
}

}  // namespace
}  // namespace sampleline::scenarios
