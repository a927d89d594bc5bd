#pragma once

#include <span>
#include <string>
#include <vector>

namespace sampleline::kernel {

/// Which way a witness function must cross zero to count.
enum class CrossingDirection { kRising = 1, kFalling = -1, kEither = 0 };

/// A named, directional witness function g(t, x): its zero crossing becomes an event at
/// the located crossing time (for example "leading edge enters the stream").
struct Witness {
  std::string name;
  CrossingDirection direction = CrossingDirection::kEither;
};

/// How CVODE should treat a subsystem.
struct IntegratorSettings {
  enum class Method { kAdams, kBdf };
  enum class LinearSolver { kNone, kDense, kBand };
  Method method = Method::kBdf;
  /// kNone uses CVODE's fixed-point iteration (no matrix; good for non-stiff Adams).
  LinearSolver linear_solver = LinearSolver::kDense;
  int band_upper = 0;  // with kBand: half-bandwidths of the Jacobian
  int band_lower = 0;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  /// 0: CVODE's choice. CVODE finds a crossing only as a sign change between the ends of
  /// a step, so a witness that can cross and cross back within one step (a periodic one,
  /// like a rotor's sensor angle) is missed when the solution is smooth enough for CVODE
  /// to take long steps: bound the step below half the witness's shortest period.
  double max_step_s = 0.0;
  long max_steps = 100000;  // internal steps per call before CVODE gives up
};

/// The description of a continuous subsystem: x' = f(t, x) with witness functions.
///
/// Const, like a Drake System: the state lives in the Simulator (or an Integrator), so a
/// description can be shared and states can be copied and restored. Implementations must
/// be pure functions of (t, x) and must not throw from Derivatives or Witnesses except for
/// genuine errors (the integrator records the exception, stops CVODE and rethrows it).
class ContinuousSystem {
 public:
  virtual ~ContinuousSystem() = default;

  virtual std::string name() const = 0;
  virtual int state_size() const = 0;
  virtual IntegratorSettings settings() const { return {}; }

  /// Computes dx/dt at time t_s (seconds) into `dx`.
  virtual void Derivatives(double t_s, std::span<const double> x, std::span<double> dx) const = 0;

  /// The witnesses, in the order Witnesses() fills `g`. Empty by default.
  virtual std::vector<Witness> witnesses() const { return {}; }
  virtual void Witnesses(double /*t_s*/, std::span<const double> /*x*/,
                         std::span<double> /*g*/) const {}
};

}  // namespace sampleline::kernel
