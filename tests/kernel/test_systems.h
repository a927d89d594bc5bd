#pragma once

// Small continuous systems with closed-form solutions, for the kernel tests.

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "kernel/continuous.h"

namespace sampleline::kernel::testing {

/// A rotor: I w' = tau - c w, theta' = w. State [theta, w, tau]; tau has zero derivative
/// and changes only by discrete jumps (drive on, brake). Witnesses:
///   0 "sensor": sin(theta - sensor) rising, i.e. theta = sensor + 2 pi k;
///   1 "stopped": w falling through 0.
class Rotor final : public ContinuousSystem {
 public:
  Rotor(double inertia, double drag, double sensor_angle)
      : inertia_(inertia), drag_(drag), sensor_(sensor_angle) {}
  std::string name() const override { return "rotor"; }
  int state_size() const override { return 3; }
  IntegratorSettings settings() const override {
    IntegratorSettings s;
    s.method = IntegratorSettings::Method::kAdams;
    s.linear_solver = IntegratorSettings::LinearSolver::kNone;
    s.relative_tolerance = 1e-12;
    s.absolute_tolerance = 1e-12;
    // The sensor witness is periodic (a turn is >= 1.3 s at up to 4.7 rad/s): without a
    // step bound a steady rotor is integrated in steps longer than a turn (theta is then
    // linear in t) and crossings are skipped. 0.1 s is well under half a turn.
    s.max_step_s = 0.1;
    return s;
  }
  void Derivatives(double, std::span<const double> x, std::span<double> dx) const override {
    dx[0] = x[1];
    dx[1] = (x[2] - drag_ * x[1]) / inertia_;
    dx[2] = 0.0;
  }
  std::vector<Witness> witnesses() const override {
    return {{"sensor", CrossingDirection::kRising}, {"stopped", CrossingDirection::kFalling}};
  }
  void Witnesses(double, std::span<const double> x, std::span<double> g) const override {
    g[0] = std::sin(x[0] - sensor_);
    g[1] = x[1];
  }

 private:
  double inertia_, drag_, sensor_;
};

/// Closed form of the rotor from rest-or-moving state (theta0, w0) under constant tau.
struct RotorSolution {
  double inertia, drag, tau, theta0, w0;
  double T() const { return inertia / drag; }
  double w_inf() const { return tau / drag; }
  double Speed(double t) const { return w_inf() + (w0 - w_inf()) * std::exp(-t / T()); }
  double Angle(double t) const {
    return theta0 + w_inf() * t + (w0 - w_inf()) * T() * (1.0 - std::exp(-t / T()));
  }
  /// Time at which the angle reaches `target` (Newton; the angle is monotone while w > 0).
  double TimeAtAngle(double target, double guess) const {
    double t = guess;
    for (int i = 0; i < 100; ++i) {
      const double step = (Angle(t) - target) / Speed(t);
      t -= step;
      if (std::fabs(step) < 1e-15) break;
    }
    return t;
  }
};

/// A point moving at constant speed v from x0: x' = v. Witnesses "enter" at x = a and
/// "leave" at x = b, both rising: crossing times (a - x0)/v and (b - x0)/v.
class Mover final : public ContinuousSystem {
 public:
  Mover(std::string name, double v, double a, double b)
      : name_(std::move(name)), v_(v), a_(a), b_(b) {}
  std::string name() const override { return name_; }
  int state_size() const override { return 1; }
  IntegratorSettings settings() const override {
    IntegratorSettings s;
    s.method = IntegratorSettings::Method::kAdams;
    s.linear_solver = IntegratorSettings::LinearSolver::kNone;
    s.relative_tolerance = 1e-12;
    s.absolute_tolerance = 1e-12;
    return s;
  }
  void Derivatives(double, std::span<const double>, std::span<double> dx) const override {
    dx[0] = v_;
  }
  std::vector<Witness> witnesses() const override {
    return {{"enter", CrossingDirection::kRising}, {"leave", CrossingDirection::kRising}};
  }
  void Witnesses(double, std::span<const double> x, std::span<double> g) const override {
    g[0] = x[0] - a_;
    g[1] = x[0] - b_;
  }

 private:
  std::string name_;
  double v_, a_, b_;
};

/// A ball falling under gravity onto a floor: h'' = -g; witness "impact" h falling
/// through 0. The bounce (v -> -e v) is a discrete jump applied by the test.
class Ball final : public ContinuousSystem {
 public:
  static constexpr double kG = 9.81;
  std::string name() const override { return "ball"; }
  int state_size() const override { return 2; }
  IntegratorSettings settings() const override {
    IntegratorSettings s;
    s.method = IntegratorSettings::Method::kAdams;
    s.linear_solver = IntegratorSettings::LinearSolver::kNone;
    s.relative_tolerance = 1e-12;
    s.absolute_tolerance = 1e-12;
    return s;
  }
  void Derivatives(double, std::span<const double> x, std::span<double> dx) const override {
    dx[0] = x[1];
    dx[1] = -kG;
  }
  std::vector<Witness> witnesses() const override {
    return {{"impact", CrossingDirection::kFalling}};
  }
  void Witnesses(double, std::span<const double> x, std::span<double> g) const override {
    g[0] = x[0];
  }
};

}  // namespace sampleline::kernel::testing
