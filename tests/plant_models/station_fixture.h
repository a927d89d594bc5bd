#pragma once

// What every station test builds around its station (and nothing of the line): the
// configuration, a simulator, the vezin feed stream and the cycle book stations write to.

#include <cstddef>

#include "kernel/simulator.h"
#include "plant_models/config.h"
#include "plant_models/mass_balance.h"
#include "plant_models/stations/cycle_book.h"
#include "plant_models/stations/vezin_feed.h"

namespace sampleline::plant {

struct StationFixture {
  explicit StationFixture(const LineConfig& c)
      : config(c),
        sim(1),
        vezin_feed(static_cast<int>(c.material.classes.size())),
        book(config, sim, vezin_feed),
        ev_test(sim.RegisterEventType("test.action")) {}

  std::size_t classes() const { return config.material.classes.size(); }
  MassBalance EmptyBalance() const { return MassBalance::Empty(sim.now(), classes()); }
  /// `total_kg` in the feed's size proportions.
  PerClass InFeedProportions(double total_kg) const {
    PerClass kg;
    for (const auto& k : config.material.classes) kg.push_back(total_kg * k.mass_fraction);
    return kg;
  }

  LineConfig config;
  kernel::Simulator sim;
  VezinFeed vezin_feed;
  CycleBook book;
  kernel::EventTypeId ev_test{};  // for the test's own scheduled actions
};

}  // namespace sampleline::plant
