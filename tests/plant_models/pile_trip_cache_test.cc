// The burdens' trips reused (plant_models/pile/pile_trip_cache.h, issue 27 item 9): a field
// whose every input is the same as an earlier one's is answered from the cache, bit for bit
// what computing it gives; one whose inputs differ in any bit (a laid mass, a duration, a
// stretch, a model parameter) is computed; past its bound the cache keeps nothing more and
// every answer is still computed right. A small grid keeps each trip cheap.

#include "plant_models/pile/pile_trip_cache.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "plant_models/pile/pile.h"

namespace {

using sampleline::plant::LineConfig;
using sampleline::plant::PerClass;
using sampleline::plant::PileCells;
using sampleline::plant::PileField;
using sampleline::plant::PileTripCache;

LineConfig SmallGrid() {
  LineConfig c;
  c.belts.segregation.grid_cells = 8;
  c.belts.segregation.grid_layers = 4;
  return c;
}

// A trip as the belts make it: laid (with its heap), belt 1, the transfer, belt 2.
struct Trip {
  std::vector<PerClass> columns;
  double heap_s = 3.5, belt_1_s = 13.0, stretch = 10.0 / 3.0, belt_2_s = 100.0;
};

Trip PlantLikeTrip(int columns, std::size_t classes) {
  Trip t;
  for (int i = 0; i < columns; ++i) {
    PerClass column;
    for (std::size_t c = 0; c < classes; ++c) column.push_back(0.01 * (1 + i) * (1 + c));
    t.columns.push_back(column);
  }
  return t;
}

// What the belts read of the trip: the landing advance, the field and its length.
struct Read {
  double advance_m = 0.0, length_m = 0.0;
  PileCells cells;
};

Read RunTrip(const LineConfig& config, const Trip& t, PileTripCache* trips) {
  PileField field(config, /*segregate=*/true, trips);
  field.Lay(0.32, 0.30, t.columns, t.heap_s);
  field.Evolve(t.belt_1_s, 0.8);
  Read r;
  r.advance_m = field.Transfer(t.stretch, 0.5);
  field.Evolve(t.belt_2_s, 0.8);
  r.cells = field.Cells();
  r.length_m = field.Length();
  return r;
}

// Bit for bit: every double's bytes (NaN-safe, unlike ==).
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
void ExpectSameBits(const Read& a, const Read& b) {
  EXPECT_TRUE(SameBits(a.advance_m, b.advance_m));
  EXPECT_TRUE(SameBits(a.length_m, b.length_m));
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    ASSERT_EQ(a.cells[i].size(), b.cells[i].size());
    for (std::size_t k = 0; k < a.cells[i].size(); ++k) {
      ASSERT_EQ(a.cells[i][k].size(), b.cells[i][k].size());
      for (std::size_t c = 0; c < a.cells[i][k].size(); ++c)
        EXPECT_TRUE(SameBits(a.cells[i][k][c], b.cells[i][k][c])) << i << " " << k << " " << c;
    }
  }
}

TEST(PileTripCache, TheSameTripAgainIsAnsweredBitForBitWithoutComputing) {
  const LineConfig config = SmallGrid();
  const Trip trip = PlantLikeTrip(8, config.material.classes.size());
  const Read computed = RunTrip(config, trip, nullptr);
  PileTripCache cache;
  const Read first = RunTrip(config, trip, &cache);
  // Two questions a trip (the landing advance at the transfer, the field at the discharge),
  // both asked of an empty cache.
  EXPECT_EQ(cache.stats().misses, 2u);
  EXPECT_EQ(cache.stats().hits, 0u);
  EXPECT_EQ(cache.stats().entries, 2u);
  const Read again = RunTrip(config, trip, &cache);
  EXPECT_EQ(cache.stats().hits, 2u);    // both answered
  EXPECT_EQ(cache.stats().misses, 2u);  // nothing more computed
  ExpectSameBits(first, computed);
  ExpectSameBits(again, computed);
  // The field did move: a trip that changed nothing would make the comparison empty.
  EXPECT_NE(computed.cells[0][0][0], trip.columns[0][0] / 4.0);
}

TEST(PileTripCache, AnInputOneBitOffIsComputedAfresh) {
  const LineConfig config = SmallGrid();
  const Trip base = PlantLikeTrip(8, config.material.classes.size());
  std::vector<std::function<void(Trip&, LineConfig&)>> changes = {
      [](Trip& t, LineConfig&) { t.columns[3][2] = std::nextafter(t.columns[3][2], 1.0); },
      [](Trip& t, LineConfig&) { t.heap_s = std::nextafter(t.heap_s, 10.0); },
      [](Trip& t, LineConfig&) { t.belt_1_s = std::nextafter(t.belt_1_s, 100.0); },
      [](Trip& t, LineConfig&) { t.stretch = std::nextafter(t.stretch, 10.0); },
      [](Trip& t, LineConfig&) { t.belt_2_s = std::nextafter(t.belt_2_s, 1000.0); },
      [](Trip&, LineConfig& c) { c.belts.segregation.diffusion_scale = 0.05; },
      [](Trip&, LineConfig& c) { c.material.repose_angle_rad += 1e-12; },
  };
  for (std::size_t n = 0; n < changes.size(); ++n) {
    PileTripCache cache;
    RunTrip(config, base, &cache);
    Trip trip = base;
    LineConfig changed = config;
    changes[n](trip, changed);
    const Read reused = RunTrip(changed, trip, &cache);
    // The field is never found: it is the changed inputs' (the landing advance may be, when
    // the change comes after the transfer).
    EXPECT_EQ(cache.stats().entries, n == 4 ? 3u : 4u) << "change " << n;
    ExpectSameBits(reused, RunTrip(changed, trip, nullptr));
  }
}

TEST(PileTripCache, PastItsBoundItKeepsNothingMoreAndStillAnswersRight) {
  const LineConfig config = SmallGrid();
  const Trip trip = PlantLikeTrip(8, config.material.classes.size());
  // Room for the landing advance's entry (its key and the overhead) but not the field's
  // 8 x 4 x 5 doubles.
  PileTripCache cache(3000);
  RunTrip(config, trip, &cache);
  EXPECT_EQ(cache.stats().entries, 1u);
  EXPECT_EQ(cache.stats().refused, 1u);
  EXPECT_LE(cache.stats().bytes, cache.max_bytes());
  const Read again = RunTrip(config, trip, &cache);
  EXPECT_EQ(cache.stats().hits, 1u);  // the landing advance; the field computed again
  ExpectSameBits(again, RunTrip(config, trip, nullptr));
}

TEST(PileTripCache, AnObservedFieldReadsItsColumnsOnTheWay) {
  // An observed line reads a burden's columns at every stage (its profile events): the
  // lazy field runs its noted operations for them, and its answers stay the computed ones.
  const LineConfig config = SmallGrid();
  const Trip trip = PlantLikeTrip(8, config.material.classes.size());
  PileTripCache cache;
  PileField field(config, true, &cache);
  PileField plain(config, true, nullptr);
  for (PileField* f : {&field, &plain}) f->Lay(0.32, 0.30, trip.columns, trip.heap_s);
  EXPECT_EQ(field.Columns(), plain.Columns());
  for (PileField* f : {&field, &plain}) f->Evolve(trip.belt_1_s, 0.8);
  EXPECT_TRUE(SameBits(field.Transfer(trip.stretch, 0.5), plain.Transfer(trip.stretch, 0.5)));
  EXPECT_EQ(field.Columns(), plain.Columns());
  EXPECT_EQ(field.Cells(), plain.Cells());
  EXPECT_TRUE(SameBits(field.Length(), plain.Length()));
}

}  // namespace
