// Issue 30: where the vezin's aperture and speed are stated, what the cutter is at the
// stream's inner and outer edges, and the rules checked where they matter. The stream spans
// the effective cutting radius r_i = 0.06 / (2 sin 18 deg) = 97.08 mm to r_o = r_i + 40 mm
// (config.h); with radial edges the opening and the speed grow as the radius.

#include "plant_models/cutter_at_stream.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "plant_models/checks/checks.h"
#include "plant_models/expected_counts.h"
#include "plant_models/vezin_geometry.h"

namespace sampleline::plant {
namespace {

const double kRi = 0.060 / (2.0 * std::sin(std::numbers::pi * 0.1));  // config.h
const double kRo = kRi + 0.040;                                       // + stream depth
const double kRc = kRi + 0.020;                                       // the centre

const CheckResult& Rule(const std::vector<CheckResult>& checks, const std::string& rule) {
  const auto it = std::find_if(checks.begin(), checks.end(),
                               [&](const CheckResult& c) { return c.rule == rule; });
  if (it == checks.end()) throw std::runtime_error("no rule " + rule);
  return *it;
}

double Figure(const CheckResult& c, const std::string& name) {
  for (const auto& [n, v] : c.figures)
    if (n == name) return v;
  throw std::runtime_error(c.rule + " has no figure " + name);
}

TEST(CutterAtStream, DefaultsAreTheShippedGeometryBitForBit) {
  // Both stated at the inner edge (the shipped default): the station's aperture, rotor and
  // sector are the figures as they were before the keys existed (results unchanged).
  const VezinConfig v;
  EXPECT_EQ(VezinGeometry::FromConfig(v).aperture_m, v.aperture_m);
  EXPECT_EQ(RotorDynamics::FromConfig(v).target_rad_per_s,
            v.cutter_speed_m_per_s / v.cutting_radius_m);
  const CutterAtStream c = VezinAtStream(v);
  EXPECT_EQ(c.opening_inner_m, 0.060);
  EXPECT_EQ(c.speed_inner_m_per_s, 0.45);
  // Outer edge: 60 mm x 137.08 / 97.08 = 84.7 mm and 45 cm/s x 1.412 = 63.5 cm/s (issue 30).
  EXPECT_NEAR(c.opening_outer_m, 0.060 * kRo / kRi, 1e-12);
  EXPECT_NEAR(c.speed_outer_m_per_s, 0.6354, 1e-4);
  // Rotor 0.45 / 0.09708 = 4.635 rad/s = 0.738 turns/s; sector 36 deg (the 10 % split).
  EXPECT_NEAR(c.rotor_rad_per_s, 4.6353, 1e-4);
  EXPECT_NEAR(c.sector_rad * 180.0 / std::numbers::pi, 36.0, 1e-9);
}

TEST(CutterAtStream, EachReferenceMovesTheCutterAsTheRadiusSays) {
  // A stated at the outer edge: the narrowest opening is A r_i / r_o = 42.5 mm, the sector
  // 2 asin(0.06 / (2 x 0.13708)) = 25.3 deg; at the centre A r_i / r_c = 49.7 mm.
  VezinConfig v;
  v.aperture_at = StreamRadius::kOuter;
  EXPECT_NEAR(VezinAtStream(v).opening_inner_m, 0.060 * kRi / kRo, 1e-12);
  EXPECT_NEAR(VezinAtStream(v).sector_rad, 2.0 * std::asin(0.060 / (2.0 * kRo)), 1e-12);
  EXPECT_NEAR(VezinGeometry::FromConfig(v).aperture_m, 0.060 * kRi / kRo, 1e-12);
  v.aperture_at = StreamRadius::kCentre;
  EXPECT_NEAR(VezinAtStream(v).opening_inner_m, 0.060 * kRi / kRc, 1e-12);
  // A radius given: 200 mm; the opening at r_i is 60 x 97.08 / 200 = 29.1 mm.
  v.aperture_at = StreamRadius::kRadius;
  v.aperture_radius_m = 0.200;
  EXPECT_NEAR(VezinAtStream(v).opening_inner_m, 0.060 * kRi / 0.200, 1e-12);
  // V stated at the outer edge: the rotor turns 0.45 / 0.13708 = 3.283 rad/s and the inner
  // edge moves at 0.45 x r_i / r_o = 0.319 m/s; the outer edge at exactly 0.45.
  VezinConfig s;
  s.cutter_speed_at = StreamRadius::kOuter;
  const CutterAtStream c = VezinAtStream(s);
  EXPECT_NEAR(c.rotor_rad_per_s, 0.45 / kRo, 1e-12);
  EXPECT_NEAR(RotorDynamics::FromConfig(s).target_rad_per_s, 0.45 / kRo, 1e-12);
  EXPECT_NEAR(c.speed_inner_m_per_s, 0.45 * kRi / kRo, 1e-12);
  EXPECT_EQ(c.speed_outer_m_per_s, 0.45);
}

TEST(CutterAtStream, SpeedRuleFailsWhereOnlyTheOuterEdgeExceeds06) {
  // The shipped plant: 0.45 m/s at the inner edge passes 0.6 m/s there, but the cutter meets
  // the stream's outer edge at 0.635 m/s: the rule, checked at the fastest point, fails and
  // says where. (Before issue 30 it was checked on the 0.45 m/s and passed.)
  const LineConfig plant;
  const std::vector<CheckResult> checks = CheckSamplingRules(plant);
  const CheckResult& speed = Rule(checks, "vezin_speed_at_most_0.6");
  EXPECT_EQ(speed.verdict, Verdict::kFail) << speed.text;
  EXPECT_NEAR(Figure(speed, "speed_m_per_s"), 0.6354, 1e-4);
  EXPECT_NEAR(Figure(speed, "radius_m"), kRo, 1e-12);
  EXPECT_NE(speed.text.find("outer edge (r = 137.1 mm)"), std::string::npos) << speed.text;
  // The failure names the largest stated speed that passes: 45 cm/s x 0.6 / 0.6354 = 42.5.
  EXPECT_NE(speed.text.find("clears with vezin.cutter_speed_cm_per_s <= 42.5"), std::string::npos)
      << speed.text;
  // 0.42 m/s at the inner edge is 0.593 m/s at the outer: passes.
  LineConfig slower;
  slower.vezin.cutter_speed_m_per_s = 0.42;
  EXPECT_EQ(Rule(CheckSamplingRules(slower), "vezin_speed_at_most_0.6").verdict, Verdict::kPass);
  // The same 0.45 m/s stated at the outer edge is the fastest point itself: passes.
  LineConfig at_outer;
  at_outer.vezin.cutter_speed_at = StreamRadius::kOuter;
  EXPECT_EQ(Rule(CheckSamplingRules(at_outer), "vezin_speed_at_most_0.6").verdict, Verdict::kPass);
  // The primary is linear: its speed is the same across the stream, and says so.
  const CheckResult& primary = Rule(checks, "primary_speed_at_most_0.6");
  EXPECT_EQ(primary.verdict, Verdict::kPass);
  EXPECT_NE(primary.text.find("across the whole stream"), std::string::npos) << primary.text;
  EXPECT_EQ(primary.text.find("clears with"), std::string::npos) << "a pass needs no remedy";
  // A primary at 70 cm/s fails and is cleared at 60 cm/s (linear: the stated speed is the
  // speed across the stream).
  LineConfig fast_primary;
  fast_primary.primary.speed_m_per_s = 0.70;
  const std::vector<CheckResult> fast_checks = CheckSamplingRules(fast_primary);
  const CheckResult& too_fast = Rule(fast_checks, "primary_speed_at_most_0.6");
  EXPECT_EQ(too_fast.verdict, Verdict::kFail);
  EXPECT_NE(too_fast.text.find("clears with primary.cutter_speed_cm_per_s <= 60.0"),
            std::string::npos)
      << too_fast.text;
}

TEST(CutterAtStream, ApertureRulesAtTheNarrowestOpening) {
  // 60 mm stated at the outer edge is 42.5 mm at the inner edge, under 3 D = 45 mm: fails,
  // checked at r = 97.1 mm. At the inner edge (the default) it is 4 D: passes.
  LineConfig c;
  c.vezin.aperture_at = StreamRadius::kOuter;
  const std::vector<CheckResult> checks = CheckSamplingRules(c);
  const CheckResult& d3 = Rule(checks, "vezin_aperture_at_least_3D");
  EXPECT_EQ(d3.verdict, Verdict::kFail) << d3.text;
  EXPECT_NEAR(Figure(d3, "aperture_m"), 0.060 * kRi / kRo, 1e-12);
  EXPECT_NE(d3.text.find("inner edge (r = 97.1 mm)"), std::string::npos) << d3.text;
  EXPECT_EQ(Rule(CheckSamplingRules(LineConfig{}), "vezin_aperture_at_least_3D").verdict,
            Verdict::kPass);
  // 12 mm at the outer edge is 8.5 mm at the inner: under the 10 mm floor.
  c.vezin.aperture_m = 0.012;
  EXPECT_EQ(Rule(CheckSamplingRules(c), "vezin_aperture_at_least_10mm").verdict, Verdict::kFail);
}

TEST(CutterAtStream, OverflowRuleOnTheSectorsRealVolume) {
  // A 90 mm cutter (at the inner edge) holds the sector between the stream's edges: the
  // opening at the centre 90 x 117.08 / 97.08 = 108.5 mm x blade 50 mm x depth 40 mm =
  // 0.217 L; before issue 30 it was checked on 90 x 50 x 40 mm = 0.18 L, the sector's
  // inner-edge width carried across the whole stream.
  LineConfig c;
  c.vezin.aperture_m = 0.090;
  const std::vector<CheckResult> checks = CheckSamplingRules(c);
  const CheckResult& overflow = Rule(checks, "vezin_cutter_no_overflow");
  EXPECT_NEAR(Figure(overflow, "capacity_m3"), 0.090 * kRc / kRi * 0.05 * 0.04, 1e-15);
  EXPECT_NEAR(VezinCutterCapacityM3(c.vezin), 0.2171e-3, 1e-7);
  EXPECT_NE(overflow.text.find("between r = 97.1 mm and 137.1 mm"), std::string::npos)
      << overflow.text;
  // Stated at the outer edge the same 90 mm is a smaller sector: 90 x 117.08 / 137.08 mm wide
  // at the centre, 0.154 L.
  c.vezin.aperture_at = StreamRadius::kOuter;
  EXPECT_NEAR(VezinCutterCapacityM3(c.vezin), 0.090 * kRc / kRo * 0.05 * 0.04, 1e-15);
}

TEST(CutterAtStream, LinesNameBothEdgesOfBothCutters) {
  const std::vector<std::string> lines = CutterAtStreamLines(LineConfig{});
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  EXPECT_NE(all.find("primary cutter (linear): opening 50.0 mm and speed 45.0 cm/s"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("inner edge (r = 97.1 mm): opening 60.0 mm, speed 45.0 cm/s"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("outer edge (r = 137.1 mm): opening 84.7 mm, speed 63.5 cm/s"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("rotor 4.635 rad/s (0.738 turns/s), sector 36.00 deg"), std::string::npos)
      << all;
}

TEST(ExpectedCounts, FedMassOverParticleMassTimesTheShare) {
  // 0.1 kg of 15 mm spheres at 2830 kg/m3 (4/3 pi 7.5^3 mm3 x 2.83 g/cm3 = 5.00 g each) is 20.0
  // particles; a share of 0.25 of them: 5.0. A class with no particle mass expects none.
  const double m15 = SphereMassKg(0.015, 2830.0);
  EXPECT_NEAR(m15, 5.0010e-3, 1e-7);
  const PerClass n = ExpectedPassCounts({0.1, 0.2}, {m15, 0.0}, 0.25);
  EXPECT_NEAR(n[0], 0.1 / m15 * 0.25, 1e-12);
  EXPECT_EQ(n[1], 0.0);
  // ceil(5 / 0.4) = 13 cycles; exactly 5 resolves; nothing expected: no number would do.
  EXPECT_EQ(UnitsToResolve(0.4), 13u);
  EXPECT_EQ(UnitsToResolve(5.0), 1u);
  EXPECT_EQ(UnitsToResolve(0.0), 0u);
  EXPECT_TRUE(Resolved(5.0));
  EXPECT_FALSE(Resolved(4.99));
  // The default window: sector 36 deg over 36 + stream 40 mm / 117.08 mm (19.57 deg) + two
  // lips atan(8 / 97.08) (2 x 4.71 deg) = 65.0 deg: 0.554.
  EXPECT_NEAR(VezinGeometry::FromConfig(VezinConfig{}).sector_share_of_window(), 0.554, 1e-3);
}

}  // namespace
}  // namespace sampleline::plant
