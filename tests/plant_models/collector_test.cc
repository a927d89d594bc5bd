// The collector and the reject return alone (no line).

#include "plant_models/stations/collector.h"

#include <gtest/gtest.h>

#include "plant_models/extraction.h"
#include "plant_models/stations/reject_return.h"
#include "tests/plant_models/station_fixture.h"

namespace sampleline::plant {
namespace {

using kernel::Seconds;

struct Station : StationFixture {
  explicit Station(const LineConfig& c)
      : StationFixture(c), rejects(config, sim, book), collector(config, book, rejects) {}
  MassBalance Balance() const {
    MassBalance b = EmptyBalance();
    collector.AddTo(b);
    rejects.AddTo(b);
    return b;
  }
  RejectReturn rejects;
  Collector collector;
};

TEST(Collector, KeepsUpToItsCapacityAndOverflowsTheRestToTheRejects) {
  // Capacity 1 kg; 0.6 kg then 0.6 kg: 1.0 kg kept, 0.2 kg overflow (in the proportions
  // of the second load), one alarm.
  LineConfig c;
  c.cycles = 1;
  c.collector.capacity_kg = 1.0;
  Station s{c};
  s.sim.Schedule(Seconds(1), s.ev_test, [&] { s.collector.Add(0, s.InFeedProportions(0.6)); });
  s.sim.Schedule(Seconds(2), s.ev_test, [&] { s.collector.Add(0, s.InFeedProportions(0.6)); });
  s.sim.RunUntil(Seconds(3));
  EXPECT_NEAR(Sum(s.collector.sample_kg()), 1.0, 1e-15);
  EXPECT_NEAR(Sum(s.book.at(0).overflow_kg), 0.2, 1e-15);
  EXPECT_NEAR(Sum(s.book.at(0).reject_kg), 0.2, 1e-15);
  EXPECT_NEAR(Sum(s.book.at(0).sample_kg), 1.0, 1e-15);
  ASSERT_EQ(s.book.alarms().size(), 1u);
  EXPECT_EQ(s.book.alarms()[0].rule, "collector_overflow");
  const MassBalance b = s.Balance();
  EXPECT_NEAR(Sum(b.sample_kg) + Sum(b.reject_kg), 1.2, 1e-15);
}

// Three cycles, capacity 1 kg, the collector changed every `period_s` (0: never).
LineConfig ThreeCycles(double period_s) {
  LineConfig c;
  c.cycles = 3;
  c.collector.capacity_kg = 1.0;
  c.collector.change_period_s = period_s;
  return c;
}

// 0.6 kg at 10 s, 0.6 kg at 120 s, 0.3 kg at 310 s; the run ends at 350 s.
void RunThreeLoads(Station& s) {
  s.sim.Schedule(Seconds(10), s.ev_test, [&] { s.collector.Add(0, s.InFeedProportions(0.6)); });
  s.sim.Schedule(Seconds(120), s.ev_test, [&] { s.collector.Add(1, s.InFeedProportions(0.6)); });
  s.sim.Schedule(Seconds(310), s.ev_test, [&] { s.collector.Add(2, s.InFeedProportions(0.3)); });
  s.sim.RunUntil(Seconds(350));
}

TEST(Collector, TheLabTakesTheCompositeAwayEveryChangePeriod) {
  // Capacity 1 kg, changed every 100 s: 0.6 kg at 10 s and 0.6 kg at 120 s fall into two
  // composites and nothing overflows (without the change-over 0.2 kg would). Nothing
  // arrives between 200 s and 300 s: that composite is empty. 0.3 kg at 310 s is what
  // the collector holds when the run ends at 350 s.
  Station s{ThreeCycles(100.0)};
  RunThreeLoads(s);
  EXPECT_TRUE(s.book.alarms().empty());
  EXPECT_EQ(Sum(s.book.at(1).overflow_kg), 0.0);
  EXPECT_NEAR(Sum(s.collector.held_kg()), 0.3, 1e-15);
  // The balance counts every composite with the sample: 0.6 + 0.6 + 0.3 kg.
  EXPECT_NEAR(Sum(s.Balance().sample_kg), 1.5, 1e-15);
  const std::vector<LabComposite> got = s.collector.Composites(Seconds(350));
  ASSERT_EQ(got.size(), 4u);
  const double kg[] = {0.6, 0.6, 0.0, 0.3}, start[] = {0, 100, 200, 300},
               end[] = {100, 200, 300, 350};
  const int first[] = {0, 1, -1, 2};
  for (std::size_t k = 0; k < got.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(got[k].number, static_cast<int>(k));
    EXPECT_NEAR(Sum(got[k].kg), kg[k], 1e-15);
    EXPECT_EQ(got[k].start_s, start[k]);
    EXPECT_EQ(got[k].end_s, end[k]);
    EXPECT_EQ(got[k].first_cycle, first[k]);
    EXPECT_EQ(got[k].last_cycle, first[k]);
    EXPECT_EQ(got[k].taken, k < 3);
    EXPECT_EQ(Sum(got[k].overflow_kg), 0.0);
  }
}

TEST(Collector, WithoutChangeOversOneCompositeFillsAndOverflows) {
  // change_period_s = 0: the same loads as above overflow 0.5 kg of the 1.5 kg.
  Station s{ThreeCycles(0.0)};
  RunThreeLoads(s);
  const std::vector<LabComposite> got = s.collector.Composites(Seconds(350));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NEAR(Sum(got[0].kg), 1.0, 1e-15);
  EXPECT_NEAR(Sum(got[0].overflow_kg), 0.5, 1e-15);
  EXPECT_FALSE(got[0].taken);
  EXPECT_EQ(got[0].first_cycle, 0);
  EXPECT_EQ(got[0].last_cycle, 2);
  ASSERT_EQ(s.book.alarms().size(), 1u);
}

TEST(RejectReturn, RejectsReachTheMillFeedAfterTheTransit) {
  // transit 60 s (default): a reject at 10 s is back on the mill feed belt at 70 s.
  LineConfig c;
  c.cycles = 1;
  Station s{c};
  s.sim.Schedule(Seconds(10), s.ev_test, [&] { s.rejects.Add(0, s.InFeedProportions(3.0)); });
  s.sim.RunUntil(kernel::Micros(69'999'999));
  EXPECT_NEAR(Sum(s.Balance().reject_kg), 3.0, 1e-15);
  EXPECT_EQ(Sum(s.Balance().reject_returned_kg), 0.0);
  s.sim.RunUntil(Seconds(70));
  EXPECT_NEAR(Sum(s.Balance().reject_returned_kg), 3.0, 1e-15);
  EXPECT_NEAR(Sum(s.book.at(0).reject_kg), 3.0, 1e-15);
}

}  // namespace
}  // namespace sampleline::plant
