// Replicates draw their own pile (issue 14 item 4): the whole line, with the geometric
// pass model, so the only randomness is the pile's (the feed is steady by default).

#include <gtest/gtest.h>

#include <cmath>

#include "plant_models/per_class.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"

namespace sampleline::plant {
namespace {

LineResults RunSeed(std::uint64_t seed, double overdispersion, int cycles = 2) {
  LineConfig config;
  config.seed = seed;
  config.cycles = cycles;
  config.state_sample_period_s = 0.0;
  config.belts.segregation.pile_overdispersion = overdispersion;
  GeometricPassModel model;
  return RunLine(config, model);
}

/// Every increment's fed mass, class by class, over the run's cycles.
std::vector<PerClass> Fed(const LineResults& r) {
  std::vector<PerClass> out;
  for (const CycleRecord& c : r.cycles) {
    for (const IncrementRecord& inc : c.increments) out.push_back(inc.event.fed_kg);
  }
  return out;
}

TEST(LineReplicatesTest, EachSeedDrawsItsOwnPileAndTheSameSeedTheSamePile) {
  const LineResults a = RunSeed(1, 1.0);
  const LineResults again = RunSeed(1, 1.0);
  const LineResults b = RunSeed(2, 1.0);
  // Deterministic per seed, bit for bit.
  EXPECT_EQ(Fed(a), Fed(again));
  // Another seed: the same lots (the primary cut is deterministic), other increments.
  ASSERT_EQ(a.cycles.size(), b.cycles.size());
  for (std::size_t k = 0; k < a.cycles.size(); ++k) {
    EXPECT_EQ(a.cycles[k].lot_kg, b.cycles[k].lot_kg);
  }
  const std::vector<PerClass> fa = Fed(a), fb = Fed(b);
  ASSERT_FALSE(fa.empty());
  int differ = 0;
  for (std::size_t i = 0; i < std::min(fa.size(), fb.size()); ++i) {
    for (std::size_t j = 0; j < fa[i].size(); ++j) differ += fa[i][j] != fb[i][j] ? 1 : 0;
  }
  EXPECT_GT(differ, 0);
  // Two cycles of one run draw two piles (each cycle its own stream): their increments
  // differ although their lots are equal (to the rounding of the cut times).
  for (std::size_t j = 0; j < a.cycles[0].lot_kg.size(); ++j) {
    EXPECT_NEAR(a.cycles[0].lot_kg[j], a.cycles[1].lot_kg[j], 1e-12);
  }
  EXPECT_NE(a.cycles[0].increments.at(0).event.fed_kg, a.cycles[1].increments.at(0).event.fed_kg);
  // Without the draw (0) every seed feeds the same increments: the pile is the only source.
  EXPECT_EQ(Fed(RunSeed(1, 0.0)), Fed(RunSeed(2, 0.0)));
}

TEST(LineReplicatesTest, TheDrawnPileKeepsEveryClassOfTheLotExactly) {
  for (double phi : {1.0, 4.0, 0.5}) {
    const LineResults r = RunSeed(3, phi);
    for (const CycleRecord& c : r.cycles) {
      ASSERT_TRUE(c.complete);
      for (std::size_t j = 0; j < c.lot_kg.size(); ++j) {
        // The lot is split exactly into sample and reject (as line_test checks for the
        // mean field): the drawn pile moved particles, it created or lost none.
        EXPECT_NEAR(c.sample_kg[j] + c.reject_kg[j], c.lot_kg[j], 1e-12 * Sum(c.lot_kg)) << phi;
      }
    }
    EXPECT_LT(r.balance.MaxRelativeResidual(), 1e-12) << phi;
  }
}

}  // namespace
}  // namespace sampleline::plant
