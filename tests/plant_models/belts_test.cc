// The belts station alone (no line): a burden laid on belt 1 travels, transfers,
// travels on belt 2 and discharges into the vezin feed; stops delay it exactly.

#include "plant_models/stations/belts.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "plant_models/extraction.h"
#include "plant_models/pile/pile_shape.h"
#include "tests/plant_models/station_fixture.h"

namespace sampleline::plant {
namespace {

using kernel::Seconds;

// Segregation off: the burden keeps its laid columns (the field has its own tests).
LineConfig Plain() {
  LineConfig c;
  c.cycles = 1;
  c.belts.segregation.enabled = false;
  return c;
}

struct Station : StationFixture {
  explicit Station(const LineConfig& c) : StationFixture(c), belts(config, sim, book, vezin_feed) {
    belts.ConnectTail([this](int cycle) {
      tails.push_back(cycle);
      vezin_feed.TakeUntil(sim.now());  // as the vezin would: resolve what has fallen
    });
    belts.Start();
  }
  MassBalance Balance() const {
    MassBalance b = EmptyBalance();
    belts.AddTo(b);
    return b;
  }
  Belts belts;
  std::vector<int> tails;
};

// The primary increment of the original settings, Q A / V = 2.2531 kg, in the feed's
// proportions.
PerClass Increment(const Station& s) {
  return s.InFeedProportions(s.config.feed.total_rate_kg_per_s * 0.05 / 0.45);
}

// Where the burden's front starts: ShapeBurden (pile_shape_test.cc checks it) puts it
// 0.210 m ahead of the landing point for this increment (config.h derivation).
double FrontOffset(const LineConfig& c, const PerClass& kg) {
  return ShapeBurden(Sum(kg) / c.material.bulk_density_kg_per_m3, c.material.repose_angle_rad,
                     c.belts.belt_1.speed_m_per_s, c.primary.discharge_duration_s,
                     c.belts.belt_1.width_m, c.belts.segregation.grid_cells)
      .front_offset_m;
}

TEST(Belts, ABurdenReachesTheVezinFeedOnTimeAndWhole) {
  // Front at belt 1's head after (0.60 - 0.210) / 0.03 = 13.0 s, transfer 0.5 s, belt 2
  // 10.6 / 0.10 = 106 s: head into the vezin feed 119.5 s after laying (config.h). The
  // burden, 0.316 m long on belt 1, is stretched 0.10 / 0.03 times at the transfer and
  // leaves belt 2 in 0.316 / 0.03 = 10.5 s (the stretch cancels). All of it goes into the
  // feed (round-off), none of it stays on the belts.
  Station s{Plain()};
  const PerClass kg = Increment(s);
  s.sim.Schedule(Seconds(0), s.ev_test, [&] { s.belts.Lay(0, kg); });
  s.sim.RunUntil(Seconds(5));
  EXPECT_NEAR(Sum(s.Balance().belt_1_kg), Sum(kg), 1e-15);
  s.sim.RunUntil(Seconds(200));
  const CycleRecord& r = s.book.at(0);
  const double head_s = (0.60 - FrontOffset(s.config, kg)) / 0.03 + 0.5 + 10.6 / 0.10;
  ASSERT_TRUE(r.pile_head_s && r.pile_tail_s);
  EXPECT_NEAR(*r.pile_head_s, head_s, 2e-6);
  EXPECT_NEAR(*r.pile_head_s, 119.5, 0.05);
  EXPECT_NEAR(*r.pile_tail_s - *r.pile_head_s, 10.5, 0.05);
  ASSERT_EQ(s.tails, std::vector<int>{0});
  const PerClass delivered = s.vezin_feed.Delivered(s.sim.now());
  for (std::size_t j = 0; j < kg.size(); ++j) EXPECT_NEAR(delivered[j], kg[j], 1e-12 * Sum(kg));
  const MassBalance b = s.Balance();
  EXPECT_EQ(Sum(b.belt_1_kg) + Sum(b.belt_2_kg) + Sum(b.in_flight_kg), 0.0);
  // The feed's peak flow: the largest column over its duration (total variation is
  // at least twice the peak: up from 0 and back).
  EXPECT_GT(r.feed_peak_kg_per_s, 0.0);
  EXPECT_GE(r.feed_variation_kg_per_s, 2.0 * r.feed_peak_kg_per_s - 1e-12);
}

TEST(Belts, AStoppedBeltDelaysTheBurdenByTheStop) {
  // Belt 1 stops at 5 s for 30 s (the burden stands), belt 2 at 122 s for 10 s (mid
  // discharge: the feed pauses): head 30 s and tail 40 s later than without stops.
  Station plain{Plain()};
  const PerClass kg = Increment(plain);
  plain.sim.Schedule(Seconds(0), plain.ev_test, [&] { plain.belts.Lay(0, kg); });
  plain.sim.RunUntil(Seconds(300));

  Station s{Plain()};
  const int b1 = s.belts.Index("sample_belt_1"), b2 = s.belts.Index("sample_belt_2");
  s.sim.Schedule(Seconds(0), s.ev_test, [&] { s.belts.Lay(0, kg); });
  s.sim.Schedule(Seconds(5), s.ev_test, [&] { s.belts.Stop(b1); });
  s.sim.Schedule(Seconds(35), s.ev_test, [&] { s.belts.Restart(b1); });
  s.sim.Schedule(Seconds(152), s.ev_test, [&] { s.belts.Stop(b2); });
  s.sim.Schedule(Seconds(162), s.ev_test, [&] { s.belts.Restart(b2); });
  s.sim.RunUntil(Seconds(155));
  EXPECT_FALSE(s.belts.running(b2));
  EXPECT_GT(Sum(s.Balance().belt_2_kg), 0.0);  // part of the burden still on belt 2
  s.sim.RunUntil(Seconds(300));
  const CycleRecord& r = s.book.at(0);
  const CycleRecord& p = plain.book.at(0);
  EXPECT_NEAR(*r.pile_head_s - *p.pile_head_s, 30.0, 2e-6);
  EXPECT_NEAR(*r.pile_tail_s - *p.pile_tail_s, 40.0, 2e-6);
  const PerClass delivered = s.vezin_feed.Delivered(s.sim.now());
  for (std::size_t j = 0; j < kg.size(); ++j) EXPECT_NEAR(delivered[j], kg[j], 1e-12 * Sum(kg));
  std::vector<std::string> rules;
  for (const auto& a : s.book.alarms()) rules.push_back(a.rule);
  EXPECT_EQ(rules,
            (std::vector<std::string>{"belt_stop", "belt_restart", "belt_stop", "belt_restart"}));
  EXPECT_THROW(s.belts.Index("conveyor_x"), std::invalid_argument);
}

TEST(Belts, NothingLaidIsNoBurden) {
  // Both feeders off: an empty increment puts nothing on the belt and ends the cycle's
  // burden at once.
  Station s{Plain()};
  s.sim.Schedule(Seconds(0), s.ev_test, [&] { s.belts.Lay(0, PerClass(s.classes(), 0.0)); });
  s.sim.RunUntil(Seconds(200));
  EXPECT_TRUE(s.tails.empty());
  EXPECT_FALSE(s.book.at(0).pile_head_s.has_value());
}

}  // namespace
}  // namespace sampleline::plant
