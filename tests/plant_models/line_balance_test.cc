#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"

namespace sampleline::plant {
namespace {

// Checks the mass balance after every kernel event (docs/architecture.md: per class, at every
// event). The residual must be round-off: each transfer debits and credits the same
// number and each flow is piecewise constant on whole microseconds.
class BalanceProbe : public LineProbe {
 public:
  void OnEvent(const kernel::EventRecord& event, const SamplingLine& line) override {
    const MassBalance b = line.Balance();
    const double residual = b.MaxRelativeResidual();
    worst = std::max(worst, residual);
    ++events;
    if (residual > 1e-9 && failures++ < 5) {
      ADD_FAILURE() << "balance residual " << residual << " after " << *event.name << " at "
                    << kernel::ToString(event.time);
    }
    // No holding may go negative (beyond round-off of the fed mass).
    const double scale = std::max(1.0, Sum(b.fed_kg)) * 1e-12;
    for (const PerClass* p : {&b.mill_feed_kg, &b.primary_cutter_kg, &b.belt_1_kg, &b.belt_2_kg,
                              &b.in_flight_kg, &b.sample_kg, &b.reject_kg}) {
      for (double v : *p) {
        if (v < -scale && failures++ < 5) {
          ADD_FAILURE() << "negative holding " << v << " after " << *event.name;
        }
      }
    }
    on_belts_seen |= Sum(b.belt_1_kg) > 0.0;
    on_belt_2_seen |= Sum(b.belt_2_kg) > 0.0;
    in_flight_seen |= Sum(b.in_flight_kg) > 0.0;
  }
  double worst = 0.0;
  long events = 0;
  int failures = 0;
  bool on_belts_seen = false, on_belt_2_seen = false, in_flight_seen = false;
};

bool HasAlarm(const LineResults& r, const std::string& rule) {
  return std::any_of(r.alarms.begin(), r.alarms.end(),
                     [&](const AlarmEvent& a) { return a.rule == rule; });
}

TEST(MassBalance, ClosesAtEveryEventOverManyCyclesWithVaryingFeedAndFaults) {
  LineConfig config;
  config.cycles = 10;  // cuts at 10 + 600 k s
  config.state_sample_period_s = 0.0;
  config.feed.rate_fluctuation = 0.25;
  config.feed.rate_fluctuation_period_s = 300.0;
  config.feed.composition_drift = 0.08;
  config.feed.composition_drift_period_s = 2000.0;
  config.collector.capacity_kg = 1.5;  // about 6.5 cycles of sample: it overflows
  // A smaller segregation grid keeps the run short; the physics is the same.
  config.belts.segregation.grid_cells = 20;
  config.belts.segregation.grid_layers = 5;
  using K = FaultConfig::Kind;
  config.faults = {
      {K::kFeederTrip, 1700.0, 200.0, "feeder_1", 1},    // over cut 3 (1810 s)
      {K::kBeltStop, 2450.0, 60.0, "sample_belt_2", 1},  // burden 4 in transport
      {K::kBeltStop, 3012.0, 30.0, "sample_belt_1", 1},  // burden 5 laid on a still belt
      {K::kSensorMiss, 3500.0, 0.0, "", 2},              // cycle 5's park flag, twice
      {K::kPrimaryStall, 4200.0, 1.5, "", 1},            // cut 7 (4210 s)
      {K::kBeltStop, 4938.0, 20.0, "sample_belt_2", 1},  // burden 8 while discharging
  };
  GeometricPassModel model;
  BalanceProbe probe;
  const LineResults r = RunLineWithProbe(config, model, probe);
  EXPECT_EQ(probe.failures, 0);
  EXPECT_LT(probe.worst, 1e-9);
  std::ostringstream worst;
  worst << probe.worst;
  RecordProperty("worst_relative_residual", worst.str());
  RecordProperty("events_checked", std::to_string(probe.events));
  EXPECT_GT(probe.events, 10000);  // it did look at every event of 10 cycles
  EXPECT_TRUE(probe.on_belts_seen && probe.on_belt_2_seen && probe.in_flight_seen);
  for (const char* rule : {"feeder_trip", "feeder_restart", "belt_stop", "belt_restart",
                           "sensor_missed_flag", "primary_stall", "collector_overflow"}) {
    EXPECT_TRUE(HasAlarm(r, rule)) << rule;
  }
  // Every cycle completed, and each lot went exactly to sample and reject.
  ASSERT_EQ(r.cycles.size(), 10u);
  for (const auto& c : r.cycles) {
    EXPECT_TRUE(c.complete && !c.cut_short) << c.cycle;
    for (std::size_t j = 0; j < c.lot_kg.size(); ++j) {
      EXPECT_NEAR(c.sample_kg[j] + c.reject_kg[j], c.lot_kg[j], 1e-12 * Sum(c.lot_kg));
    }
  }
  // The collector holds exactly its capacity; the rest went to the rejects.
  EXPECT_NEAR(Sum(r.balance.sample_kg), 1.5, 1e-12);
  EXPECT_LT(r.balance.MaxRelativeResidual(), 1e-9);
}

}  // namespace
}  // namespace sampleline::plant
