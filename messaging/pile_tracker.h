#pragma once

// Pile profiles between the line's own (issue 15 item 5). The line publishes a belt's
// profile when a burden is laid on it, reaches its head pulley, lands on the next belt
// and reaches that belt's head: a dashboard showed both belts loaded for the rest of the
// run. The belt surface carries the burden, so the profile moves with the belt's travel
// (station_state_t of the belt, every state period): this tracker shifts the last profile
// by the travel since, cuts off what has passed the head pulley (it has gone on to the
// next belt or into the vezin feed, at belt speed: the line discharges column by column as
// the belt moves), and says when a belt is empty.
//
// Derived from the observer callbacks the line already makes; a hook of the line's own
// (profile on every discharged column, or at the start of a transfer) would be exact
// where this assumes the burden keeps its shape between the line's profiles.

#include <optional>
#include <string>
#include <vector>

#include "plant_models/line_events.h"

namespace sampleline::messaging {

struct BeltGeometry {
  std::string name;       // as in the line's events, e.g. "sample_belt_1"
  double length_m = 0.0;  // from where the burden lands to the head pulley
};

class PileTracker {
 public:
  /// `belts` in the order the material flows (belt i feeds belt i + 1). Belts not listed
  /// are passed through unchanged.
  explicit PileTracker(std::vector<BeltGeometry> belts);

  /// A profile from the line. Returns what to publish: an empty profile of the belt
  /// upstream when this burden has left it (landed here), then `profile` itself.
  std::vector<plant::PileProfileEvent> OnProfile(const plant::PileProfileEvent& profile);
  /// A station sample. For a belt carrying a burden: the burden's profile moved with the
  /// belt, when it moved at least 1 % of the belt's length since the last one published
  /// (at most 100 profiles per belt length travelled), or an empty profile once it has
  /// all passed the head pulley.
  std::optional<plant::PileProfileEvent> OnStationState(const plant::StationStateEvent& state);

  /// The profile `profile` becomes after the belt travelled `shift_m`, cut at `head_m`.
  static plant::PileProfileEvent Moved(const plant::PileProfileEvent& profile, double shift_m,
                                       double head_m);

 private:
  struct Belt {
    BeltGeometry geometry;
    std::optional<plant::PileProfileEvent> profile;  // the line's latest, while loaded
    std::optional<double> travel_at_profile_m;
    double published_shift_m = 0.0;
    // Latest sample of the belt's travel.
    std::optional<double> travel_m;
    double speed_m_per_s = 0.0;
    double travel_time_s = 0.0;
    bool running = false;
  };
  Belt* Find(const std::string& name);
  static plant::PileProfileEvent Empty(const std::string& belt, kernel::SimTime time);

  std::vector<Belt> belts_;
};

}  // namespace sampleline::messaging
