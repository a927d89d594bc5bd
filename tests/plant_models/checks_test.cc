#include "plant_models/checks/checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <regex>
#include <string>

#include "plant_models/checks/check_margin.h"

namespace sampleline::plant {
namespace {

const CheckResult* Find(const std::vector<CheckResult>& checks, const std::string& rule) {
  auto it = std::find_if(checks.begin(), checks.end(),
                         [&](const CheckResult& c) { return c.rule == rule; });
  return it == checks.end() ? nullptr : &*it;
}

Verdict VerdictOf(const std::vector<CheckResult>& checks, const std::string& rule) {
  const CheckResult* c = Find(checks, rule);
  EXPECT_NE(c, nullptr) << rule;
  return c ? c->verdict : Verdict::kFail;
}

TEST(SamplingRules, OriginalSettingsPassEveryRuleButTheVezinSpeedAtTheOuterEdge) {
  // The study's original settings: 50 and 60 mm apertures (3.3 D and 4 D), 0.45 m/s,
  // 70 deg edges, radial; 8 increments predicted; a 1.3 L increment in a 6 L bucket. The
  // vezin's 0.45 m/s is stated at the stream's inner edge (the shipped default), so its
  // outer edge moves at 0.45 x 137.1 / 97.1 = 0.635 m/s, over 0.6 (issue 30;
  // cutter_at_stream_test.cc).
  const auto checks = CheckSamplingRules(LineConfig{});
  for (const auto& c : checks) {
    EXPECT_EQ(c.verdict, c.rule == "vezin_speed_at_most_0.6" ? Verdict::kFail : Verdict::kPass)
        << c.rule << ": " << c.text;
  }
  const CheckResult* n = Find(checks, "min_increments_per_primary_predicted");
  ASSERT_NE(n, nullptr);
  // config.h derivation, with the window of vezin.h in angle at w = Vmax / r_e (sector
  // 36 deg = 61.0 mm at r_e, the 40 mm stream at its centre r_e + 20 mm = 33.2 mm at r_e,
  // lips 2 x 8.0 mm, at 0.45 m/s: 0.2447 s) and the turn 2 pi r_e / Vmax = 1.3555 s:
  // (10.52 + 0.2447) / 1.3555 = 7.94.
  EXPECT_NEAR(n->figures[0].second, 7.94, 0.02);
}

TEST(SamplingRules, StudyApertureLevels) {
  // The study's levels 15, 22.5, 30 mm are 1, 1.5, 2 D: below 3 D; 45 mm is exactly 3 D
  // (pass) and 60 mm 4 D. None is under 10 mm.
  for (double a : {0.015, 0.0225, 0.030, 0.045, 0.060}) {
    LineConfig c;
    c.vezin.aperture_m = a;
    const auto checks = CheckSamplingRules(c);
    EXPECT_EQ(VerdictOf(checks, "vezin_aperture_at_least_3D"),
              a >= 0.045 - 1e-12 ? Verdict::kPass : Verdict::kFail)
        << a;
    EXPECT_EQ(VerdictOf(checks, "vezin_aperture_at_least_10mm"), Verdict::kPass);
  }
  LineConfig c;
  c.vezin.aperture_m = 0.008;
  EXPECT_EQ(VerdictOf(CheckSamplingRules(c), "vezin_aperture_at_least_10mm"), Verdict::kFail);
}

TEST(SamplingRules, SpeedEdgeAngleAndEdges) {
  // Speed levels stated at the stream's outer edge, its fastest point: 45/60 cm/s pass the
  // 0.6 m/s rule of thumb, 75 cm/s and up fail.
  for (double v : {0.45, 0.60, 0.75, 1.05}) {
    LineConfig c;
    c.vezin.cutter_speed_at = StreamRadius::kOuter;
    c.vezin.cutter_speed_m_per_s = v;
    EXPECT_EQ(VerdictOf(CheckSamplingRules(c), "vezin_speed_at_most_0.6"),
              v <= 0.6 ? Verdict::kPass : Verdict::kFail);
  }
  // Edge angle levels: 1, 20, 35 deg fail (< 50: fines on the blade tops); 50 deg warns
  // (below the 59 deg internal friction); 70 deg passes.
  const std::pair<double, Verdict> levels[] = {{1, Verdict::kFail},
                                               {20, Verdict::kFail},
                                               {35, Verdict::kFail},
                                               {50, Verdict::kWarn},
                                               {70, Verdict::kPass}};
  for (const auto& [deg, verdict] : levels) {
    LineConfig c;
    c.vezin.edge_angle_rad = DegToRad(deg);
    EXPECT_EQ(VerdictOf(CheckSamplingRules(c), "vezin_edge_angle"), verdict) << deg;
  }
  LineConfig c;
  c.vezin.radial_edges = false;
  EXPECT_EQ(VerdictOf(CheckSamplingRules(c), "vezin_radial_edges"), Verdict::kFail);
}

TEST(SamplingRules, TooFewIncrementsAndOverflow) {
  // A 5x faster belt 1 (0.15 m/s) shortens the burden's discharge to about 0.3 / 0.15 s:
  // about 2 increments, under 7. A 1 L bucket cannot hold the 1.3 L increment.
  LineConfig c;
  c.belts.belt_1.speed_m_per_s = 0.15;
  c.primary.capacity_m3 = 0.001;
  const auto checks = CheckSamplingRules(c);
  EXPECT_EQ(VerdictOf(checks, "min_increments_per_primary_predicted"), Verdict::kFail);
  EXPECT_EQ(VerdictOf(checks, "primary_cutter_no_overflow"), Verdict::kFail);
}

double FigureOf(const CheckResult& check, const std::string& name) {
  for (const auto& [n, v] : check.figures) {
    if (n == name) return v;
  }
  ADD_FAILURE() << check.rule << " has no figure " << name;
  return 0.0;
}

// The vezin cutter holds its sector over the stream (vezin_geometry.h): the opening at the
// stream's centre (the aperture x 117.1 / 97.1) x blade height x stream depth. A 90 mm cutter
// is overflow-checked on its own 0.1085 x 0.05 x 0.04 m = 0.217 L, not on the 60 mm
// default's (issue 26: the capacity was a fixed figure that no aperture changed; issue 30:
// the sector widens across the stream).
TEST(SamplingRules, VezinOverflowIsCheckedOnTheCuttersOwnVolume) {
  LineConfig c;
  c.vezin.aperture_m = 0.090;
  // The checks are kept while their results are read (Find points into them).
  const std::vector<CheckResult> wide = CheckSamplingRules(c);
  const CheckResult* overflow = Find(wide, "vezin_cutter_no_overflow");
  ASSERT_NE(overflow, nullptr);
  const double widening = (c.vezin.cutting_radius_m + 0.02) / c.vezin.cutting_radius_m;
  EXPECT_DOUBLE_EQ(FigureOf(*overflow, "capacity_m3"), 0.090 * widening * 0.05 * 0.04);
  // A taller blade holds more as well: 108.5 mm x 80 mm x 40 mm = 0.347 L.
  c.vezin.blade_height_m = 0.080;
  const std::vector<CheckResult> tall = CheckSamplingRules(c);
  overflow = Find(tall, "vezin_cutter_no_overflow");
  ASSERT_NE(overflow, nullptr);
  EXPECT_DOUBLE_EQ(FigureOf(*overflow, "capacity_m3"), 0.090 * widening * 0.080 * 0.04);
}

// A hand-made timeline of the original plant: cut at 0, vezin 120..240 s, the burden
// into the vezin feed from 125.4 to 135.9 s, 8 increments at full speed, parked at 183 deg.
CycleTimeline GoodTimeline() {
  CycleTimeline t;
  t.cycle = 0;
  t.primary = PrimaryCutTiming{0.0, 0.594, 1.372, 1.967, 0.45, 0.45, false};
  t.vezin_start_s = 120.0;
  t.vezin_stop_s = 240.0;
  t.vezin_park_s = 241.6;
  t.park_angle_rad = DegToRad(183.0);
  t.pile_head_s = 125.4;
  t.pile_tail_s = 135.9;
  for (int i = 0; i < 8; ++i) t.increments.push_back({125.6 + 1.333 * i, 125.8 + 1.333 * i, 0.45});
  return t;
}

TEST(TimingChecks, GoodCyclePasses) {
  const TimingGeometry g = TimingGeometry::FromConfig(LineConfig{});
  // Rotor time constant J / c = 1 s: within 1 % of full speed after ln(100) = 4.605 s.
  EXPECT_NEAR(g.rotor_settle_s, 4.60517, 1e-4);
  const auto checks = CheckCycleTiming(GoodTimeline(), g, 600.0);
  for (const auto& c : checks) EXPECT_EQ(c.verdict, Verdict::kPass) << c.rule << ": " << c.text;
  EXPECT_EQ(WorstVerdict(checks), Verdict::kPass);
}

TEST(TimingChecks, EachFaultOfTheTimelineIsNamed) {
  const TimingGeometry g = TimingGeometry::FromConfig(LineConfig{});
  {  // Head before the start: the first part of the burden is lost.
    auto t = GoodTimeline();
    t.pile_head_s = 119.0;
    EXPECT_EQ(VerdictOf(CheckCycleTiming(t, g), "increment_head_after_vezin_start"),
              Verdict::kFail);
  }
  {  // Head 2 s after the start: in the window but the rotor is still at 86 % speed.
    auto t = GoodTimeline();
    t.pile_head_s = 122.0;
    EXPECT_EQ(VerdictOf(CheckCycleTiming(t, g), "vezin_at_speed_at_head"), Verdict::kWarn);
  }
  {  // Tail after the stop command.
    auto t = GoodTimeline();
    t.pile_tail_s = 241.0;
    const auto checks = CheckCycleTiming(t, g);
    EXPECT_EQ(VerdictOf(checks, "increment_tail_before_vezin_stop"), Verdict::kFail);
    EXPECT_EQ(VerdictOf(checks, "increment_head_after_vezin_start"), Verdict::kPass);
  }
  {  // Parked with the leading edge at 10 deg: the 36 deg sector covers the stream
     // (0 +- 9.8 deg: 40 mm at its centre, 117.1 mm out).
    auto t = GoodTimeline();
    t.park_angle_rad = DegToRad(10.0);
    EXPECT_EQ(VerdictOf(CheckCycleTiming(t, g), "vezin_parks_outside_stream"), Verdict::kFail);
  }
  {  // Primary below full speed when it entered.
    auto t = GoodTimeline();
    t.primary->speed_enter_m_per_s = 0.30;
    EXPECT_EQ(VerdictOf(CheckCycleTiming(t, g), "primary_constant_speed"), Verdict::kFail);
  }
  {  // Only 6 increments.
    auto t = GoodTimeline();
    t.increments.resize(6);
    EXPECT_EQ(VerdictOf(CheckCycleTiming(t, g), "min_increments_per_primary"), Verdict::kFail);
  }
  {  // The next cut comes before this cycle's vezin has parked.
    auto t = GoodTimeline();
    EXPECT_EQ(VerdictOf(CheckCycleTiming(t, g, 200.0), "cycles_do_not_overlap"), Verdict::kFail);
  }
}

TEST(TimingChecks, RunOnASequenceOfCycles) {
  // CheckTiming uses the next cycle's cut command for the overlap check: two cycles 600 s
  // apart pass; 200 s apart the first overlaps the second.
  const TimingGeometry g = TimingGeometry::FromConfig(LineConfig{});
  auto a = GoodTimeline();
  auto b = GoodTimeline();
  b.cycle = 1;
  b.primary->command_s = 600.0;
  EXPECT_EQ(VerdictOf(CheckTiming({a, b}, g), "cycles_do_not_overlap"), Verdict::kPass);
  b.primary->command_s = 200.0;
  EXPECT_EQ(VerdictOf(CheckTiming({a, b}, g), "cycles_do_not_overlap"), Verdict::kFail);
}

// Issue 27 item 5: a tail that went by before the vezin started is a whole increment the
// vezin never saw. It passed (tail 119 s <= stop 240 s) before the check compared it with
// the start as well.
TEST(TimingChecks, TailBeforeTheVezinStartFails) {
  const TimingGeometry g = TimingGeometry::FromConfig(LineConfig{});
  auto t = GoodTimeline();
  t.pile_head_s = 108.5;
  t.pile_tail_s = 119.0;
  const auto checks = CheckCycleTiming(t, g);
  EXPECT_EQ(VerdictOf(checks, "increment_tail_before_vezin_stop"), Verdict::kFail);
  const CheckResult* tail = Find(checks, "increment_tail_before_vezin_stop");
  ASSERT_NE(tail, nullptr);
  EXPECT_NE(tail->text.find("before the vezin started"), std::string::npos) << tail->text;
  // Its margin: the nearer limit, tail - start = 119 - 120 = -1 s.
  EXPECT_DOUBLE_EQ(*CheckMargin(*tail), -1.0);
}

// Issue 27 item 2: each check's margin, from the hand-made timeline's figures.
TEST(CheckMargins, EachTimingCheckHasItsMarginInItsUnit) {
  const TimingGeometry g = TimingGeometry::FromConfig(LineConfig{});
  const auto checks = CheckCycleTiming(GoodTimeline(), g, 600.0);
  auto margin = [&](const std::string& rule) {
    const CheckResult* c = Find(checks, rule);
    EXPECT_NE(c, nullptr) << rule;
    return c ? CheckMargin(*c) : std::nullopt;
  };
  // Head 125.4 s after the start at 120 s.
  EXPECT_NEAR(*margin("increment_head_after_vezin_start"), 5.4, 1e-12);
  // 5.4 s less the rotor's settling, ln(100) J / c = 4.60517 s (GoodCyclePasses).
  EXPECT_NEAR(*margin("vezin_at_speed_at_head"), 5.4 - g.rotor_settle_s, 1e-12);
  // The nearer of stop - tail = 240 - 135.9 and tail - start = 15.9: 15.9 s.
  EXPECT_NEAR(*margin("increment_tail_before_vezin_stop"), 15.9, 1e-12);
  // Next cut at 600 s, the cycle over at the vezin's park, 241.6 s.
  EXPECT_NEAR(*margin("cycles_do_not_overlap"), 600.0 - 241.6, 1e-12);
  // 0.45 m/s against full speed's lower bound 0.99 x 0.45 (speed_tolerance 1 %).
  EXPECT_NEAR(*margin("primary_constant_speed"), 0.45 * 0.01, 1e-12);
  EXPECT_NEAR(*margin("vezin_constant_speed"), 0.45 * 0.01, 1e-12);
  // 8 increments against at least 7.
  EXPECT_DOUBLE_EQ(*margin("min_increments_per_primary"), 1.0);
  EXPECT_FALSE(margin("vezin_parks_outside_stream").has_value());
  EXPECT_EQ(CheckMarginUnit("increment_head_after_vezin_start"), "s");
  EXPECT_EQ(CheckMarginUnit("vezin_constant_speed"), "m/s");
  EXPECT_EQ(CheckMarginUnit("vezin_parks_outside_stream"), "");
}

// The value a check names in "clears with KEY <= V s" (or >=).
double ClearingValue(const CheckResult& c, const std::string& key) {
  const std::regex re("clears with " + std::regex_replace(key, std::regex("\\."), "\\.") +
                      " [<>]= ([0-9.]+) s");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(c.text, m, re)) << c.text;
  return m.size() > 1 ? std::stod(m[1]) : 0.0;
}

// Issue 27 item 6: a failure or warning names the setting that clears it, and that setting
// does: the vezin started at the named delay (the start moves with it, the stop too) passes.
TEST(TimingChecks, TheNamedSettingClearsTheCheck) {
  const TimingGeometry g = TimingGeometry::FromConfig(LineConfig{});
  auto shifted = [](CycleTimeline t, double by_s) {
    *t.vezin_start_s += by_s;
    *t.vezin_stop_s += by_s;
    return t;
  };
  {  // Head 0.177 s before the start (the cycle 5): clears at a delay <= 119.8 s.
    auto t = GoodTimeline();
    t.pile_head_s = 119.823;
    const std::vector<CheckResult> checks = CheckCycleTiming(t, g);  // Find points into it
    const CheckResult* head = Find(checks, "increment_head_after_vezin_start");
    ASSERT_NE(head, nullptr);
    const double delay = ClearingValue(*head, "vezin.delay_s");
    EXPECT_DOUBLE_EQ(delay, 119.8);  // 120 - 0.177, rounded down to 0.1 s
    EXPECT_EQ(VerdictOf(CheckCycleTiming(shifted(t, delay - g.start_delay_s), g),
                        "increment_head_after_vezin_start"),
              Verdict::kPass);
  }
  {  // Head 2 s after the start, the rotor settled after 4.605 s: clears at <= 117.3 s.
    auto t = GoodTimeline();
    t.pile_head_s = 122.0;
    const std::vector<CheckResult> checks = CheckCycleTiming(t, g);  // Find points into it
    const CheckResult* at_speed = Find(checks, "vezin_at_speed_at_head");
    ASSERT_NE(at_speed, nullptr);
    const double delay = ClearingValue(*at_speed, "vezin.delay_s");
    EXPECT_DOUBLE_EQ(delay, 117.3);  // 120 + 2 - 4.605 = 117.39, rounded down
    EXPECT_EQ(VerdictOf(CheckCycleTiming(shifted(t, delay - g.start_delay_s), g),
                        "vezin_at_speed_at_head"),
              Verdict::kPass);
  }
  {  // Tail 1 s after the stop: a run of >= 121 s clears it.
    auto t = GoodTimeline();
    t.pile_tail_s = 241.0;
    const std::vector<CheckResult> checks = CheckCycleTiming(t, g);  // Find points into it
    const CheckResult* tail = Find(checks, "increment_tail_before_vezin_stop");
    ASSERT_NE(tail, nullptr);
    const double run = ClearingValue(*tail, "vezin.run_s");
    EXPECT_DOUBLE_EQ(run, 121.0);  // 120 + 1
    t.vezin_stop_s = *t.vezin_start_s + run;
    EXPECT_EQ(VerdictOf(CheckCycleTiming(t, g), "increment_tail_before_vezin_stop"),
              Verdict::kPass);
  }
}

// Issue 27 item 5: the increments taken beside the predicted count.
TEST(SamplingRules, IncrementsTakenBesideThePredictedCount) {
  // A cycle that took none fails, whatever the prediction said.
  const CheckResult none = CheckIncrementsTaken(0, 4, 600, 7);
  EXPECT_EQ(none.rule, "min_increments_per_primary_taken");
  EXPECT_EQ(none.verdict, Verdict::kFail);
  EXPECT_NE(none.text.find("0 (cycle 5)"), std::string::npos) << none.text;
  EXPECT_EQ(CheckIncrementsTaken(7, 0, 600, 7).verdict, Verdict::kPass);
  EXPECT_EQ(CheckIncrementsTaken(0, -1, 0, 7).verdict, Verdict::kFail);  // no cycle ran
}

}  // namespace
}  // namespace sampleline::plant
