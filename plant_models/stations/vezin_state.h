#pragma once

// The vezin rotor's state by name: the continuous part CVODE integrates (RotorState) and
// the discrete drive the station sets between integrations (RotorDrive); vezin.h.

#include <cstddef>
#include <span>

namespace sampleline::plant {

/// The continuous state by name (the only place that knows its layout).
struct RotorState {
  /// Two states and four inert slots (always 0, derivative 0): as PrimaryState, they
  /// keep CVODE's error norm, an RMS over the vector's length, as the shipped results
  /// were computed. Set kInert = 0 when re-baselining.
  static constexpr int kInert = 4;
  static constexpr int kSize = 2 + kInert;
  double theta_rad = 0.0;        // leading-edge angle (unwrapped)
  double omega_rad_per_s = 0.0;  // angular speed

  static RotorState Of(std::span<const double> x) { return {x[0], x[1]}; }
  void WriteTo(std::span<double> x) const {
    x[0] = theta_rad;
    x[1] = omega_rad_per_s;
    for (int i = 2; i < kSize; ++i) x[static_cast<std::size_t>(i)] = 0.0;
  }
};

/// The discrete drive: motor torque, brake, and the position sensor armed for the flag.
struct RotorDrive {
  double drive_n_m = 0.0;
  bool brake_on = false;
  bool sensor_armed = false;
};

}  // namespace sampleline::plant
