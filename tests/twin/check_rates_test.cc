// Issue 27 items 2 and 5: the checks of every cycle counted once (twin/check_rates.h), from
// hand-made cycles whose figures are chosen so that every count, margin and rate below can
// be counted by hand.
#include "twin/check_rates.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "plant_models/failure_rate.h"
#include "twin/comparison.h"
#include "twin/verdict.h"

namespace sampleline::twin {
namespace {

constexpr const char* kHead = "increment_head_after_vezin_start";

// A complete cycle with a 2 kg primary increment, 8 increments (or none) and `lost_kg` lost.
plant::CycleRecord Cycle(int cycle, double lost_kg, int increments = 8) {
  plant::CycleRecord c;
  c.cycle = cycle;
  c.cut = true;
  c.complete = true;
  c.lot_kg = {2.0};
  c.sample_kg = {increments > 0 ? 0.2 : 0.0};
  c.lost_kg = {lost_kg};
  c.expected_count = {0.0};
  c.increments.resize(static_cast<std::size_t>(increments));
  return c;
}

plant::CheckResult Head(int cycle, double margin_s) {
  plant::CheckResult r;
  r.rule = kHead;
  r.cycle = cycle;
  r.verdict = margin_s >= 0.0 ? plant::Verdict::kPass : plant::Verdict::kFail;
  r.text = "head margin " + std::to_string(margin_s);
  r.figures = {{"head_margin_s", margin_s}};
  return r;
}

// 200 cycles over two replicates of 100; cycle k's head margin is 0.01 k - 0.02 s, so cycles
// 0 and 1 (of replicate 1) fail, by 0.02 and 0.01 s; cycle 1 lost 0.5 g, cycle 0 0.1 g.
RunResults TwoReplicates() {
  RunResults r;
  for (int rep = 0; rep < 2; ++rep) {
    CycleDigest d;
    for (int k = 0; k < 100; ++k) {
      const int n = 100 * rep + k;
      const double lost = n == 0 ? 1e-4 : n == 1 ? 5e-4 : 0.0;
      d.Add(Cycle(k, lost), {Head(k, 0.01 * n - 0.02)});
    }
    ReplicateRecord record;
    record.index = rep;
    record.digest = d;
    r.replicates.push_back(record);
  }
  return r;
}

TEST(CheckRates, CountsRateMarginAndWorstFailureOverReplicates) {
  const CheckRates rates = CycleCheckRates(TwoReplicates());
  ASSERT_EQ(rates.by_rule.size(), 1u);
  const CheckRate& head = rates.by_rule[0];
  EXPECT_EQ(head.rule, kHead);
  EXPECT_EQ(head.unit, "s");
  // 198 pass, 2 fail of 200: cycles 0 and 1.
  EXPECT_EQ(head.counts.checked, 200);
  EXPECT_EQ(head.counts.passed, 198);
  EXPECT_EQ(head.counts.warned, 0);
  EXPECT_EQ(head.counts.failed, 2);
  EXPECT_EQ(CountsText(head.counts), "198 pass, 0 warn, 2 fail of 200 checked");
  // The interval is plant_models/failure_rate.h's, not another one.
  const plant::FailureRate expected = plant::FailureRateOf(2, 200);
  EXPECT_DOUBLE_EQ(head.rate.lower, expected.lower);
  EXPECT_DOUBLE_EQ(head.rate.upper, expected.upper);
  // The sorted margins are 0.01 n - 0.02, n = 0..199: the minimum n = 0, the 5th percentile
  // at index floor(0.05 x 200) = 10, the median at index 100.
  EXPECT_NEAR(*head.margin_min, -0.02, 1e-12);
  EXPECT_NEAR(*head.margin_p5, 0.08, 1e-12);
  EXPECT_NEAR(*head.margin_median, 0.98, 1e-12);
  // The worst failure is the one that lost the most: cycle 1, 0.5 g of 2 kg = 0.025 %.
  ASSERT_TRUE(head.worst_failure.has_value());
  EXPECT_EQ(head.worst_failure->replicate, 0);
  EXPECT_EQ(head.worst_failure->cycle, 1);
  EXPECT_NEAR(*head.worst_failure->margin, -0.01, 1e-12);
  EXPECT_NEAR(head.worst_failure->lost_pct(), 0.025, 1e-12);
  // Two cycles of 200 failed a check.
  EXPECT_EQ(rates.cycles, 200);
  EXPECT_EQ(rates.cycles_failed, 2);
  EXPECT_EQ(rates.total.failed, 2);
}

TEST(CheckRates, TheHeadlineSaysHowOftenAndHowBadly) {
  const RunVerdict v = JudgeRun(TwoReplicates());
  const std::string h = v.Headline();
  // 2 of 200 is 1.00 %; FailureRateOf(2, 200) = [0.12, 3.57] % (Clopper-Pearson).
  EXPECT_NE(
      h.find("2 of 200 cycle checks failed, in 2 of 200 cycles: 1.00 % (95 % CI 0.12-3.57 %)"),
      std::string::npos)
      << h;
  EXPECT_NE(h.find("worst " + std::string(kHead) +
                   ", replicate 1, cycle 2: margin -0.010 s, 0.500 g lost"),
            std::string::npos)
      << h;
}

// A cycle that took no increment fails its count check; the findings leave that check out
// (the "no_increment" finding says it), the counts do not: the headline and compare count
// it as the terminal does.
TEST(CheckRates, ACycleWithoutIncrementsCountsItsCountCheck) {
  CycleDigest d;
  plant::CheckResult count = plant::CheckIncrementCount(0, 7, 0);
  d.Add(Cycle(0, 0.0, /*increments=*/0), {count});
  RunResults r;
  ReplicateRecord record;
  record.digest = d;
  r.replicates.push_back(record);
  const RunVerdict v = JudgeRun(r);
  EXPECT_EQ(v.cycle_checks.total.failed, 1);
  const std::string h = v.Headline();
  EXPECT_NE(h.find("1 of 1 cycle check failed"), std::string::npos) << h;
  EXPECT_NE(h.find("1 cycle took no increment"), std::string::npos) << h;
  // compare's timing counts are these (twin/comparison.h RunSide).
  const Comparison c = CompareRuns(r, CycleFigureRecorder{}, r, CycleFigureRecorder{}, 5.0);
  ASSERT_EQ(c.base.timing.size(), 1u);
  EXPECT_EQ(c.base.timing[0].failed, 1);
  EXPECT_EQ(c.base.timing_failed, 1);
}

}  // namespace
}  // namespace sampleline::twin
