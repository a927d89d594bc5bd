// The feed station alone (no line): what it feeds, what the cutter in the stream takes,
// and a feeder trip.

#include "plant_models/stations/feeders.h"

#include <gtest/gtest.h>

#include "plant_models/extraction.h"
#include "tests/plant_models/station_fixture.h"

namespace sampleline::plant {
namespace {

using kernel::Seconds;

// A cutter that intercepts a fixed fraction of the stream all the time.
class FractionCut final : public StreamCut {
 public:
  FractionCut(const kernel::Simulator& sim, double fraction) : sim_(sim), fraction_(fraction) {}
  double TakeInterceptedSeconds() override {
    const double dc = InterceptedSeconds();
    last_ = sim_.now();
    return dc;
  }
  double InterceptedSeconds() const override { return fraction_ * (sim_.now() - last_).seconds(); }
  void Receive(const PerClass& kg) override {
    if (taken.empty()) taken.assign(kg.size(), 0.0);
    for (std::size_t j = 0; j < kg.size(); ++j) taken[j] += kg[j];
  }
  PerClass taken;

 private:
  const kernel::Simulator& sim_;
  double fraction_;
  kernel::SimTime last_;
};

struct Station : StationFixture {
  explicit Station(const LineConfig& c) : StationFixture(c), feed(config, sim, book) {}
  MassBalance Balance() const {
    MassBalance b = EmptyBalance();
    feed.AddTo(b);
    return b;
  }
  FeedStation feed;
};

TEST(FeedStation, SteadyFeedIsRateTimesTime) {
  // Default feed: 73 t/h = 20.2778 kg/s, steady, in the material's proportions; with no
  // cutter the whole of it is mill feed. Over 100 s: 2027.78 kg.
  Station s{LineConfig{}};
  s.feed.Start();
  s.sim.RunUntil(Seconds(100));
  const MassBalance b = s.Balance();
  const double q = s.config.feed.total_rate_kg_per_s;
  EXPECT_NEAR(Sum(b.fed_kg), q * 100.0, 1e-9 * q * 100.0);
  for (std::size_t j = 0; j < b.fed_kg.size(); ++j) {
    EXPECT_NEAR(b.fed_kg[j], q * 100.0 * s.config.material.classes[j].mass_fraction, 1e-9);
    EXPECT_EQ(b.mill_feed_kg[j], b.fed_kg[j]);
  }
}

TEST(FeedStation, TheCutterTakesItsFractionAndTheMillTheRest) {
  // A cutter intercepting 1/6 of the stream for 50 s takes q * 50 / 6 = 168.98 kg; fed =
  // mill + taken exactly (round-off), banked at every feed step.
  Station s{LineConfig{}};
  FractionCut cut(s.sim, 1.0 / 6.0);
  s.feed.Connect(&cut);
  s.feed.Start();
  s.sim.RunUntil(Seconds(50));
  s.feed.Bank();
  const MassBalance b = s.Balance();
  const double q = s.config.feed.total_rate_kg_per_s;
  EXPECT_NEAR(Sum(cut.taken), q * 50.0 / 6.0, 1e-9 * q * 50.0);
  for (std::size_t j = 0; j < b.fed_kg.size(); ++j) {
    EXPECT_NEAR(b.fed_kg[j], b.mill_feed_kg[j] + cut.taken[j], 1e-12 * b.fed_kg[j]);
  }
}

TEST(FeedStation, ATrippedFeederStopsItsShare) {
  // feeder_1 (half the rate) trips at 10 s for 20 s: over 100 s the feed is
  // q * (100 - 0.5 * 20) = 90 q, with one trip and one restart alarm.
  Station s{LineConfig{}};
  s.feed.Start();
  const int f1 = s.feed.feeders().Index("feeder_1");
  s.sim.Schedule(Seconds(10), s.ev_test, [&] { s.feed.SetTripped(f1, true); });
  s.sim.Schedule(Seconds(30), s.ev_test, [&] { s.feed.SetTripped(f1, false); });
  s.sim.RunUntil(Seconds(100));
  const double q = s.config.feed.total_rate_kg_per_s;
  EXPECT_NEAR(Sum(s.Balance().fed_kg), 90.0 * q, 1e-9 * q * 100.0);
  ASSERT_EQ(s.book.alarms().size(), 2u);
  EXPECT_EQ(s.book.alarms()[0].rule, "feeder_trip");
  EXPECT_EQ(s.book.alarms()[1].rule, "feeder_restart");
  EXPECT_THROW(s.feed.feeders().Index("feeder_9"), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
