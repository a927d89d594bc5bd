#pragma once

// Sample belts 1 and 2 with the transfer point between them (the study's stations 3 and 4;
// docs/plant_model.md, "Stations"): a burden is laid on belt 1, travels to its head, falls through
// the transfer (stretched by the speed ratio) onto belt 2, travels to its head and discharges into
// the vezin feed column by column, front first, each column at a constant flow over whole
// microseconds. A belt may stop and restart (belt-stop fault): burdens on it stand, a discharge
// pauses. The size field of each burden (pile.h) segregates while it moves when enabled.

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kernel/simulator.h"
#include "plant_models/config.h"
#include "plant_models/mass_balance.h"
#include "plant_models/pile/pile.h"
#include "plant_models/stations/vezin_feed.h"

namespace sampleline::plant {

class CycleBook;

class Belts {
 public:
  /// Called when a burden's last column has left belt 2 (its tail is in the vezin feed).
  using TailPort = std::function<void(int cycle)>;

  /// Registers the belts' events. Discharges into `feed`.
  /// @throws std::logic_error on a configuration the schema should have refused.
  Belts(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book, VezinFeed& feed);
  Belts(const Belts&) = delete;
  Belts& operator=(const Belts&) = delete;

  void ConnectTail(TailPort port) { tail_ = std::move(port); }
  /// The burdens laid from now on reuse trips of `trips` (pile_trip_cache.h; null: none).
  void set_trip_cache(PileTripCache* trips) { trips_ = trips; }
  /// Belt 1 or 2 by its configured name. @throws std::invalid_argument if neither.
  int Index(const std::string& name) const;

  /// Starts the belts' travel records at the simulator's current time.
  void Start();
  /// The primary increment of `cycle` laid on belt 1 now (nothing to lay: cycle done).
  void Lay(int cycle, const PerClass& kg);
  /// Belt-stop fault on belt 1 or 2, and its end.
  void Stop(int belt);
  void Restart(int belt);

  bool running(int belt) const { return state(belt).running; }
  /// Belts 1 and 2 and the transfer (in flight) at the current time.
  void AddTo(MassBalance& balance) const;
  /// OnStationState for both belts.
  void PublishStates() const;

 private:
  struct BeltState {
    bool running = true;
    double travel_m = 0.0;  // surface travel up to `since`
    kernel::SimTime since;
  };
  const BeltConfig& Belt(int belt) const;
  BeltState& state(int belt) { return belts_.at(static_cast<std::size_t>(belt - 1)); }
  const BeltState& state(int belt) const { return belts_.at(static_cast<std::size_t>(belt - 1)); }
  double Speed(int belt) const;

  void UpdatePosition(Pile& pile);
  void ScheduleArrival(Pile& pile);
  void OnBelt1Arrival(int pile_id);
  void OnLanding(int pile_id);
  void OnBelt2Arrival(int pile_id);
  void SetDischargeColumns(Pile& pile) const;
  void StartNextColumn(Pile& pile);
  void OpenColumnSegment(Pile& pile);
  void OnColumnEnd(int pile_id);
  void RecordFeedFlow(Pile& pile, double total_kg_per_s);
  void RecordHead(const Pile& pile);
  void PublishProfile(const Pile& pile) const;

  const LineConfig& config_;
  kernel::Simulator& sim_;
  CycleBook& book_;
  VezinFeed& feed_;
  TailPort tail_;
  PileTripCache* trips_ = nullptr;
  std::size_t classes_ = 0;
  bool segregate_ = false;
  double belt_shear_rate_per_s_ = 0.0;    // shear rate in a burden riding a belt (1/s)
  std::vector<double> particle_mass_kg_;  // one particle of each class (kg)
  kernel::EventTypeId ev_belt1_arrival_{}, ev_landing_{}, ev_belt2_arrival_{}, ev_column_end_{};
  std::array<BeltState, 2> belts_;
  std::map<int, std::unique_ptr<Pile>> piles_;
  int next_pile_id_ = 0;
};

}  // namespace sampleline::plant
