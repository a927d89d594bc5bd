#pragma once

// The primary cross-cut cutter's kinematics as the configuration gives them (the study,
// station 2): its travel, where the aperture meets and leaves the stream, and how much of
// the stream it covers at each point. The station (stations/primary_cutter.h) moves along
// them; the timing checks predict from them.
//
// Travel coordinate s (m) runs from 0 at the start park to travel() at the end park. With
// the stream's near edge `clearance` from the park, the aperture's leading edge is at
// u = s - clearance in the stream's frame, the stream occupies u in [0, W] and the
// aperture covers [u - A, u].

#include "plant_models/config.h"

namespace sampleline::plant {

struct PrimaryKinematics {
  double clearance_m = 0.2;
  double stream_width_m = 0.3;
  double aperture_m = 0.05;
  double speed_m_per_s = 0.45;
  double acceleration_m_per_s2 = 1.5;
  double deceleration_m_per_s2 = 1.5;

  static PrimaryKinematics FromConfig(const LineConfig& config);
  double travel_m() const { return 2.0 * clearance_m + stream_width_m + aperture_m; }
  double enter_s_m() const { return clearance_m; }  // leading edge meets the stream
  double leave_s_m() const { return clearance_m + stream_width_m + aperture_m; }
  double centre_s_m() const { return clearance_m + 0.5 * (stream_width_m + aperture_m); }
  /// Fraction of the stream width the aperture covers with its leading edge at travel s.
  double OverlapFraction(double s_m) const;
};

}  // namespace sampleline::plant
