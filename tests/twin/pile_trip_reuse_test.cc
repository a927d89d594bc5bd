// A window's settings share the burdens' trips (issue 27 item 9; plant_models/pile/
// pile_trip_cache.h, twin/window.h): a setting of the vezin finds every trip an earlier
// setting computed and writes the results.json a run without the cache writes (but for wall
// times and the version, as scripts/compare_results.py compares), while a setting of belt 1's
// speed, upstream of the trips, finds none, nor does a vezin started while the primary cuts.
// Two cycles a run; the feed fluctuates over a period that is no divisor of the 600 s cut
// interval, so no two cycles' increments are the same and a run finds nothing of its own
// earlier cycles.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "scenarios/scenario.h"
#include "tests/twin/cli_util.h"
#include "twin/results_json.h"
#include "twin/twin.h"

namespace sampleline::twin {
namespace {

namespace fs = std::filesystem;

constexpr int kCycles = 2;

scenarios::Scenario Fluctuating() {
  scenarios::Scenario sc = scenarios::LoadScenario("scenarios/cds_original.yaml");
  sc.pass_model = "geometric";
  scenarios::SetParameter(sc, "feed.rate_fluctuation_pct", 15, "test");
  scenarios::SetParameter(sc, "feed.rate_fluctuation_period_s", 250, "test");
  return sc;
}

// The run's results.json as compare_results.py reads it: without wall times and version.
nlohmann::json Results(const scenarios::Scenario& sc, plant::PileTripCache* trips,
                       const fs::path& file) {
  TwinOptions to;
  to.replicates = 1;
  to.cycles = kCycles;
  to.pile_trips = trips;
  WriteResultsJson(RunScenario(sc, to), file);
  std::ifstream in(file);
  nlohmann::json doc = nlohmann::json::parse(in);
  std::function<void(nlohmann::json&)> strip = [&strip](nlohmann::json& node) {
    if (node.is_object()) {
      for (const char* k : {"wall_s", "version", "wall_seconds"}) node.erase(k);
    }
    if (node.is_structured())
      for (auto& child : node) strip(child);
  };
  strip(doc);
  return doc;
}

TEST(PileTripReuse, AVezinSettingReusesEveryTripAndWritesTheSameResults) {
  const fs::path dir = testing::TempDir("pile_trip_reuse");
  plant::PileTripCache trips;
  scenarios::Scenario first = Fluctuating();
  scenarios::SetParameter(first, "vezin.delay_s", 120, "test");
  Results(first, &trips, dir / "first.json");
  // Two questions a cycle's trip (the landing advance, the field at the discharge), none
  // answered: the two cycles' increments differ.
  ASSERT_EQ(trips.stats().misses, 2u * kCycles);
  ASSERT_EQ(trips.stats().hits, 0u);

  scenarios::Scenario later = Fluctuating();
  scenarios::SetParameter(later, "vezin.delay_s", 100, "test");
  const nlohmann::json reused = Results(later, &trips, dir / "reused.json");
  EXPECT_EQ(trips.stats().hits, 2u * kCycles);    // every question answered
  EXPECT_EQ(trips.stats().misses, 2u * kCycles);  // none computed again
  const nlohmann::json computed = Results(later, nullptr, dir / "computed.json");
  EXPECT_TRUE(reused == computed) << nlohmann::json::diff(computed, reused).dump(1);
  // The settings did differ downstream: the comparison is not of two equal runs.
  EXPECT_FALSE(reused == Results(first, nullptr, dir / "first_computed.json"));
}

TEST(PileTripReuse, ABeltSpeedSettingFindsNoTrip) {
  const fs::path dir = testing::TempDir("pile_trip_belt");
  plant::PileTripCache trips;
  Results(Fluctuating(), &trips, dir / "first.json");
  scenarios::Scenario slower = Fluctuating();
  scenarios::SetParameter(slower, "belts.belt_1.speed_cm_per_s", 2.5, "test");
  const nlohmann::json reused = Results(slower, &trips, dir / "slower.json");
  EXPECT_EQ(trips.stats().hits, 0u);
  EXPECT_EQ(trips.stats().misses, 4u * kCycles);  // both runs' trips computed
  EXPECT_TRUE(reused == Results(slower, nullptr, dir / "computed.json"));
}

// The one coupling of the vezin to the belts (docs/window.md): the kernel stops every active
// subsystem at every event, so a vezin started while the primary cutter is still in the
// stream (from the cut command to 1.372 s, config.h's derivation) stops the primary's CVODE
// at the rotor's events and moves the increment's mass in its last bits. Its trips then
// have other keys: none is found, and the results are still those of a run without the
// cache.
TEST(PileTripReuse, AVezinStartedWhileThePrimaryCutsFindsNoTrip) {
  const fs::path dir = testing::TempDir("pile_trip_early");
  plant::PileTripCache trips;
  Results(Fluctuating(), &trips, dir / "first.json");
  scenarios::Scenario early = Fluctuating();
  scenarios::SetParameter(early, "vezin.delay_s", 0.5, "test");
  const nlohmann::json reused = Results(early, &trips, dir / "early.json");
  EXPECT_EQ(trips.stats().hits, 0u);
  EXPECT_TRUE(reused == Results(early, nullptr, dir / "computed.json"));
}

}  // namespace
}  // namespace sampleline::twin
