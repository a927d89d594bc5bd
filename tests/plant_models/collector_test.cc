// The collector and the reject return alone (no line).

#include "plant_models/collector.h"

#include <gtest/gtest.h>

#include "plant_models/extraction.h"
#include "plant_models/reject_return.h"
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
