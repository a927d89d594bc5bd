#include "dem/pass_ledger.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/dem/pass_fixtures.h"

// The pass ledger alone (pass_ledger.h), without a world: the test is the engine, and says
// by hand where each sphere of the ledger's stream went.

namespace sampleline::dem {
namespace {

using testing::MakePass;
using testing::PassSpec;

// An engine's split of the pass's spheres, class by class: half to the sample, one resting
// and one in flight (where there are four or more), the rest to the reject.
void SplitByHand(PassBooks* books) {
  for (std::size_t c = 0; c < books->sample.size(); ++c) {
    const std::int64_t fed = books->stream.count[c] + books->held_before[c];
    const std::int64_t kept = fed >= 4 ? 1 : 0;
    books->sample[c] = fed / 2;
    books->resting[c] = kept;
    books->flying[c] = kept;
    // What was in flight before is reject already (the ledger put it there): the reject
    // takes it and the rest.
    books->reject[c] = fed - books->sample[c] - 2 * kept;
  }
}

std::string ErrorOf(const auto& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(PassLedgerTest, MassesAreCountsOfSpheresAndTheRemainderFlies) {
  PassLedger ledger("dem");
  const plant::CutterPassRequest request = MakePass({});
  PassBooks books = ledger.Open(request, DemConfig{});
  const std::size_t n = request.material.classes.size();
  ASSERT_EQ(books.sample.size(), n);
  // The fixture's 0.21 kg/s over the window: hundreds of spheres (pass_fixtures.h).
  ASSERT_GT(books.stream.particles.size(), 100u);
  EXPECT_EQ(books.what, "dem pass (vezin cycle 1 pass 1)");
  SplitByHand(&books);
  const plant::CutterPassResult r = ledger.Close(books);
  EXPECT_EQ(r.model, "dem");
  // The vezin's stream is simulated whole (DemConfig::vezin_slice_depth_m 0): one simulated
  // sphere is one plant sphere of its class.
  const plant::PerClass m = plant::ClassParticleMasses(request.material);
  for (std::size_t c = 0; c < n; ++c) {
    EXPECT_EQ(r.sample_count[c], books.sample[c]);
    EXPECT_EQ(r.sample_kg[c], static_cast<double>(books.sample[c]) * m[c]);
    EXPECT_EQ(r.reject_kg[c], static_cast<double>(books.reject[c]) * m[c]);
    EXPECT_EQ(r.resting_kg[c], static_cast<double>(books.resting[c]) * m[c]);
    // In flight: the flying spheres and the stream's part-sphere remainder.
    EXPECT_EQ(r.in_flight_kg[c],
              static_cast<double>(books.flying[c]) * m[c] + books.stream.remainder_kg[c]);
  }
}

TEST(PassLedgerTest, WhatWasInFlightIsRejectAndWhatRestedIsHeld) {
  PassLedger ledger("dem");
  PassSpec spec;
  PassBooks first = ledger.Open(MakePass(spec), DemConfig{});
  SplitByHand(&first);
  ledger.Close(first);
  spec.increment = 1;
  spec.seed = 2;
  PassBooks second = ledger.Open(MakePass(spec), DemConfig{});
  for (std::size_t c = 0; c < second.sample.size(); ++c) {
    EXPECT_EQ(second.reject[c], first.flying[c]) << c;
    EXPECT_EQ(second.resting_before[c], first.resting[c]) << c;
    EXPECT_EQ(second.held_before[c], first.resting[c] + first.flying[c]) << c;
    EXPECT_EQ(second.remainder_before[c], first.stream.remainder_kg[c]) << c;
  }
  // Stream ids go on from the first pass's (the particles are in crossing order).
  std::int64_t first_id = second.stream.particles.front().id;
  for (const StreamParticle& p : second.stream.particles) first_id = std::min(first_id, p.id);
  EXPECT_EQ(first_id, static_cast<std::int64_t>(first.stream.particles.size()));
  // An empty stream: what rested still rests, and the books close.
  spec.increment = 2;
  spec.flow_kg_per_s = 0.0;
  PassBooks empty = ledger.Open(MakePass(spec), DemConfig{});
  ASSERT_TRUE(empty.stream.particles.empty());
  empty.KeepResting();
  EXPECT_EQ(empty.resting, empty.resting_before);
  EXPECT_NO_THROW(ledger.Close(empty));
}

TEST(PassLedgerTest, ASphereLostOrMadeOrMassFromNowhereFailsLoudly) {
  PassLedger ledger("liggghts");
  const plant::CutterPassRequest request = MakePass({});
  PassBooks books = ledger.Open(request, DemConfig{});
  SplitByHand(&books);
  PassBooks lost = books;
  --lost.sample[0];
  EXPECT_NE(ErrorOf([&] { ledger.Close(lost); }).find("particles not conserved for class 0"),
            std::string::npos);
  PassBooks made = books;
  ++made.reject[2];
  EXPECT_NE(ErrorOf([&] { ledger.Close(made); }).find("particles not conserved for class 2"),
            std::string::npos);
  PassBooks heavier = books;
  heavier.remainder_before[1] += 1.0;  // a kilogram no sphere carries
  EXPECT_NE(ErrorOf([&] { ledger.Close(heavier); }).find("mass not conserved for class 1"),
            std::string::npos);
  PassBooks short_counts = books;
  short_counts.flying.pop_back();
  EXPECT_THROW(ledger.Close(short_counts), std::logic_error);
  // Each error names the engine and the pass.
  EXPECT_NE(ErrorOf([&] { ledger.Close(lost); }).find("liggghts pass (vezin cycle 1 pass 1)"),
            std::string::npos);
}

TEST(PassLedgerTest, AChangeOfTheClassCountIsRefusedInPassesAndAtTheCycleEnd) {
  PassLedger ledger("liggghts");
  PassSpec spec;
  PassBooks books = ledger.Open(MakePass(spec), DemConfig{});
  SplitByHand(&books);
  ledger.Close(books);
  const std::size_t n = spec.material.classes.size();
  PassSpec fewer = spec;
  fewer.increment = 1;
  fewer.material.classes.pop_back();
  // 5 classes (MaterialConfig's default), then 4.
  EXPECT_NE(ErrorOf([&] {
              ledger.Open(MakePass(fewer), DemConfig{});
            }).find("the number of size classes changed between passes (5, now 4)"),
            std::string::npos);
  EXPECT_THROW(ledger.EndCycle(plant::CutterKind::kVezinRotary, n - 1), std::invalid_argument);
  // Each cutter has its own books: the primary cutter may see other classes.
  fewer.kind = plant::CutterKind::kPrimaryLinear;
  EXPECT_NO_THROW(ledger.Open(MakePass(fewer), DemConfig{}));
}

TEST(PassLedgerTest, AChangeOfTheSphereMassesIsRefused) {
  PassLedger ledger("dem");
  PassSpec spec;
  ledger.Open(MakePass(spec), DemConfig{});
  spec.material.particle_density_kg_per_m3 *= 2.0;
  EXPECT_NE(ErrorOf([&] {
              ledger.Open(MakePass(spec), DemConfig{});
            }).find("the particle masses or the simulated slice changed"),
            std::string::npos);
}

TEST(PassLedgerTest, ASliceOfTheStreamWeighsItsMultiplicity) {
  PassLedger ledger("dem");
  PassSpec spec;
  spec.kind = plant::CutterKind::kPrimaryLinear;
  PassBooks books = ledger.Open(MakePass(spec), DemConfig{});
  SplitByHand(&books);
  const plant::CutterPassResult r = ledger.Close(books);
  // The fixture's 40 mm deep stream over the primary's 20 mm slice
  // (DemConfig::primary_slice_depth_m): each simulated sphere stands for 2.
  const plant::PerClass m = plant::ClassParticleMasses(spec.material);
  for (std::size_t c = 0; c < m.size(); ++c) {
    EXPECT_EQ(r.sample_kg[c], static_cast<double>(books.sample[c]) * (m[c] * 2.0)) << c;
  }
}

TEST(PassLedgerTest, EndCycleDrainsWhatFliesAndCarriesWhatRestsAndTheRemainder) {
  PassLedger ledger("dem");
  PassSpec spec;
  PassBooks books = ledger.Open(MakePass(spec), DemConfig{});
  SplitByHand(&books);
  const plant::CutterPassResult r = ledger.Close(books);
  const std::size_t n = spec.material.classes.size();
  const plant::CycleEndResult end = ledger.EndCycle(plant::CutterKind::kVezinRotary, n);
  const plant::PerClass m = plant::ClassParticleMasses(spec.material);
  for (std::size_t c = 0; c < n; ++c) {
    EXPECT_EQ(end.sample_kg[c], 0.0);
    EXPECT_EQ(end.reject_kg[c], static_cast<double>(books.flying[c]) * m[c]);
    // The held mass the pass reported, carried or drained, to round-off (1e-15 kg: sums of
    // a few grams).
    EXPECT_NEAR(end.reject_kg[c] + end.carried_kg[c], r.resting_kg[c] + r.in_flight_kg[c], 1e-15);
  }
  // Nothing more to drain; the next pass holds only what rests.
  const plant::CycleEndResult again = ledger.EndCycle(plant::CutterKind::kVezinRotary, n);
  EXPECT_EQ(again.carried_kg, end.carried_kg);
  spec.increment = 1;
  const PassBooks next = ledger.Open(MakePass(spec), DemConfig{});
  EXPECT_EQ(next.held_before, books.resting);
  // A cutter without passes holds nothing.
  const plant::CycleEndResult none = ledger.EndCycle(plant::CutterKind::kPrimaryLinear, 3);
  EXPECT_EQ(none.carried_kg, plant::PerClass(3, 0.0));
}

TEST(PassLedgerTest, RejectsInconsistentRequests) {
  PassLedger ledger("dem");
  plant::CutterPassRequest r = MakePass({});
  r.window_end_s = r.window_start_s;
  EXPECT_NE(ErrorOf([&] {
              ledger.Open(r, DemConfig{});
            }).find("dem pass (vezin cycle 1 pass 1): window must end after it starts"),
            std::string::npos);
  r = MakePass({});
  r.material.classes.clear();
  EXPECT_THROW(ledger.Open(r, DemConfig{}), std::invalid_argument);
  r = MakePass({});
  r.stream.drop_height_m = -0.1;
  EXPECT_THROW(ledger.Open(r, DemConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::dem
