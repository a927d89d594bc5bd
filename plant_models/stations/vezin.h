#pragma once

// The vezin rotor (the study's station 5; docs/plant_model.md, "Stations") as a CVODE subsystem.
//
// The cutter is a radial sector of angle beta = 2 asin(A / (2 r_e)) (SectorAngleRad: the
// aperture A is the narrowest opening the stream meets, at its inner edge, which lies at
// the effective cutting radius r_e, config.h) whose leading edge is at the rotor angle
// theta; it turns in +theta. The stream spans r_e .. r_e + depth radially; it falls at the
// stream angle with a footprint of width w along the cutter path at its centre
// r_c = r_e + depth / 2, i.e. the angles [theta_s - w / 2r_c, theta_s + w / 2r_c]. Each
// lip's top reaches atan(l / r_e) beyond its knife edge (l the lip width): the pass window
// opens when the leading lip's outer edge meets the stream and closes when the trailing
// lip's leaves. The rotor's target speed is Vmax / r_e (the cutter speed is quoted at r_e).
//
// Continuous state (RotorState) [theta, omega] (and inert slots, see RotorState):
//   theta' = omega
//   J omega' = drive_torque - c omega - brake_on * brake_torque
// The drive torque, the brake and the position sensor's arming are discrete (RotorDrive),
// held by the system and changed by the station only between integrations (start: full
// drive; stop command: creep drive and sensor armed; flag seen or backup stop: brake), so
// Derivatives and Witnesses are pure functions of (t, x) for a given drive.
//
// Witnesses (all rising crossings of periodic functions of theta, so each fires once per
// turn): the leading edge enters the stream, the trailing edge leaves it, the position
// sensor sees the park flag (only while armed), the rotor stops (only while braking).
// (The first two are the lips' outer edges, see above; the names are the bus's.)
// The integrator's step is bounded so that no turn's crossing can be stepped over.

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "kernel/continuous.h"
#include "kernel/simulator.h"
#include "plant_models/config.h"
#include "plant_models/cutter_pass.h"
#include "plant_models/mass_balance.h"
#include "plant_models/stations/vezin_pass.h"
#include "plant_models/stations/vezin_state.h"
#include "plant_models/vezin_geometry.h"

namespace sampleline::plant {

class VezinRotorSystem final : public kernel::ContinuousSystem {
 public:
  enum WitnessIndex { kEnters = 0, kLeaves = 1, kSensorSeesFlag = 2, kStopped = 3 };

  VezinRotorSystem(const VezinGeometry& geometry, const RotorDynamics& dynamics);

  const VezinGeometry& geometry() const { return geometry_; }
  const RotorDynamics& dynamics() const { return dynamics_; }
  const RotorDrive& drive() const { return drive_; }
  /// Between integrations only (see the file comment).
  void set_drive(const RotorDrive& drive) { drive_ = drive; }

  std::string name() const override { return "vezin"; }
  int state_size() const override { return RotorState::kSize; }
  kernel::IntegratorSettings settings() const override;
  void Derivatives(double t_s, std::span<const double> x, std::span<double> dx) const override;
  std::vector<kernel::Witness> witnesses() const override;
  void Witnesses(double t_s, std::span<const double> x, std::span<double> g) const override;

 private:
  VezinGeometry geometry_;
  RotorDynamics dynamics_;
  RotorDrive drive_;
  // The geometry's pass-window angles, computed once (atan2 and asin): the witnesses read
  // them at every CVODE step.
  double enter_angle_rad_ = 0.0;
  double leave_angle_rad_ = 0.0;
};

class CycleBook;

/// The vezin station: the rotor's phase machine (parked, running, stopping on the sensor,
/// braking; a missed flag and the backup stop) and its passes through the stream.
class Vezin {
 public:
  /// Registers its events and its subsystem; takes from `feed`, passes through
  /// `pass_model` and delivers to `collector` and `rejects`.
  /// @throws std::logic_error on a configuration the schema should have refused.
  Vezin(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book, VezinFeed& feed,
        CutterPassModel& pass_model, Collector& collector, RejectReturn& rejects);
  Vezin(const Vezin&) = delete;
  Vezin& operator=(const Vezin&) = delete;

  /// The start command of `cycle` at time `t` (it runs for vezin.run_duration).
  void ScheduleStart(kernel::SimTime t, int cycle);
  /// Sensor-miss fault: the sensor misses the park flag `count` more times.
  void AddSensorMisses(int count);
  /// Resolves the vezin feed up to `t` (what fell outside a pass: rejects; while parked,
  /// lost, except what falls into a cutter parked in the stream).
  void ResolveTo(kernel::SimTime t);

  const VezinRotorSystem& system() const { return system_; }
  bool parked() const { return phase_ == Phase::kParked; }
  /// The vezin feed not yet resolved and what the pass model holds (in flight).
  void AddTo(MassBalance& balance) const { passes_.AddTo(balance); }
  /// OnStationState for "vezin".
  void PublishState() const;

 private:
  enum class Phase { kParked, kRunning, kStopping, kBraking };
  void Start(int cycle);
  void Stop();
  void BackupStop();
  void Brake();
  void OnWitness(int witness, std::span<double> x);
  void RestartIntegration();

  const LineConfig& config_;
  kernel::Simulator& sim_;
  CycleBook& book_;
  VezinRotorSystem system_;
  kernel::SubsystemId id_ = -1;
  VezinPasses passes_;
  kernel::EventTypeId ev_start_{}, ev_stop_{}, ev_backup_stop_{};
  Phase phase_ = Phase::kParked;
  int cycle_ = -1;
  double parked_theta_ = 0.0;
  double parked_coverage_ = 0.0;
  kernel::EventId backup_event_;
  int sensor_misses_left_ = 0;
};

}  // namespace sampleline::plant
