// The pile profiles between the line's own (messaging/pile_tracker.h): a burden moves
// with its belt, leaves over the head pulley at belt speed, and an empty belt is said to
// be empty (issue 15 item 5: both belts showed 2.25 kg for the rest of the run).

#include "messaging/pile_tracker.h"

#include <gtest/gtest.h>

#include <numeric>

namespace sampleline::messaging {
namespace {

double Total(const plant::PileProfileEvent& p) {
  double kg = 0.0;
  for (const plant::PerClass& cell : p.cells_kg) kg = std::accumulate(cell.begin(), cell.end(), kg);
  return kg;
}

// 10 cells of 0.1 m, 0.2 kg each (0.1 + 0.1 kg in two classes): 2 kg over 1 m.
plant::PileProfileEvent Burden(const std::string& belt, double first_cell_m, double t_s) {
  plant::PileProfileEvent p;
  p.time = kernel::SimTime::FromSecondsRounded(t_s);
  p.belt = belt;
  p.cell_length_m = 0.1;
  p.first_cell_m = first_cell_m;
  p.cells_kg.assign(10, plant::PerClass{0.1, 0.1});
  return p;
}

plant::StationStateEvent Belt(const std::string& belt, double travel_m, double t_s) {
  plant::StationStateEvent s;
  s.time = kernel::SimTime::FromSecondsRounded(t_s);
  s.station = belt;
  s.position = travel_m;
  s.speed = 0.1;
  s.mode = plant::StationMode::kRunning;
  return s;
}

TEST(PileTracker, MovedShiftsAndCutsAtTheHeadPulley) {
  const plant::PileProfileEvent p = Burden("b", 0.0, 0.0);
  // Shifted 0.25 m on a 1.0 m belt: the front 0.25 m is over the head. Cells start at
  // 0.25, 0.35, ..., 0.95: 8 cells, the last (0.95..1.05) half on the belt.
  const plant::PileProfileEvent moved = PileTracker::Moved(p, 0.25, 1.0);
  EXPECT_DOUBLE_EQ(moved.first_cell_m, 0.25);
  ASSERT_EQ(moved.cells_kg.size(), 8u);
  EXPECT_NEAR(moved.cells_kg.back()[0], 0.05, 1e-12);  // half of 0.1 kg (0.05 m of 0.1 m)
  // Left on the belt: the 0.75 m still on it at 2 kg/m = 1.5 kg.
  EXPECT_NEAR(Total(moved), 1.5, 1e-12);
  EXPECT_TRUE(PileTracker::Moved(p, 1.0, 1.0).cells_kg.empty());
}

TEST(PileTracker, BurdenMovesWithTheBeltAndTheBeltEmpties) {
  PileTracker tracker({{"belt_1", 1.0}, {"belt_2", 10.0}});
  ASSERT_FALSE(tracker.OnStationState(Belt("belt_1", 5.0, 0.0)));
  // Laid at t = 0 with its tail at 0 (front at 1.0 m, the head): published as it is.
  const auto laid = tracker.OnProfile(Burden("belt_1", 0.0, 0.0));
  ASSERT_EQ(laid.size(), 1u);
  // A sample 0.005 m later: under the 1 % step (0.01 m), nothing new.
  EXPECT_FALSE(tracker.OnStationState(Belt("belt_1", 5.005, 0.05)));
  // 0.5 m later: half the burden has gone over the head.
  const auto half = tracker.OnStationState(Belt("belt_1", 5.5, 5.0));
  ASSERT_TRUE(half);
  EXPECT_NEAR(Total(*half), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(half->first_cell_m, 0.5);
  // Another belt's sample changes nothing here.
  EXPECT_FALSE(tracker.OnStationState(Belt("other", 1.0, 5.0)));
  // It lands on belt 2: belt 1 is empty first, then belt 2's profile.
  const auto landed = tracker.OnProfile(Burden("belt_2", 0.0, 6.0));
  ASSERT_EQ(landed.size(), 2u);
  EXPECT_EQ(landed[0].belt, "belt_1");
  EXPECT_TRUE(landed[0].cells_kg.empty());
  EXPECT_EQ(landed[1].belt, "belt_2");
  // Belt 1 stays quiet now.
  EXPECT_FALSE(tracker.OnStationState(Belt("belt_1", 6.0, 10.0)));
  // Belt 2 carries it to its head (10 m) and past: at 9.5 m travel the tail is at 9.5 m,
  // half of it on the belt; at 10 m it is gone: an empty profile, once.
  ASSERT_TRUE(tracker.OnStationState(Belt("belt_2", 0.0, 6.0)) == std::nullopt);
  const auto discharging = tracker.OnStationState(Belt("belt_2", 9.5, 101.0));
  ASSERT_TRUE(discharging);
  EXPECT_NEAR(Total(*discharging), 1.0, 1e-12);
  const auto empty = tracker.OnStationState(Belt("belt_2", 10.0, 106.0));
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->cells_kg.empty());
  EXPECT_FALSE(tracker.OnStationState(Belt("belt_2", 10.5, 111.0)));
}

TEST(PileTracker, StoppedBeltKeepsItsBurden) {
  PileTracker tracker({{"belt_1", 1.0}});
  tracker.OnStationState(Belt("belt_1", 2.0, 0.0));
  tracker.OnProfile(Burden("belt_1", 0.0, 0.0));
  plant::StationStateEvent stopped = Belt("belt_1", 2.0, 30.0);
  stopped.mode = plant::StationMode::kFault;  // belt_stop: travel stands still
  EXPECT_FALSE(tracker.OnStationState(stopped));
}

TEST(PileTracker, UnlistedBeltsPassThrough) {
  PileTracker tracker({});
  const auto out = tracker.OnProfile(Burden("belt_1", 0.0, 0.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(tracker.OnStationState(Belt("belt_1", 1.0, 1.0)));
}

}  // namespace
}  // namespace sampleline::messaging
