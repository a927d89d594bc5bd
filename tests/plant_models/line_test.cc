#include "plant_models/stations/line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "plant_models/pile/segregation_landing.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/vezin.h"

namespace sampleline::plant {
namespace {

LineResults RunCycles(LineConfig config, int cycles,
                      const std::vector<LineObserver*>& observers = {}) {
  config.cycles = cycles;
  if (observers.empty()) config.state_sample_period_s = 0.0;
  GeometricPassModel model;
  return RunLine(config, model, observers);
}

LineResults OneCut(LineConfig config) {
  config.cycles = 1;
  config.state_sample_period_s = 0.0;
  GeometricPassModel model;
  return RunLine(config, model);
}

TEST(SamplingLine, PrimaryStillAcceleratingInTheStreamIsFlaggedAndBiased) {
  // Park clearance 2 cm: the cutter meets the stream after 2 cm of its 6.75 cm ramp, at
  // sqrt(2 * 1.5 * 0.02) = 0.245 m/s, and brakes before its trailing edge is out. The
  // slow edges linger in the stream: the increment is not Q A / V (the station's test,
  // primary_cutter_test.cc, checks it against the real motion), and every check says so.
  LineConfig config;
  config.primary.park_clearance_m = 0.02;
  const LineResults r = OneCut(config);
  const auto& cut = r.cycles.at(0).primary;
  EXPECT_FALSE(cut.constant_speed);
  EXPECT_NEAR(cut.speed_enter_m_per_s, std::sqrt(2.0 * 1.5 * 0.02), 1e-6);
  const double textbook = config.feed.total_rate_kg_per_s * 0.05 / 0.45;
  EXPECT_GT(std::abs(Sum(cut.increment_kg) - textbook) / textbook, 0.01);  // a bias worth reporting
  auto has_fail = [](const std::vector<CheckResult>& checks, const std::string& rule) {
    return std::any_of(checks.begin(), checks.end(), [&](const CheckResult& c) {
      return c.rule == rule && c.verdict == Verdict::kFail;
    });
  };
  EXPECT_TRUE(has_fail(r.timing_checks, "primary_constant_speed"));
  EXPECT_TRUE(has_fail(r.rule_checks, "primary_constant_speed_across_stream"));
  EXPECT_TRUE(std::any_of(r.alarms.begin(), r.alarms.end(), [](const AlarmEvent& a) {
    return a.rule == "primary_not_constant_speed";
  }));
}

// Each cycle's overflow check measures the largest increment against the cutter's own
// volume (the sector over the stream: the opening at its centre x blade height x stream
// depth, vezin_geometry.h): 0.09 x 117.1 / 97.1 x 0.05 x 0.04 m = 0.217 L for a 90 mm cutter,
// the figure of the predicted check (checks_test.cc) too.
TEST(SamplingLine, CycleOverflowCheckUsesTheCuttersOwnVolume) {
  LineConfig config;
  config.vezin.aperture_m = 0.090;
  const LineResults r = OneCut(config);
  const auto& checks = r.cycles.at(0).checks;
  const auto it = std::find_if(checks.begin(), checks.end(), [](const CheckResult& c) {
    return c.rule == "vezin_cutter_no_overflow";
  });
  ASSERT_NE(it, checks.end());
  double capacity = 0.0;
  for (const auto& [name, value] : it->figures) {
    if (name == "capacity_m3") capacity = value;
  }
  EXPECT_DOUBLE_EQ(capacity, VezinCutterCapacityM3(config.vezin));
  EXPECT_NEAR(
      capacity,
      0.090 * (config.vezin.cutting_radius_m + 0.02) / config.vezin.cutting_radius_m * 0.05 * 0.04,
      1e-15);
}

LineConfig Improved() {
  // The study's "improved" settings: primary 45 -> 34 cm/s, belt 1 3 -> 1.5 cm/s, feed at most 60
  // t/h.
  LineConfig c;
  c.name = "cds_improved";
  c.primary.speed_m_per_s = 0.34;
  c.belts.belt_1.speed_m_per_s = 0.015;
  c.feed.total_rate_kg_per_s = TonnesPerHourToKgPerS(60.0);
  return c;
}

Verdict VerdictOf(const std::vector<CheckResult>& checks, const std::string& rule) {
  for (const auto& c : checks) {
    if (c.rule == rule) return c.verdict;
  }
  ADD_FAILURE() << "no check " << rule;
  return Verdict::kFail;
}

// The number of pass windows (each W long, one per turn of period T) that meet a burden
// discharging over D seconds: the windows' starts must fall in an open interval of length
// D + W, which holds floor or ceil of (D + W) / T of them.
// T = 2 pi r / v from the slowest and fastest increments bounds it on both sides.
void ExpectIncrementCountFromGeometry(const CycleRecord& c, const LineConfig& config) {
  ASSERT_TRUE(c.pile_head_s && c.pile_tail_s);
  ASSERT_FALSE(c.increments.empty());
  double v_min = 1e9, v_max = 0.0;
  for (const auto& inc : c.increments) {
    v_min = std::min(v_min, inc.event.speed_m_per_s);
    v_max = std::max(v_max, inc.event.speed_m_per_s);
  }
  const double r = config.vezin.cutting_radius_m;
  // The window (vezin.h): the sector, the stream and both lips' tops, in angle; the event's
  // speed is the cutter's at the effective cutting radius r (vezin_pass.cc).
  const VezinGeometry g = VezinGeometry::FromConfig(config.vezin);
  const double window = r * (g.leave_angle_rad() - g.enter_angle_rad()) / v_min;
  const double x = *c.pile_tail_s - *c.pile_head_s + window;
  const double lo = std::floor(x / (2.0 * std::numbers::pi * r / v_min));
  const double hi = std::ceil(x / (2.0 * std::numbers::pi * r / v_max));
  const double n = static_cast<double>(c.increments.size());
  EXPECT_GE(n, lo);
  EXPECT_LE(n, hi);
}

// A periodic cutter keeping the fraction f = A / (2 pi r) of the time (kernel k(t), mean
// f over each turn T) takes S = integral q k dt of a burden of mass M. With K the periodic
// antiderivative of k - f (range at most f (1 - f) T) and q of total variation TV from 0
// back to 0, S - f M = -integral K dq, so |S / M - f| <= f (1 - f) T TV / (2 M).
/// `max_bound`: the largest bound the discharge's smoothness allows (see the callers).
void ExpectKeptFractionWithinBound(const CycleRecord& c, const LineConfig& config,
                                   double max_bound = 0.025) {
  // The sector beta = 2 asin(A / (2 r_e)) (cutter_pass.h) keeps beta / (2 pi): 10 % at the
  // plant's A = 60 mm, r_e = 97.08 mm (config.h derives r_e from that 10 % split).
  const double f = VezinGeometry::FromConfig(config.vezin).sector_rad() / (2.0 * std::numbers::pi);
  if (config.vezin.cutting_radius_m == VezinConfig{}.cutting_radius_m &&
      config.vezin.aperture_m == VezinConfig{}.aperture_m) {
    EXPECT_NEAR(f, 0.1, 1e-12);  // The study: "about 10 %"
  }
  const double turn =
      2.0 * std::numbers::pi * config.vezin.cutting_radius_m / config.vezin.cutter_speed_m_per_s;
  const double m = Sum(c.lot_kg);
  const double bound = f * (1.0 - f) * turn * c.feed_variation_kg_per_s / (2.0 * m);
  const double kept = Sum(c.sample_kg) / m;
  EXPECT_NEAR(kept, f, bound) << "cycle " << c.cycle;
  // So the share means within 2.5 percentage points (the bound grows with f (1 - f): 1.67
  // points at the original settings' 10 %).
  EXPECT_LT(bound, max_bound);
}

TEST(SamplingLine, OriginalSettingsTakeEightIncrementsAndKeepTheSectorsShare) {
  // The mean field's pile (no particle draw, pile_realisation.h): its smooth discharge
  // keeps the share's bound under 2.5 points. A pile of whole particles (the default) has
  // column-to-column noise in its flow that doubles the flow's total variation (bound
  // 3.6-4.5 points in three cycles); its share is within its own bound (checked below).
  LineConfig config;
  config.belts.segregation.pile_overdispersion = 0.0;
  const LineConfig drawn;
  for (const auto& c : RunCycles(drawn, 3).cycles) ExpectKeptFractionWithinBound(c, drawn, 1.0);
  const LineResults r = RunCycles(config, 3);
  ASSERT_EQ(r.cycles.size(), 3u);
  for (const auto& c : r.cycles) {
    EXPECT_TRUE(c.complete && !c.cut_short);
    // config.h derivation with the window of vezin.h: (10.52 + 0.2447) / 1.3555 = 7.94
    // passes meet the burden.
    EXPECT_GE(c.increments.size(), 7u);
    EXPECT_LE(c.increments.size(), 9u);
    ExpectIncrementCountFromGeometry(c, config);
    // The burden discharges over its belt-1 length / belt-1 speed = 0.3157 / 0.03 s.
    EXPECT_NEAR(*c.pile_tail_s - *c.pile_head_s, 10.52, 0.01);
    // Head 125.4 s after the cut (config.h derivation).
    EXPECT_NEAR(*c.pile_head_s - c.primary.start_s, 125.36, 0.02);
    ExpectKeptFractionWithinBound(c, config);
    // Nothing lost, and the cycle's lot is split exactly into sample and reject.
    EXPECT_EQ(Sum(c.lost_kg), 0.0);
    for (std::size_t j = 0; j < c.lot_kg.size(); ++j) {
      EXPECT_NEAR(c.sample_kg[j] + c.reject_kg[j], c.lot_kg[j], 1e-12 * Sum(c.lot_kg));
    }
    EXPECT_EQ(WorstVerdict(c.checks), Verdict::kPass);
  }
  EXPECT_EQ(WorstVerdict(r.timing_checks), Verdict::kPass);
  // Every rule but the vezin's speed, 0.635 m/s at the stream's outer edge (issue 30).
  for (const auto& rule : r.rule_checks) {
    EXPECT_EQ(rule.verdict,
              rule.rule == "vezin_speed_at_most_0.6" ? Verdict::kFail : Verdict::kPass)
        << rule.rule;
  }
  EXPECT_LT(r.balance.MaxRelativeResidual(), 1e-12);
}

// With the transfer's measured landing kernel (docs/segregation.md, "The transfer's landing
// spread"), the landed pile's front lies 7 tail scales ahead of its body: its first grains
// reach the vezin feed before the vezin starts (120 s after the cut), as the particle
// runs' splash does. The increment's head is the body's front (pile_body_front.h), the
// place the runs' discharge starts from: the timing check judges it, not the first grain.
// Bounds: the head lies within 3 fines sd of the rigid stream's (the 2.5 mm sd is
// 125.2 mm (2.5 / 7.9)^-0.248 = 166 mm, 1.66 s at belt 2's 0.10 m/s: 5 s), and what
// reached the stopped vezin is a splash, under 1 % of the lot.
TEST(SamplingLine, TheIncrementsHeadIsItsBodysFrontNotTheFirstThrownGrain) {
  LineConfig rigid;
  rigid.belts.segregation.pile_overdispersion = 0.0;
  const LineConfig thrown = WithMeasuredLanding(rigid);
  const LineResults a = RunCycles(rigid, 2);
  const LineResults b = RunCycles(thrown, 2);
  ASSERT_EQ(a.cycles.size(), 2u);
  ASSERT_EQ(b.cycles.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const CycleRecord& r = a.cycles[k];
    const CycleRecord& t = b.cycles[k];
    EXPECT_EQ(Sum(r.lost_kg), 0.0);
    EXPECT_GT(Sum(t.lost_kg), 0.0);
    EXPECT_LT(Sum(t.lost_kg), 0.01 * Sum(t.lot_kg));
    EXPECT_NEAR(*t.pile_head_s - t.primary.start_s, *r.pile_head_s - r.primary.start_s, 5.0);
    for (std::size_t j = 0; j < t.lot_kg.size(); ++j) {
      EXPECT_NEAR(t.sample_kg[j] + t.reject_kg[j], t.lot_kg[j], 1e-12 * Sum(t.lot_kg));
    }
  }
  EXPECT_EQ(VerdictOf(b.timing_checks, "increment_head_after_vezin_start"), Verdict::kPass);
  EXPECT_LT(b.balance.MaxRelativeResidual(), 1e-12);
}

// The timing geometry's landed body (belt_2_burden.h) is the line's: its head where the line
// records it, its last mass where the line's pile leaves belt 2, and as many increments in
// the body as the prediction's (discharge + pass) / turn, within one. The prediction lays the
// feed's make-up in every column, the line a pile segregated on belt 1 (its front holds
// another make-up, which the kernel spreads otherwise): the head may differ by a column's
// time (the grid's 40 columns over the landed pile: 0.67 s for the original plant, 0.90 s
// for the improved one; measured 0.34 and 0.48 s). The last mass is the landed pile's end,
// the same in both (the kernel's reach does not depend on the make-up).
TEST(SamplingLine, ThePredictedLandedBodyIsTheLinesBody) {
  for (const LineConfig& plant : {LineConfig{}, Improved()}) {
    LineConfig config = WithMeasuredLanding(plant);
    config.belts.segregation.pile_overdispersion = 0.0;  // the mean pile
    const CyclePrediction p = PredictCycle(config);
    const LineResults run = RunCycles(config, 1);
    ASSERT_EQ(run.cycles.size(), 1u);
    const CycleRecord& c = run.cycles[0];
    const double cut_s = c.primary.start_s;
    const double column_s =
        p.material_discharge_s / static_cast<double>(config.belts.segregation.grid_cells);
    EXPECT_NEAR(*c.pile_head_s - cut_s, p.head_after_cut_s, column_s);
    EXPECT_NEAR(*c.pile_tail_s - cut_s, p.tail_after_cut_s, 1e-3);
    // The body is longer than the rigid stream's (10.52 s, config.h) and shorter than the
    // landed pile.
    EXPECT_GT(p.burden_discharge_s, p.burden_length_belt_1_m / config.belts.belt_1.speed_m_per_s);
    EXPECT_LT(p.burden_discharge_s, p.material_discharge_s);
    int in_body = 0;
    for (const IncrementRecord& inc : c.increments) {
      if (inc.event.leave_s > *c.pile_head_s &&
          inc.event.enter_s < *c.pile_head_s + p.burden_discharge_s) {
        ++in_body;
      }
    }
    EXPECT_NEAR(in_body, p.expected_increments, 1.0);
    // The kernel's thin tails feed more passes than the body's.
    EXPECT_GT(static_cast<int>(c.increments.size()), in_body);
  }
}

TEST(SamplingLine, ImprovedSettingsTakeMoreIncrementsInsideTheWindow) {
  // config.h derivation: the 0.294 m burden on belt 1 at 1.5 cm/s discharges over 19.6 s:
  // 14.9 passes, head 141.2 s and tail 160.8 s after the cut, inside [120, 240] s.
  const LineConfig config = Improved();
  const LineResults improved = RunCycles(config, 2);
  const LineResults original = RunCycles(LineConfig{}, 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& c = improved.cycles[k];
    ExpectIncrementCountFromGeometry(c, config);
    EXPECT_GE(c.increments.size(), 14u);
    EXPECT_GT(c.increments.size(), original.cycles[k].increments.size());
    EXPECT_NEAR(*c.pile_head_s - c.primary.start_s, 141.2, 0.1);
    EXPECT_NEAR(*c.pile_tail_s - c.primary.start_s, 160.8, 0.1);
    ExpectKeptFractionWithinBound(c, config);
    // The slower primary takes the heavier increment Q A / V = 16.667 * 0.05 / 0.34.
    EXPECT_NEAR(Sum(c.lot_kg), TonnesPerHourToKgPerS(60.0) * 0.05 / 0.34, 1e-6);
  }
  EXPECT_EQ(WorstVerdict(improved.timing_checks), Verdict::kPass);
}

TEST(SamplingLine, HalvedBelt1SpeedIsFlaggedOnlyWhenTheIncrementLeavesTheWindow) {
  // Belt 1 at 1.5 cm/s with the 120 s delay kept. (a) 0.60 m belt: the front needs
  // (0.60 - 0.169) / 0.015 = 28.7 s instead of 13 s; head 141.1 s, tail 160.2 s after the
  // cut: inside the window, nothing flagged. (b) 2.0 m belt: (2.0 - 0.169) / 0.015 =
  // 122 s; head 234.4 s, tail 253.5 s > 240 s: the tail misses the window (the limit is
  // about 1.8 m).
  LineConfig fits;
  fits.belts.belt_1.speed_m_per_s = 0.015;
  LineConfig misses = fits;
  misses.belts.belt_1.length_m = 2.0;

  const LineResults a = RunCycles(fits, 2);
  EXPECT_NE(WorstVerdict(a.timing_checks), Verdict::kFail);
  for (const auto& c : a.cycles) {
    EXPECT_NEAR(*c.pile_tail_s - c.primary.start_s, 160.2, 0.2);
    EXPECT_EQ(Sum(c.lost_kg), 0.0);
  }
  const LineResults b = RunCycles(misses, 2);
  EXPECT_EQ(VerdictOf(b.timing_checks, "increment_tail_before_vezin_stop"), Verdict::kFail);
  EXPECT_EQ(VerdictOf(b.timing_checks, "increment_head_after_vezin_start"), Verdict::kPass);
  for (const auto& c : b.cycles) {
    EXPECT_NEAR(*c.pile_tail_s - c.primary.start_s, 253.5, 0.3);
    // What reached the vezin after it had parked is lost to the rejects.
    EXPECT_GT(Sum(c.lost_kg), 0.0);
    for (std::size_t j = 0; j < c.lot_kg.size(); ++j) {
      EXPECT_NEAR(c.sample_kg[j] + c.reject_kg[j], c.lot_kg[j], 1e-12 * Sum(c.lot_kg));
    }
  }
  // The lost tail leaves the kept fraction below 10 %.
  EXPECT_LT(Sum(b.cycles[0].sample_kg) / Sum(b.cycles[0].lot_kg), 0.095);
}

TEST(SamplingLine, DeterministicForASeedAndDifferentAcrossSeeds) {
  LineConfig config;
  config.feed.rate_fluctuation = 0.2;
  config.feed.composition_drift = 0.05;
  const LineResults a = RunCycles(config, 2);
  const LineResults b = RunCycles(config, 2);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.cycles[k].sample_kg, b.cycles[k].sample_kg);  // bit for bit
    EXPECT_EQ(a.cycles[k].increments.size(), b.cycles[k].increments.size());
  }
  config.seed = 2;  // other fluctuation phases: another lot
  const LineResults c = RunCycles(config, 2);
  EXPECT_NE(a.cycles[0].lot_kg, c.cycles[0].lot_kg);
}

class Recorder : public LineObserver {
 public:
  void OnPrimaryCut(const PrimaryCutEvent& e) override { Log("cut", e.time); }
  void OnVezinStart(kernel::SimTime t, int) override { Log("start", t); }
  void OnVezinIncrement(const VezinIncrementEvent& e) override {
    Log("increment", e.time);
    increments.push_back(e);
  }
  void OnVezinStop(kernel::SimTime t, int) override { Log("stop", t); }
  void OnVezinPark(kernel::SimTime t, int, double) override { Log("park", t); }
  void OnCycleSummary(const CycleSummaryEvent& e) override {
    Log("summary", e.time);
    summaries.push_back(e);
  }
  void OnStationState(const StationStateEvent& e) override {
    ++states;
    if (e.time < last) ++out_of_order;
    last = e.time;
  }
  void OnPileProfile(const PileProfileEvent& e) override { profiles.push_back(e); }
  void Log(const char* what, kernel::SimTime t) {
    if (t < last) ++out_of_order;
    last = t;
    if (sequence.empty() || sequence.back() != what) sequence.push_back(what);
  }
  std::vector<std::string> sequence;
  std::vector<VezinIncrementEvent> increments;
  std::vector<CycleSummaryEvent> summaries;
  std::vector<PileProfileEvent> profiles;
  int states = 0, out_of_order = 0;
  kernel::SimTime last;
};

TEST(SamplingLine, PublishesEventsInOrder) {
  Recorder rec;
  LineConfig config;
  config.state_sample_period_s = 1.0;
  const LineResults r = RunCycles(config, 1, {&rec});
  const std::vector<std::string> expected = {"cut",  "start", "increment",
                                             "stop", "park",  "summary"};
  EXPECT_EQ(rec.sequence, expected);
  EXPECT_EQ(rec.out_of_order, 0);
  ASSERT_EQ(rec.summaries.size(), 1u);
  EXPECT_EQ(rec.summaries[0].increments, static_cast<int>(rec.increments.size()));
  EXPECT_TRUE(rec.summaries[0].has_extraction);
  // Four stations sampled once a second from t = 0 to the summary (about 252 s).
  EXPECT_NEAR(rec.states, 4 * 253, 8);
  // Profiles at laying, at the belt-1 head, on landing and at the belt-2 head; the mass
  // of a profile is the burden's.
  ASSERT_EQ(rec.profiles.size(), 4u);
  double m = 0.0;
  for (const auto& cell : rec.profiles.back().cells_kg) m += Sum(cell);
  EXPECT_NEAR(m, Sum(r.cycles[0].lot_kg), 1e-9);
  EXPECT_LE(rec.profiles.back().cells_kg.size(),
            static_cast<std::size_t>(config.pile_profile_cells));
  // Every increment has an extraction against the lot.
  for (const auto& inc : rec.increments) EXPECT_TRUE(inc.has_extraction);
}

TEST(SamplingLine, TimingChecksFromEventsAloneMatchTheLine) {
  // What an LCM log carries (the line events) is enough to rebuild every cycle's
  // timeline: the checks on the rebuilt timelines equal those on the line's own records,
  // here for the configuration whose tail misses the window. Two observers see the same
  // events (the line keeps a list).
  LineConfig config;
  config.belts.belt_1.speed_m_per_s = 0.015;
  config.belts.belt_1.length_m = 2.0;
  config.state_sample_period_s = 0.5;
  TimelineRecorder recorder;
  Recorder other;
  const LineResults r = RunCycles(config, 2, {&recorder, &other});
  const auto rebuilt = CheckTiming(recorder.timelines(), TimingGeometry::FromConfig(config));
  ASSERT_EQ(rebuilt.size(), r.timing_checks.size());
  for (std::size_t i = 0; i < rebuilt.size(); ++i) {
    EXPECT_EQ(rebuilt[i].rule, r.timing_checks[i].rule);
    EXPECT_EQ(rebuilt[i].verdict, r.timing_checks[i].verdict) << rebuilt[i].rule;
    EXPECT_EQ(rebuilt[i].cycle, r.timing_checks[i].cycle);
  }
  EXPECT_EQ(WorstVerdict(rebuilt), Verdict::kFail);
  EXPECT_EQ(other.summaries.size(), 2u);
  EXPECT_EQ(recorder.timelines().size(), 2u);
}

TEST(SamplingLine, RejectsBadConfiguration) {
  kernel::Simulator sim(1);
  GeometricPassModel model;
  LineConfig c;
  // The scenario schema refuses these with a located message (scenarios/); built in code
  // and handed to the line, each is an invariant violated (logic_error), never a run.
  c.belts.belt_2.speed_m_per_s = 0.0;
  EXPECT_THROW(SamplingLine(c, sim, model), std::logic_error);
  c = LineConfig{};
  c.faults.push_back({FaultConfig::Kind::kFeederTrip, 10.0, 5.0, "feeder_9", 1});
  EXPECT_THROW(SamplingLine(c, sim, model), std::logic_error);
  c = LineConfig{};
  c.faults.push_back({FaultConfig::Kind::kBeltStop, 10.0, 5.0, "conveyor_x", 1});
  EXPECT_THROW(SamplingLine(c, sim, model), std::logic_error);
  c = LineConfig{};
  c.faults.push_back({FaultConfig::Kind::kPrimaryStall, 10.0, 0.0, "", 1});
  EXPECT_THROW(SamplingLine(c, sim, model), std::logic_error);
}

}  // namespace
}  // namespace sampleline::plant
